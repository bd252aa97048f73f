// A scenario: everything one simulation needs, as plain data (config -> scenario).
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "guidance/criterion.hpp"
#include "guidance/current.hpp"
#include "guidance/los_guidance.hpp"
#include "guidance/nomoto_plant.hpp"
#include "guidance/pd_autopilot.hpp"
#include "guidance/route.hpp"
#include "guidance/ship.hpp"
#include "guidance/tuning_settings.hpp"
#include "guidance/uncertainty.hpp"

namespace guidance {

enum class Mode {
  coastal,  // Koyama + corridor penalty; a tuner adjusts K1 and K2
  ocean,    // Koyama only; a tuner fixes K1 = 1 and adjusts K2 (seed 001)
};

struct SimulationOptions {
  double dt_s = 0.1;         // fixed RK4 step; guidance and autopilot run once per step [s]
  double horizon_s = 1500.0; // T_H, simulated time; N = round(horizon/dt) steps [s]
};

struct Scenario {
  std::string name = "coastal";     // label for reports
  Mode mode = Mode::coastal;        // sets criterion.penalty.enabled
  Ship ship = mariner();            // plant constants and rudder limits
  Current current;                  // constant current
  Route route;                      // way-points; default: north from the origin for 20 km
  InitialState initial;             // state at t = 0
  LosParams los;                    // guidance law and gains
  PdGains autopilot;                // heading autopilot
  CriterionOptions criterion;       // Koyama weights, penalty, settling time
  SimulationOptions simulation;     // step and horizon
  TuningSettings tuning;            // search box and GA settings for tune-los
  Uncertainty uncertainty;          // ranges a robust tuning samples (tuning.objective other than nominal)

  std::int64_t steps() const { return std::llround(simulation.horizon_s / simulation.dt_s); }
};

// The paper's own gains for the scenario's mode (seed 001): coastal K1 = 14, K2 = 54;
// ocean K1 = 1, K2 = 72; with the paper's law.
inline Scenario with_paper_gains(Scenario s) {
  s.los.law = LosLaw::paper;
  s.los.K1 = s.mode == Mode::coastal ? 14.0 : 1.0;
  s.los.K2 = s.mode == Mode::coastal ? 54.0 : 72.0;
  return s;
}

inline const char* to_string(Mode m) { return m == Mode::coastal ? "coastal" : "ocean"; }
inline const char* to_string(LosLaw l) {
  switch (l) {
    case LosLaw::paper: return "paper";
    case LosLaw::lookahead: return "lookahead";
    case LosLaw::ilos: return "ilos";
    case LosLaw::alos: return "alos";
  }
  return "?";
}
inline const char* to_string(IlosForm f) { return f == IlosForm::speed_scaled ? "speed-scaled" : "mss"; }
inline const char* to_string(CurrentFrame f) { return f == CurrentFrame::earth ? "earth" : "paper-eq7"; }
inline const char* to_string(HeadingErrorDef h) {
  return h == HeadingErrorDef::path_minus_heading ? "path-minus-heading" : "desired-minus-heading";
}
inline const char* to_string(DerivativeForm d) { return d == DerivativeForm::error ? "error" : "measurement"; }
inline const char* to_string(CrossTrackDef c) { return c == CrossTrackDef::route ? "route" : "active-leg"; }
inline const char* to_string(PenaltyForm f) { return f == PenaltyForm::quadratic ? "quadratic" : "linear"; }

}  // namespace guidance
