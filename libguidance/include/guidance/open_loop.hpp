// Open-loop runs of a ship for manoeuvring trials: the rudder command comes from a schedule (a
// turning circle's constant command, a zig-zag controller), not from guidance. The ship starts
// from its straight-run trim at the approach speed, heading north at the origin; the command is
// executed at t = 0 and the rudder moves at the steering gear's rate.
#pragma once

#include <cmath>
#include <vector>

#include "guidance/angles.hpp"
#include "guidance/current.hpp"
#include "guidance/maneuver.hpp"
#include "guidance/pd_autopilot.hpp"
#include "guidance/ship_plant.hpp"

namespace guidance {

struct OpenLoopOptions {
  double dt_s = 0.1;          // RK4 step; the command is evaluated once per step [s]
  double duration_s = 1800.0; // simulated time after execute [s]
  Current current{0.0, 0.0, CurrentFrame::earth};  // still water by default
};

// command(t_s, heading_change_rad) -> rudder command [rad]; heading_change is psi - psi0,
// unwrapped, positive to starboard. Returns one sample per step and the final state; stops early
// when the state stops being finite (the last sample is then the last finite one, and `diverged`
// is set).
struct OpenLoopRun {
  std::vector<ManeuverSample> samples;  // from execute (t = 0) on
  bool diverged = false;                // the integration left the finite numbers
  StraightTrim trim;                    // the straight run the manoeuvre started from
};

template <class Plant, class Command>
OpenLoopRun run_open_loop(const Plant& plant, const Ship& ship, const OpenLoopOptions& o, Command&& command) {
  OpenLoopRun run;
  run.trim = plant.trim();
  InitialState init;
  init.x_m = 0.0;
  init.y_m = 0.0;
  init.psi_rad = 0.0;
  init.r_radps = 0.0;
  auto s = plant.template initial<double>(init);
  const CurrentModel current(o.current);
  const RudderLimits limits = command_limits(plant, RudderLimits{ship.rudder_max_rad, ship.rudder_rate_max_radps});
  double delta_prev = plant.initial_rudder(init);
  const auto n = static_cast<long long>(std::llround(o.duration_s / o.dt_s));
  run.samples.reserve(static_cast<std::size_t>(n) + 1);
  double psi_unwrapped = 0.0, psi_last = 0.0;
  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) * o.dt_s;
    const double psi = Plant::psi(s);
    psi_unwrapped += ssa(psi - psi_last);
    psi_last = psi;
    const double cmd = k < n ? command(t, psi_unwrapped) : delta_prev;
    const double delta = apply_rudder_limits(limits, cmd, delta_prev, o.dt_s);
    run.samples.push_back({t, Plant::x(s), Plant::y(s), psi_unwrapped, Plant::r(s), plant.rudder(s, delta),
                           plant.surge_of(s), plant.sway_of(s)});
    if (k == n) break;
    auto next = rk4_step(plant, s, delta, current, o.dt_s);
    bool finite = true;
    for (double v : next) finite = finite && std::isfinite(v);
    if (!finite) {
      run.diverged = true;
      break;
    }
    s = next;
    delta_prev = delta;
  }
  return run;
}

}  // namespace guidance
