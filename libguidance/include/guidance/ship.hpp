// A ship as data: principal particulars, first-order Nomoto constants and rudder limits.
#pragma once

#include <string>

namespace guidance {

struct Ship {
  std::string name = "mariner";        // label used in reports
  double length_m = 161.0;             // Lpp [m]; scales the fixed look-ahead n*Lpp
  double speed_mps = 7.7;              // u, surge speed through the water, held constant [m/s]
  double nomoto_K_per_s = 0.185;       // K, Nomoto gain [1/s]
  double nomoto_T_s = 107.3;           // T, Nomoto time constant [s]
  double rudder_max_rad = 0.6108652381980153;     // |delta| limit (35 deg) [rad]
  double rudder_rate_max_radps = 0.040491638646268;  // |delta'| limit (2.32 deg/s) [rad/s]; 0 turns it off
};

// Mariner class cargo ship of seed 001, Table 2 (16 622 dwt), with the usual
// 35 deg / 2.32 deg/s steering gear.
inline Ship mariner() { return Ship{}; }

}  // namespace guidance
