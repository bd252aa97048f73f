#include "colav/sim/encounter_run.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "colav/course_change.hpp"
#include "guidance/angles.hpp"
#include "guidance/current.hpp"
#include "guidance/nomoto_plant.hpp"
#include "guidance/ship_plant.hpp"
#include "sim_steps.hpp"

namespace colav::sim {

namespace {

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument(what);
}

EncounterSample lerp(const EncounterSample& a, const EncounterSample& b, double f) {
  const auto l = [f](double x, double y) { return x + f * (y - x); };
  return {l(a.t_s, b.t_s),         l(a.own_x_m, b.own_x_m),         l(a.own_y_m, b.own_y_m),
          l(a.own_psi_rad, b.own_psi_rad), l(a.own_u_mps, b.own_u_mps), l(a.own_v_mps, b.own_v_mps),
          l(a.own_r_radps, b.own_r_radps), l(a.own_delta_rad, b.own_delta_rad), l(a.target_x_m, b.target_x_m),
          l(a.target_y_m, b.target_y_m)};
}

Vec2 own_of(const EncounterSample& s) { return {s.own_x_m, s.own_y_m}; }
Vec2 target_of(const EncounterSample& s) { return {s.target_x_m, s.target_y_m}; }

void validate_inputs(const guidance::Ship& ship, const EncounterSetup& su, const EncounterRunOptions& o) {
  require_finite(su.psi0_rad, "psi0_rad");
  require_finite(su.own_start_m.north, "own start north");
  require_finite(su.own_start_m.east, "own start east");
  validate(su.target, "target");
  check(std::isfinite(su.rudder_rad) && su.rudder_rad > 0.0,
        "rudder_rad must be > 0 (a starboard turn), got " + std::to_string(su.rudder_rad));
  check(su.rudder_rad <= ship.rudder_max_rad * (1.0 + 1e-12),
        "rudder " + std::to_string(su.rudder_rad) + " rad exceeds the ship's limit " + std::to_string(ship.rudder_max_rad) + " rad");
  check(std::isfinite(su.passing_distance_m) && su.passing_distance_m > 0.0,
        "passing distance must be > 0 m, got " + std::to_string(su.passing_distance_m));
  check(std::isfinite(su.rd_m) && su.rd_m >= 0.0, "rd_m must be >= 0, got " + std::to_string(su.rd_m));
  check(std::isfinite(o.dt_s) && o.dt_s > 0.0, "dt_s must be > 0, got " + std::to_string(o.dt_s));
  check(std::isfinite(o.max_duration_s) && o.max_duration_s >= o.dt_s, "max_duration_s must be >= dt_s");
  check(o.max_duration_s / o.dt_s <= 1e8, "max_duration_s / dt_s must be <= 1e8 steps");
  check(std::isfinite(o.open_margin_m) && o.open_margin_m >= 0.0, "open_margin_m must be >= 0");
  check(std::isfinite(o.sample_interval_s) && o.sample_interval_s >= 0.0, "sample_interval_s must be >= 0");
}

template <class Plant>
EncounterRunResult run_on(const Plant& plant, const guidance::Ship& ship, const EncounterSetup& su,
                          const EncounterRunOptions& o) {
  EncounterRunResult out;
  out.rd_m = su.rd_m;
  const auto trim = plant.trim();
  out.own_speed_mps = std::hypot(trim.u_mps, trim.v_mps);
  out.own_course_rad = su.psi0_rad + std::atan2(trim.v_mps, trim.u_mps);

  // Yang's course change from the trim's course and speed over ground (still water).
  const ShipState own0{su.own_start_m.north, su.own_start_m.east, out.own_course_rad, out.own_speed_mps};
  CourseChangeOptions cco;
  cco.own_length_m = ship.length_m;
  const CourseChangeResult cc = course_change(own0, su.target, su.passing_distance_m, TurnSide::starboard, cco);
  if (!cc.alpha_rad) throw std::domain_error("no starboard course change for this encounter: " + cc.reason);
  out.alpha_rad = *cc.alpha_rad;
  // The heading to hold: the course change is applied to the heading (the trim's drift is kept).
  const double psi_hold = su.psi0_rad + out.alpha_rad;

  guidance::InitialState init;
  init.x_m = su.own_start_m.north;
  init.y_m = su.own_start_m.east;
  init.psi_rad = su.psi0_rad;
  init.r_radps = 0.0;
  init.delta_rad = 0.0;  // Nomoto: runs straight at 0; 3-DOF: rudder_at_trim
  auto s = plant.template initial<double>(init);
  const guidance::CurrentModel current(guidance::Current{0.0, 0.0, guidance::CurrentFrame::earth});
  const guidance::RudderLimits limits =
      guidance::command_limits(plant, guidance::RudderLimits{ship.rudder_max_rad, ship.rudder_rate_max_radps});
  const double ff = guidance::feedforward_rad(o.autopilot, guidance::straight_trim_rudder_rad(plant));
  double delta_prev = plant.initial_rudder(init);

  const Vec2 target0 = position(su.target);
  const Vec2 vt = velocity(su.target);
  SafeGuardRing ring = make_safe_guard_ring(su.target, su.rd_m, o.ring);

  const double dt = o.dt_s;
  const long long n_max = static_cast<long long>(std::floor(o.max_duration_s / dt + 1e-9));
  const long long every =
      o.sample_interval_s > 0.0 ? std::max(1LL, static_cast<long long>(std::llround(o.sample_interval_s / dt))) : 1LL;
  bool steady = false;
  double psi_unwrapped = su.psi0_rad, psi_last = su.psi0_rad;
  double psi_e_prev = 0.0;
  double range_prev = std::numeric_limits<double>::infinity();
  EncounterSample prev{};
  out.min_distance_m = std::numeric_limits<double>::infinity();

  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const double psi = Plant::psi(s);
    psi_unwrapped += guidance::ssa(psi - psi_last);
    psi_last = psi;
    const double h = psi_unwrapped - su.psi0_rad;
    out.max_heading_change_rad = std::max(out.max_heading_change_rad, h);
    if (!steady && h >= out.alpha_rad) {
      steady = true;
      out.t_course_reached_s = t;
      psi_e_prev = guidance::autopilot_heading_error(psi_hold, psi);  // no derivative kick on the first step
    }
    double cmd = su.rudder_rad;
    if (steady) {
      const double e = guidance::autopilot_heading_error(psi_hold, psi);
      cmd = guidance::pd_rudder_command(o.autopilot, ff, e, psi_e_prev, Plant::r(s), dt);
      psi_e_prev = e;
    }
    const double delta = guidance::apply_rudder_limits(limits, cmd, delta_prev, dt);

    const Vec2 pt = target0 + t * vt;
    const EncounterSample cur{t,
                              Plant::x(s),
                              Plant::y(s),
                              psi_unwrapped,
                              plant.surge_of(s),
                              plant.sway_of(s),
                              Plant::r(s),
                              plant.rudder(s, delta),
                              pt.north,
                              pt.east};
    const Vec2 p = own_of(cur);
    if (o.record_track) out.own_track.push_back({t, p});

    // Least distance: the relative position moves almost straight over one step, so the closest
    // approach of that segment refines the per-step minimum without a smaller step.
    const Vec2 d1 = pt - p;
    const double range = norm(d1);
    if (k == 0) {
      out.min_distance_m = range;
      out.t_min_s = 0.0;
      out.at_min = cur;
    } else {
      const Vec2 d0 = target_of(prev) - own_of(prev);
      const double f = detail::closest_fraction(d0, d1, 1.0);
      const double dist = norm(d0 + f * (d1 - d0));
      if (dist < out.min_distance_m) {
        out.min_distance_m = dist;
        out.at_min = lerp(prev, cur, f);
        out.t_min_s = out.at_min.t_s;
      }
    }
    ring.centre_m = pt;
    if (ring.violated_by(p)) {
      out.ring_entered = true;
      const double depth = ring.boundary_range_m(course_of(p - pt)) - range;
      out.ring_penetration_m = std::max(out.ring_penetration_m, depth);
    }
    if (o.record_trace && k % every == 0) out.trace.push_back(cur);

    bool stop = k >= n_max || (o.stop_at_s > 0.0 && t >= o.stop_at_s);
    if (o.stop_when_rule2_decided) {
      const RuleGeometry& g = *o.stop_when_rule2_decided;
      const bool past_line = cross(g.h2_m - g.o_m, p - g.o_m) > 0.0;  // starboard of O -> H2
      stop = stop || past_line || t > g.tcpa_s;
    }
    // Past the CPA and opening by the margin, with the ship steadied: nothing closer can follow
    // (both tracks are then straight, so the range only grows).
    stop = stop || (steady && range > range_prev && range > out.min_distance_m + o.open_margin_m);
    range_prev = range;
    if (stop) {
      if (o.record_trace && k % every != 0) out.trace.push_back(cur);
      out.duration_s = t;
      break;
    }

    const auto next = detail::finite_rk4_step(plant, s, delta, current, dt);
    if (!next) {
      out.diverged = true;
      if (o.record_trace && k % every != 0) out.trace.push_back(cur);
      out.duration_s = t;
      break;
    }
    s = *next;
    delta_prev = delta;
    prev = cur;
  }

  if (o.record_trace) {
    // The CPA itself, in time order (the plots draw the ring there).
    const auto it = std::lower_bound(out.trace.begin(), out.trace.end(), out.at_min.t_s,
                                     [](const EncounterSample& a, double t) { return a.t_s < t; });
    if (it == out.trace.end() || it->t_s != out.at_min.t_s) out.trace.insert(it, out.at_min);
  }
  return out;
}

}  // namespace

EncounterRunResult run_encounter(const guidance::Ship& ship, const EncounterSetup& setup,
                                 const EncounterRunOptions& options) {
  validate_inputs(ship, setup, options);
  return guidance::with_plant(ship, [&](const auto& plant) { return run_on(plant, ship, setup, options); });
}

}  // namespace colav::sim
