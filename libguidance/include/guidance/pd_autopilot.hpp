// PD heading autopilot and the rudder actuator it drives.
#pragma once

#include <cmath>

#include "guidance/angles.hpp"

namespace guidance {

struct PdGains {
  double kp = 2.0;   // proportional gain on ssa(psi_d - psi) [rad rudder / rad heading]
  double kd_s = 60.0;  // derivative gain on the measured yaw rate r [s]
};

// delta_c = kp*ssa(psi_d - psi) - kd*r  (seed 001 eq. 22 with the derivative
// taken on the measured yaw rate, so a step in psi_d gives no derivative kick).
template <class S>
S pd_rudder_command(const PdGains& g, const S& psi_d, const S& psi, const S& r) {
  return g.kp * ssa(S(psi_d - psi)) - g.kd_s * r;
}

// Closed heading loop on the Nomoto model with a constant psi_d:
//   T*psi'' + (1 + K*kd)*psi' + K*kp*psi = K*kp*psi_d.
struct ClosedLoop {
  double natural_frequency_radps;  // w_n = sqrt(K*kp/T)
  double damping_ratio;            // zeta = (1 + K*kd) / (2*sqrt(T*K*kp))
  // Linearised LOS loop (psi_d = -Pe/Delta, Pe' = u*psi) is stable only for
  // Delta > u/(2*zeta*w_n) [m].
  double min_stable_lookahead_m;
};

inline ClosedLoop closed_loop(const PdGains& g, double K, double T, double u) {
  const double wn = std::sqrt(K * g.kp / T);
  const double zeta = (1.0 + K * g.kd_s) / (2.0 * std::sqrt(T * K * g.kp));
  return {wn, zeta, u / (2.0 * zeta * wn)};
}

// Steering gear: the command is saturated, then rate limited with respect to the
// rudder held over the previous step; the result is held over the next step.
struct RudderLimits {
  double max_rad;        // |delta| <= max_rad
  double rate_max_radps; // |delta_k - delta_{k-1}| <= rate_max*dt; 0 = no rate limit
};

template <class S>
S apply_rudder_limits(const RudderLimits& lim, const S& command, const S& previous, double dt) {
  S d = saturate(command, -lim.max_rad, lim.max_rad);
  if (lim.rate_max_radps > 0.0) {
    const double step = lim.rate_max_radps * dt;
    d = clamp_between(d, S(previous - step), S(previous + step));
  }
  return d;
}

}  // namespace guidance
