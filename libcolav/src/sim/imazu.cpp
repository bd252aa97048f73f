#include "colav/sim/imazu.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "colav/course_change.hpp"
#include "colav/cpa.hpp"
#include "guidance/angles.hpp"
#include "guidance/config.hpp"
#include "guidance/current.hpp"
#include "guidance/los_guidance.hpp"
#include "guidance/nomoto_plant.hpp"
#include "guidance/route.hpp"
#include "guidance/ship_plant.hpp"
#include "option_checks.hpp"
#include "sim_steps.hpp"

namespace colav::sim {

namespace {

constexpr double kSlow = 0.7;  // the overtaken target's speed ratio (see imazu.hpp)

ImazuTarget tgt(double course_deg, double ratio = 1.0) { return {deg_to_rad(course_deg), ratio}; }

std::vector<ImazuCase> make_cases() {
  const std::string same5 = "identical to case 5 in both sources (TUD_RL, IR-SIM): kept as published";
  return {
      {1, {tgt(180)}, ""},
      {2, {tgt(270)}, ""},
      {3, {tgt(0, kSlow)}, "overtaken target's speed 0.7 x own: IR-SIM's 4.2 NM; TUD_RL gives only a lower rps"},
      {4, {tgt(45)}, ""},
      {5, {tgt(180), tgt(270)}, ""},
      {6, {tgt(350), tgt(315)}, ""},
      {7, {tgt(0, kSlow), tgt(315)}, "overtaken target's speed 0.7 x own (as case 3)"},
      {8, {tgt(180), tgt(270)}, same5},
      {9, {tgt(330), tgt(270)}, ""},
      {10, {tgt(270), tgt(15)}, ""},
      {11, {tgt(90), tgt(330)}, ""},
      {12, {tgt(180), tgt(315), tgt(350)},
       "TUD_RL MMG {180, 315, 350} used; IR-SIM {180, 010, 315}; TUD_RL Fossen: two targets {315, 350}"},
      {13, {tgt(180), tgt(10), tgt(45)}, ""},
      {14, {tgt(350), tgt(315), tgt(270)}, ""},
      {15, {tgt(0, kSlow), tgt(315), tgt(270)}, "overtaken target's speed 0.7 x own (as case 3)"},
      {16, {tgt(45), tgt(90), tgt(270)},
       "TUD_RL: the 045 target at full speed (used); IR-SIM: slow, 4.2 NM from the origin"},
      {17, {tgt(0, kSlow), tgt(10), tgt(315)}, "overtaken target's speed 0.7 x own (as case 3)"},
      {18, {tgt(225), tgt(345), tgt(330)}, ""},
      {19, {tgt(15), tgt(345), tgt(225)}, ""},
      {20, {tgt(0, kSlow), tgt(345), tgt(270)}, "overtaken target's speed 0.7 x own (as case 3)"},
      {21, {tgt(345), tgt(15), tgt(270)}, ""},
      {22, {tgt(0, kSlow), tgt(330), tgt(270)},
       "IR-SIM {000 slow, 270, 330} used; TUD_RL repeats case 15 {000 slow, 315, 270}"},
  };
}

using checks::must;
using checks::num;

void in_range(double v, const std::string& key, double lo, double hi, bool lo_open, const std::string& unit,
              double scale = 1.0) {
  must(checks::within(v, lo, hi, lo_open), key, num(v * scale), "must be in " + checks::range_text(lo, hi, lo_open, unit, scale));
}

// Closest approach from now on of `target` when the own ship steers `course` at `speed`.
ApproachAhead approach_on(Vec2 own_p, double course, double speed, const ShipState& target) {
  const ShipState own{own_p.north, own_p.east, course, speed};
  return closest_approach_ahead(relative_motion(own, target));
}

// A predicted pass that matters: closer than `limit` and within the horizon, not already opening.
bool conflicts(const ApproachAhead& a, double limit_m, double horizon_s) {
  return a.t_s > 0.0 && a.t_s <= horizon_s && a.distance_m < limit_m;
}

// The way LOS guidance (the look-ahead law, which run_on uses) takes from `p` (imazu.hpp, way_back
// = los-path): the ship on the LOS course at once and at constant speed, integrated with
// kWayBackStep_s steps up to `horizon_s`; path[k] is the position at k * kWayBackStep_s.
// Kinematic on purpose (no turn lag): it is the path the guidance law asks for, as a straight line
// is the course it asks for. 10 s steps gave the same decisions in all 22 cases as 5 s steps.
constexpr double kWayBackStep_s = 10.0;
constexpr double kWayBackCheck_s = 1.0;  // how often the way back is predicted and tested
constexpr double kOnRoute_m = 10.0;      // closer to the route than this, the way back is the LOS course
// A step back is held until the way back clears, which can be longer than the trigger's horizon:
// its course is tested over this many horizons (with one, the route course taken in case 10 met a
// target from beyond the horizon at 736 m).
constexpr double kReturnHorizonFactor = 2.0;
constexpr double kMinParallelChange_rad = 3.14159265358979323846 / 180.0;  // back to the route course: 1 deg or more
// A converging step (converging_steps) meets the route at this angle or less: 30 degrees, an
// intercept angle seamen use to rejoin a track, and one at which the kinematic way back stays
// close to the ship's own (a 30 degree turn costs the MMG ship little speed).
constexpr double kMaxConverging_rad = 30.0 * 3.14159265358979323846 / 180.0;

void predict_way_back(std::vector<Vec2>& path, Vec2 p, const guidance::Leg& leg, double lookahead_m, double speed,
                      double drift, double horizon_s) {
  // In the leg's frame (along, cross-track e): the look-ahead law steers the course
  // chi_p + drift - atan(e/Delta) (los_guidance.hpp), so the course relative to the leg has
  // cos = (Delta cos(drift) + e sin(drift))/h, sin = (Delta sin(drift) - e cos(drift))/h,
  // h = hypot(Delta, e): no trigonometric call per step.
  const auto n = static_cast<std::size_t>(std::ceil(horizon_s / kWayBackStep_s - 1e-9));
  const double cd = std::cos(drift), sd = std::sin(drift);
  const double dl = lookahead_m;
  const auto rate = [&](double e, double& da, double& de) {
    const double inv_h = speed / std::sqrt(dl * dl + e * e);
    da = (dl * cd + e * sd) * inv_h;
    de = (dl * sd - e * cd) * inv_h;
  };
  const guidance::PathErrors<double> e0 = guidance::path_errors(leg, p.north, p.east);
  double a = e0.along, e = e0.cross_track;
  path.resize(n + 1);
  path[0] = p;
  const double h = kWayBackStep_s;
  for (std::size_t k = 0; k < n; ++k) {
    double da, de;  // midpoint rule: the course at the half step (the path bends towards the route)
    rate(e, da, de);
    rate(e + 0.5 * h * de, da, de);
    a += h * da;
    e += h * de;
    path[k + 1] = {leg.x0 + a * leg.cos_c - e * leg.sin_c, leg.y0 + a * leg.sin_c + e * leg.cos_c};
  }
}

// A converging step back (imazu.hpp, converging_steps): the held course `course` (over ground)
// until the route, then the route course, sampled as predict_way_back's path (kWayBackStep_s
// apart: the corner is cut by a chord, 11 m for a 30 degree step at 8.5 m/s, against a D of
// 1852 m). The ship is captured on the route course there (run_on), so this is the way it goes.
void predict_dogleg(std::vector<Vec2>& path, Vec2 p, const guidance::Leg& leg, double course, double speed,
                    double horizon_s) {
  const auto n = static_cast<std::size_t>(std::ceil(horizon_s / kWayBackStep_s - 1e-9));
  const guidance::PathErrors<double> e0 = guidance::path_errors(leg, p.north, p.east);
  const double rel = course - leg.course;
  const double de = speed * std::sin(rel), da = speed * std::cos(rel);  // in the leg's frame
  // When it reaches the route (de converges: e0 * de < 0).
  const double t_route = e0.cross_track * de < 0.0 ? -e0.cross_track / de : std::numeric_limits<double>::infinity();
  path.resize(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * kWayBackStep_s;
    const double tc = std::min(t, t_route);
    const double a = e0.along + da * tc + speed * (t - tc);
    const double e = e0.cross_track + de * tc;
    path[k] = {leg.x0 + a * leg.cos_c - e * leg.sin_c, leg.y0 + a * leg.sin_c + e * leg.cos_c};
  }
}

// conflicts() along a predicted path: some stretch of it closes on `target` (its closest point lies
// after the stretch's start) to below `limit_m`, within `horizon_s`; the time of that closest point.
// Exact for the piecewise-straight relative motion between the samples.
std::optional<double> conflicts_on_path(const std::vector<Vec2>& path, const ShipState& target, double limit_m,
                                        double horizon_s) {
  const Vec2 q = position(target);
  const Vec2 w = velocity(target);
  Vec2 d0 = q - path[0];
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const double t0 = static_cast<double>(k) * kWayBackStep_s;
    if (t0 >= horizon_s) break;
    const Vec2 d1 = q + (t0 + kWayBackStep_s) * w - path[k + 1];
    const double f = detail::closest_fraction(d0, d1, 0.0);  // still: not closing
    const double t = t0 + f * kWayBackStep_s;
    if (f > 0.0 && t <= horizon_s && norm(d0 + f * (d1 - d0)) < limit_m) return t;
    d0 = d1;
  }
  return std::nullopt;
}

struct Plan {
  double alpha_rad = 0.0;  // course change from the reference course, starboard, >= 0
  bool feasible = true;    // every target within the horizon passes at >= D
};

// All constraints at once (imazu.hpp): the largest exact starboard alpha of the targets in
// conflict, checked against every target and raised in steps where it is not enough.
Plan plan_course(Vec2 p, double ref_course, double route_course, double speed, const std::vector<ShipState>& now,
                 const ImazuOptions& o, double own_length_m) {
  const double d = o.passing_distance_m;
  const double horizon = o.tcpa_trigger_s;
  const double alpha_max = o.max_course_change_rad - guidance::ssa(ref_course - route_course);
  Plan plan;
  if (!(alpha_max > 0.0)) {
    plan.feasible = false;
    return plan;
  }
  const auto clear = [&](double alpha) {
    for (const ShipState& t : now)
      if (conflicts(approach_on(p, ref_course + alpha, speed, t), d * (1.0 - 1e-6), horizon)) return false;  // Yang's alpha gives D to rounding
    return true;
  };
  const ShipState own{p.north, p.east, ref_course, speed};
  CourseChangeOptions cco;
  cco.own_length_m = own_length_m;
  double alpha0 = 0.0;
  for (const ShipState& t : now) {
    if (!conflicts(approach_on(p, ref_course, speed, t), d, horizon)) continue;
    const CourseChangeResult cc = course_change(own, t, d, TurnSide::starboard, cco);
    if (cc.alpha_rad) alpha0 = std::max(alpha0, *cc.alpha_rad);  // no starboard root: the scan decides
  }
  if (alpha0 <= alpha_max && clear(alpha0)) {
    plan.alpha_rad = alpha0;
    return plan;
  }
  for (double a = alpha0 + o.course_step_rad; a <= alpha_max + 1e-12; a += o.course_step_rad)
    if (clear(a)) {
      plan.alpha_rad = a;
      return plan;
    }
  // Nothing passes everybody at D: the course (on the step grid) with the largest least pass.
  plan.feasible = false;
  double best = -1.0;
  for (double a = 0.0; a <= alpha_max + 1e-12; a += o.course_step_rad) {
    double least = std::numeric_limits<double>::infinity();
    for (const ShipState& t : now) {
      const ApproachAhead ap = approach_on(p, ref_course + a, speed, t);
      if (ap.t_s > 0.0 && ap.t_s <= horizon) least = std::min(least, ap.distance_m);
    }
    if (least > best + 1e-9) {
      best = least;
      plan.alpha_rad = a;
    }
  }
  return plan;
}

template <class Plant>
ImazuRunResult run_on(const Plant& plant, const guidance::Ship& ship, const ImazuCase& c, const ImazuOptions& o) {
  ImazuRunResult out;
  out.case_number = c.number;
  const auto trim = plant.trim();
  const double speed = std::hypot(trim.u_mps, trim.v_mps);
  const double drift = std::atan2(trim.v_mps, trim.u_mps);  // course over ground - heading on a straight run
  out.own_speed_mps = speed;
  const ImazuGeometry geo = imazu_geometry(c, speed, o);
  out.meet_time_s = geo.meet_time_s;
  const std::size_t nt = geo.targets.size();

  for (const ShipState& t : geo.targets) {
    ImazuTargetResult tr;
    tr.initial = t;
    const Encounter e = classify_encounter(geo.own, t);
    tr.encounter = e.type;
    tr.role = e.own_role;
    tr.min_distance_m = std::numeric_limits<double>::infinity();
    out.targets.push_back(tr);
  }

  guidance::Route route;
  route.waypoints = {{-o.start_range_m, 0.0}, {o.route_beyond_m, 0.0}};
  const std::vector<guidance::Leg> legs = guidance::make_legs(route);
  const double route_length = legs.back().length;
  guidance::LosParams lp;
  lp.law = guidance::LosLaw::lookahead;
  lp.lookahead_m = o.lookahead_lengths * ship.length_m;
  const guidance::LosGains<double> gains{lp.K1, lp.K2, lp.lookahead_m, lp.ilos_kappa};

  guidance::InitialState init;
  init.x_m = -o.start_range_m;
  init.y_m = 0.0;
  init.psi_rad = 0.0;
  init.r_radps = 0.0;
  init.delta_rad = 0.0;
  auto s = plant.template initial<double>(init);
  const guidance::CurrentModel current(guidance::Current{0.0, 0.0, guidance::CurrentFrame::earth});
  const guidance::RudderLimits limits =
      guidance::command_limits(plant, guidance::RudderLimits{ship.rudder_max_rad, ship.rudder_rate_max_radps});
  const double ff = guidance::feedforward_rad(o.autopilot, guidance::straight_trim_rudder_rad(plant));
  double delta_prev = plant.initial_rudder(init);

  FujiiTanakaDomain domain = o.domain;
  domain.length_m = ship.length_m;
  std::vector<SafeGuardRing> rings;
  for (const ShipState& t : geo.targets) rings.push_back(make_safe_guard_ring(t, o.rd_m, o.ring));

  const double dt = o.dt_s;
  const long long n_max = static_cast<long long>(std::floor(o.max_duration_s / dt + 1e-9));
  const long long every =
      o.sample_interval_s > 0.0 ? std::max(1LL, static_cast<long long>(std::llround(o.sample_interval_s / dt))) : 1LL;
  const double d = o.passing_distance_m;

  bool avoiding = false, turning = false, first_step = true;
  double course_cmd = 0.0;    // the avoidance course over ground
  double t_plan = -1e300;     // last plan
  double t_return = -1e300;   // last step back towards the route
  double psi_e_prev = 0.0;
  std::size_t leg = 0;
  Vec2 p_prev{init.x_m, init.y_m};
  std::vector<Vec2> tgt_prev(nt);
  std::vector<ShipState> now(nt);
  std::vector<Vec2> pos(nt);
  bool side_named = false;
  std::vector<Vec2> way;  // the predicted way back (way_back = los-path)
  std::vector<Vec2> dogleg;  // a converging step's way to the route and along it
  double converging_side = 0.0;  // the side (sign of the cross-track) a converging step was taken from; 0 = none held
  // Within kOnRoute_m of the route the LOS course's straight line stands for the path (it strays
  // from it by at most horizon x speed x kOnRoute_m / Delta, 130 m with the defaults, against a D
  // of 1852 m), which is also exactly the first version's test.
  // The path is predicted once per kWayBackCheck_s (a decision a second, as a radar plot updates)
  // off the route: per step it would cost 8 times the whole simulation.
  const long long check_every = std::max(1LL, static_cast<long long>(std::llround(kWayBackCheck_s / dt)));
  const auto use_path = [&o](const guidance::PathErrors<double>& e) {
    return o.way_back == ImazuWayBack::los_path && std::abs(e.cross_track) > kOnRoute_m;
  };

  for (long long k = 0;; ++k) {
    const double t = static_cast<double>(k) * dt;
    const Vec2 p{Plant::x(s), Plant::y(s)};
    const double psi = Plant::psi(s);
    for (std::size_t i = 0; i < nt; ++i) {
      now[i] = advanced(geo.targets[i], t);
      pos[i] = position(now[i]);
    }
    leg = guidance::active_leg(legs, leg, p.north, p.east, route.switch_distance_m);
    const guidance::Leg& L = legs[leg];
    const guidance::PathErrors<double> pe = guidance::path_errors(L, p.north, p.east);
    const double psi_los = guidance::los_heading(lp.law, gains, plant.guidance_speed(s), L.course, pe.cross_track, 0.0);
    const double course_los = psi_los + drift;

    // ---- decisions ----
    const auto plan_from = [&](double ref) {
      const Plan pl = plan_course(p, ref, L.course, speed, now, o, ship.length_m);
      ++out.plans;
      if (!pl.feasible) ++out.infeasible_plans;
      for (std::size_t i = 0; i < nt; ++i)
        if (conflicts(approach_on(p, ref, speed, now[i]), d, o.tcpa_trigger_s)) out.targets[i].caused_avoidance = true;
      t_plan = t;
      return pl;
    };
    // The way back (imazu.hpp): off the route the path LOS guidance takes, predicted once per
    // kWayBackCheck_s; on it, the LOS course's straight line. way_ready() says whether it can be
    // tested this step (predicting it when needed); way_conflict() is the time of a conflicting
    // pass with a target within the horizon.
    const bool on_path = use_path(pe);
    const auto way_ready = [&] {
      if (!on_path) return true;
      if (k % check_every != 0) return false;
      predict_way_back(way, p, L, lp.lookahead_m, speed, drift, o.tcpa_trigger_s);
      return true;
    };
    const auto way_conflict = [&](const ShipState& target, double horizon) -> std::optional<double> {
      if (on_path) return conflicts_on_path(way, target, d, horizon);
      const ApproachAhead a = approach_on(p, course_los, speed, target);
      if (conflicts(a, d, horizon)) return a.t_s;
      return std::nullopt;
    };
    if (!avoiding) {
      // Trigger on the course LOS steers (on the route: the route course), role-gated.
      std::optional<std::size_t> first;
      double first_tcpa = std::numeric_limits<double>::infinity();
      const bool decide = way_ready();
      for (std::size_t i = 0; decide && i < nt; ++i) {
        const double horizon = out.targets[i].role == OwnRole::stand_on ? o.stand_on_trigger_s : o.tcpa_trigger_s;
        const std::optional<double> tc = way_conflict(now[i], horizon);
        if (tc && *tc < first_tcpa) {
          first = i;
          first_tcpa = *tc;
        }
      }
      // A plan that found no turn (too late, say) is retried only every replan_interval_s.
      if (first && t - t_plan >= o.replan_interval_s) {
        const Plan pl = plan_from(course_los);
        if (pl.alpha_rad > 0.0) {
          avoiding = true;
          turning = true;
          course_cmd = course_los + pl.alpha_rad;
          if (!out.t_first_action_s) {
            out.t_first_action_s = t;
            out.first_target = static_cast<int>(*first);
            out.first_alpha_rad = pl.alpha_rad;
          }
        }
      }
    } else {
      // A converging step ends on the route: from there the route course (the dogleg it was
      // tested as), until the way back clears.
      if (converging_side != 0.0 && (pe.cross_track * converging_side <= kOnRoute_m)) {
        course_cmd = L.course;
        turning = false;
        converging_side = 0.0;
      }
      // Re-plan further to starboard when the turn's lag eats into a pass (on a converging step:
      // along its dogleg, which does not run on across the route).
      // Tested only when a re-plan may follow (every replan_interval_s at most).
      const bool may_replan = t - t_plan >= o.replan_interval_s;
      bool short_pass = false;
      if (may_replan && converging_side != 0.0) predict_dogleg(dogleg, p, L, course_cmd, speed, o.tcpa_trigger_s);
      for (std::size_t i = 0; may_replan && !short_pass && i < nt; ++i)
        short_pass = converging_side != 0.0
                         ? conflicts_on_path(dogleg, now[i], o.replan_fraction * d, o.tcpa_trigger_s).has_value()
                         : conflicts(approach_on(p, course_cmd, speed, now[i]), o.replan_fraction * d, o.tcpa_trigger_s);
      if (short_pass) {
        const Plan pl = plan_from(course_cmd);
        if (pl.alpha_rad > 0.0) {
          course_cmd += pl.alpha_rad;
          turning = true;
          // Still converging after the turn to starboard: still captured on the route.
          if (guidance::ssa(course_cmd - L.course) * converging_side >= 0.0) converging_side = 0.0;
        }
      }
      // Resume: the way back passes everybody at >= D (and, with resume = past_cpa, the targets
      // that caused a plan are past their CPA on the commanded course).
      const bool tested = t - t_plan >= o.min_hold_s && way_ready();
      bool done = tested;
      for (std::size_t i = 0; done && i < nt; ++i)
        if (way_conflict(now[i], o.tcpa_trigger_s)) done = false;
      for (std::size_t i = 0; done && o.resume == ImazuResume::past_cpa && i < nt; ++i)
        if (out.targets[i].caused_avoidance && approach_on(p, course_cmd, speed, now[i]).t_s > 0.0) done = false;
      // A converging step to course c: clear when its dogleg passes everybody at >= D over
      // kReturnHorizonFactor horizons; taken, it is held until the route (captured there).
      const double step_horizon = kReturnHorizonFactor * o.tcpa_trigger_s;
      const auto dogleg_clear = [&](double c) {
        predict_dogleg(dogleg, p, L, c, speed, step_horizon);
        for (std::size_t i = 0; i < nt; ++i)
          if (conflicts_on_path(dogleg, now[i], d, step_horizon)) return false;
        return true;
      };
      const auto take_step = [&](double c, bool converging) {
        course_cmd = c;
        turning = false;  // the autopilot turns back (to port) and holds it
        t_return = t;
        converging_side = converging ? (pe.cross_track > 0.0 ? 1.0 : -1.0) : 0.0;
        ++out.return_steps;
      };
      // The way back is clear but steeper than kMaxConverging_rad (from far off the route): the
      // kinematic prediction is optimistic there (the ship slows in the turn and lags), and
      // resuming on it met the target again (cases 17, 20 on a longer route). Return on that
      // course instead when it is clear too, and resume once the LOS way back is no steeper.
      if (done && o.converging_steps && o.return_step_rad > 0.0 && std::abs(pe.cross_track) > kOnRoute_m) {
        const double los_rel = guidance::ssa(course_los - L.course);
        if (los_rel * pe.cross_track < 0.0 && std::abs(los_rel) > kMaxConverging_rad + 1e-9) {
          if (converging_side != 0.0) {
            done = false;  // on a converging step already
          } else if (const double c = L.course + std::copysign(kMaxConverging_rad, los_rel); dogleg_clear(c)) {
            take_step(c, true);
            done = false;
          }
        }
      }
      if (tested && !done && converging_side == 0.0 && o.return_step_rad > 0.0 && t - t_return >= o.min_hold_s) {
        // Step back towards the route: the course of the grid route course + k return_step_rad
        // nearest the LOS course (between it and the held course, a whole step or more from the
        // latter: a step back is a change of course, not a trim) on which everybody passes at
        // >= D over kReturnHorizonFactor horizons. A held course is a straight line, so this test
        // is exact.
        const double from = guidance::ssa(course_cmd - L.course);
        // Without converging_steps, never past the route course: a held converging course would
        // carry the ship across the route, ahead of the traffic it avoids (case 1, before the
        // capture on the route); the LOS way back then does all the converging.
        const double los_rel = guidance::ssa(course_los - L.course);
        // With them, no steeper than kMaxConverging_rad: the LOS way back does the rest, once it
        // is no steeper either.
        const bool los_converges = los_rel * pe.cross_track < 0.0;
        const double to = !los_converges        ? los_rel
                          : !o.converging_steps ? 0.0
                                                : std::copysign(std::min(std::abs(los_rel), kMaxConverging_rad), los_rel);
        const double step = o.return_step_rad;
        const double dir = to < from ? 1.0 : -1.0;  // from the LOS end towards the held course
        const double j_first = dir > 0.0 ? std::ceil(to / step - 1e-9) : std::floor(to / step + 1e-9);
        // The route course itself (j = 0) may be nearer than a step: an overtaking ship whose Yang
        // course is 19 degrees off would otherwise hold it, diverging, until the goal (case 3).
        for (double j = j_first; dir * (from - j * step) >= (j == 0.0 ? kMinParallelChange_rad : step - 1e-9); j += dir) {
          const double c = L.course + j * step;
          // Converging: the dogleg to the route and along it, where the ship is captured.
          const bool converges = o.converging_steps && j * pe.cross_track < 0.0 && std::abs(pe.cross_track) > kOnRoute_m;
          bool clear = true;
          if (converges) {
            clear = dogleg_clear(c);
          } else {
            for (std::size_t i = 0; clear && i < nt; ++i)
              clear = !conflicts(approach_on(p, c, speed, now[i]), d, step_horizon);
          }
          if (clear) {
            take_step(c, converges);
            break;
          }
        }
      }
      if (done) {
        avoiding = false;
        turning = false;
        converging_side = 0.0;
        out.t_resumed_s = t;
        ++out.resumes;
        psi_e_prev = guidance::autopilot_heading_error(psi_los, psi);  // no derivative kick at the switch
      }
    }
    if (avoiding) out.max_course_change_rad = std::max(out.max_course_change_rad, guidance::ssa(course_cmd - L.course));

    // ---- rudder ----
    double cmd = 0.0;
    if (avoiding) {
      const double psi_hold = course_cmd - drift;
      const double e = guidance::autopilot_heading_error(psi_hold, psi);
      if (turning && e <= 0.0) {
        turning = false;  // reached the course: the autopilot holds it from here
        psi_e_prev = e;
      }
      if (turning) {
        cmd = o.rudder_rad;
      } else {
        cmd = guidance::pd_rudder_command(o.autopilot, ff, e, psi_e_prev, Plant::r(s), dt);
        psi_e_prev = e;
      }
    } else {
      const double e = guidance::autopilot_heading_error(psi_los, psi);
      if (first_step) psi_e_prev = e;
      cmd = guidance::pd_rudder_command(o.autopilot, ff, e, psi_e_prev, Plant::r(s), dt);
      psi_e_prev = e;
    }
    const double delta = guidance::apply_rudder_limits(limits, cmd, delta_prev, dt);

    // ---- measurements ----
    for (std::size_t i = 0; i < nt; ++i) {
      ImazuTargetResult& tr = out.targets[i];
      const Vec2 d1 = pos[i] - p;
      if (first_step) {
        tr.min_distance_m = norm(d1);
        tr.t_min_s = 0.0;
        tr.own_at_min_m = p;
        tr.target_at_min_m = pos[i];
      } else {
        // The relative position moves almost straight over a step: its closest approach refines
        // the per-step minimum.
        const Vec2 d0 = tgt_prev[i] - p_prev;
        const double f = detail::closest_fraction(d0, d1, 1.0);
        const double dist = norm(d0 + f * (d1 - d0));
        if (dist < tr.min_distance_m) {
          tr.min_distance_m = dist;
          tr.t_min_s = t - dt + f * dt;
          tr.own_at_min_m = p_prev + f * (p - p_prev);
          tr.target_at_min_m = tgt_prev[i] + f * (pos[i] - tgt_prev[i]);
        }
      }
      if (domain.violated_by(d1, psi)) {
        tr.domain_violated = true;
        tr.domain_time_s += dt;
      }
      rings[i].centre_m = pos[i];
      if (rings[i].violated_by(p)) tr.ring_entered = true;
    }
    out.max_starboard_deviation_m = std::max(out.max_starboard_deviation_m, pe.cross_track);
    out.max_port_deviation_m = std::max(out.max_port_deviation_m, -pe.cross_track);
    if (!side_named && std::abs(pe.cross_track) > o.side_threshold_m) {
      side_named = true;
      out.turn_side = pe.cross_track > 0.0 ? ImazuSide::starboard : ImazuSide::port;
    }
    if (!first_step) out.distance_sailed_m += norm(p - p_prev);

    const bool at_goal = leg + 1 == legs.size() && pe.along >= route_length;
    const bool stop = at_goal || k >= n_max;
    if (k % every == 0 || stop) {
      ImazuSample smp;
      smp.t_s = t;
      smp.own_x_m = p.north;
      smp.own_y_m = p.east;
      smp.own_psi_rad = psi;
      smp.own_delta_rad = plant.rudder(s, delta);
      smp.cross_track_m = pe.cross_track;
      smp.avoiding = avoiding;
      smp.targets_m = pos;
      out.trace.push_back(std::move(smp));
    }
    if (stop) {
      out.goal_reached = at_goal;
      out.final_cross_track_m = pe.cross_track;
      out.duration_s = t;
      break;
    }

    const auto next = detail::finite_rk4_step(plant, s, delta, current, dt);
    if (!next) {
      out.diverged = true;
      out.duration_s = t;
      break;
    }
    s = *next;
    delta_prev = delta;
    p_prev = p;
    tgt_prev = pos;
    first_step = false;
  }

  // ---- verdict ----
  out.returned_to_route = out.goal_reached && std::abs(out.final_cross_track_m) <= o.return_tolerance_m;
  if (out.goal_reached) out.extra_distance_m = out.distance_sailed_m - route_length;
  bool needs_starboard = false;
  for (const ImazuTargetResult& tr : out.targets)
    needs_starboard = needs_starboard || tr.encounter == EncounterClass::HO || tr.encounter == EncounterClass::GW;
  out.colreg_side_ok = needs_starboard ? out.turn_side == ImazuSide::starboard : out.turn_side != ImazuSide::port;
  std::string why;
  const auto fail = [&why](const std::string& w) { why += (why.empty() ? "" : "; ") + w; };
  for (std::size_t i = 0; i < nt; ++i)
    if (out.targets[i].domain_violated) fail("target " + std::to_string(i + 1) + " inside the own ship's domain");
  if (!out.colreg_side_ok)
    fail(std::string("turn side ") + to_string(out.turn_side) + (needs_starboard ? " (HO/GW needs starboard)" : " (port)"));
  if (out.diverged) fail("the run diverged");
  else if (!out.goal_reached) fail("goal not reached in " + num(o.max_duration_s) + " s");
  else if (!out.returned_to_route) fail("not back on the route at the goal (" + num(out.final_cross_track_m) + " m off)");
  out.failures = why;
  out.passed = why.empty();
  return out;
}

}  // namespace

const std::vector<ImazuCase>& imazu_cases() {
  static const std::vector<ImazuCase> cases = make_cases();
  return cases;
}

const ImazuCase& imazu_case(int number) {
  if (number < 1 || number > kImazuCaseCount)
    throw std::out_of_range("Imazu case " + std::to_string(number) + " does not exist (1..22)");
  return imazu_cases()[static_cast<std::size_t>(number - 1)];
}

const char* to_string(ImazuResume r) { return r == ImazuResume::past_cpa ? "past-cpa" : "clear-return"; }

const char* to_string(ImazuWayBack w) { return w == ImazuWayBack::los_course ? "los-course" : "los-path"; }

const char* to_string(ImazuSide side) {
  switch (side) {
    case ImazuSide::none: return "none";
    case ImazuSide::starboard: return "starboard";
    case ImazuSide::port: return "port";
  }
  return "?";
}

void validate(const ImazuOptions& o, const guidance::Ship& ship) {
  const double r2d = 180.0 / kPi;
  must(!o.cases.empty(), "imazu.cases", "[]", "must name at least one case (1..22)");
  for (int c : o.cases) must(c >= 1 && c <= kImazuCaseCount, "imazu.cases", std::to_string(c), "every case must be in 1..22");
  in_range(o.rudder_rad, "imazu.rudder_deg", 0.0, kPi / 2.0, true, "deg", r2d);
  must(o.rudder_rad <= ship.rudder_max_rad * (1.0 + 1e-12), "imazu.rudder_deg", num(o.rudder_rad * r2d),
       "the ship '" + ship.name + "' cannot reach this rudder angle: its limit is " + num(ship.rudder_max_rad * r2d) + " deg");
  in_range(o.start_range_m, "imazu.start_range_m", 0.0, 1e6, true, "m");
  in_range(o.route_beyond_m, "imazu.route_beyond_m", 0.0, 1e6, true, "m");
  in_range(o.passing_distance_m, "imazu.passing_distance_m", 0.0, o.start_range_m, true, "m (below imazu.start_range_m)");
  in_range(o.tcpa_trigger_s, "imazu.tcpa_trigger_s", 0.0, 86400.0, true, "s");
  in_range(o.stand_on_trigger_s, "imazu.stand_on_trigger_s", 0.0, o.tcpa_trigger_s, false, "s (at most imazu.tcpa_trigger_s)");
  in_range(o.max_course_change_rad, "imazu.max_course_change_deg", 0.0, kPi * 170.0 / 180.0, true, "deg", r2d);
  in_range(o.course_step_rad, "imazu.course_step_deg", deg_to_rad(0.01), deg_to_rad(10.0), false, "deg", r2d);
  in_range(o.return_step_rad, "imazu.return_step_deg", 0.0, deg_to_rad(90.0), false, "deg", r2d);
  in_range(o.replan_fraction, "imazu.replan_fraction", 0.0, 1.0, true, "");
  in_range(o.replan_interval_s, "imazu.replan_interval_s", 0.0, 3600.0, false, "s");
  in_range(o.min_hold_s, "imazu.min_hold_s", 0.0, 3600.0, false, "s");
  in_range(o.lookahead_lengths, "imazu.lookahead_lengths", 0.0, 100.0, true, "ship lengths");
  in_range(o.side_threshold_m, "imazu.side_threshold_m", 0.0, 1e5, true, "m");
  in_range(o.return_tolerance_m, "imazu.return_tolerance_m", 0.0, 1e5, true, "m");
  in_range(o.rd_m, "imazu.rd_m", 0.0, 1e5, false, "m");
  in_range(o.dt_s, "imazu.dt_s", 0.0, 10.0, true, "s");
  must(std::isfinite(o.max_duration_s) && o.max_duration_s >= o.dt_s && o.max_duration_s / o.dt_s <= 1e8,
       "imazu.max_duration_s", num(o.max_duration_s), "must be >= imazu.dt_s and at most 1e8 steps of it");
  in_range(o.sample_interval_s, "imazu.sample_interval_s", 0.0, 3600.0, false, "s");
  must(std::isfinite(o.domain.semi_major_lengths) && o.domain.semi_major_lengths > 0.0 &&
           std::isfinite(o.domain.semi_minor_lengths) && o.domain.semi_minor_lengths > 0.0,
       "imazu.domain", num(o.domain.semi_major_lengths) + " x " + num(o.domain.semi_minor_lengths) + " L",
       "both semi-axes must be > 0 ship lengths");
  must(std::isfinite(o.ring.limit_area_diameter_m) && o.ring.limit_area_diameter_m > 0.0 &&
           std::isfinite(o.ring.ring_width_m) && o.ring.ring_width_m >= 0.0,
       "imazu.ring", num(o.ring.limit_area_diameter_m) + " m, width " + num(o.ring.ring_width_m) + " m",
       "limit area diameter must be > 0 m and ring width >= 0 m");
  must(o.threads >= 0 && o.threads <= 1024, "threads", std::to_string(o.threads), "must be in [0, 1024]");
}

ImazuGeometry imazu_geometry(const ImazuCase& c, double own_speed_mps, const ImazuOptions& o) {
  if (!(std::isfinite(own_speed_mps) && own_speed_mps > 0.0))
    throw std::invalid_argument("own speed must be > 0 m/s, got " + num(own_speed_mps));
  ImazuGeometry g;
  g.own = {-o.start_range_m, 0.0, 0.0, own_speed_mps};
  g.meet_time_s = o.start_range_m / own_speed_mps;
  for (const ImazuTarget& t : c.targets) {
    ShipState s;
    s.course_rad = wrap_2pi(t.course_rad);
    s.speed_mps = t.speed_ratio * own_speed_mps;
    const Vec2 start = -(g.meet_time_s * velocity(s));  // at the origin after meet_time_s
    s.north_m = start.north;
    s.east_m = start.east;
    g.targets.push_back(s);
  }
  return g;
}

ImazuRunResult run_imazu_case(const guidance::Ship& ship, const ImazuCase& c, const ImazuOptions& options) {
  return guidance::with_plant(ship, [&](const auto& plant) { return run_on(plant, ship, c, options); });
}

ImazuBatchResult run_imazu(const guidance::Ship& ship, const ImazuOptions& options) {
  validate(options, ship);
  detail::CaseResults<ImazuRunResult> batch = detail::run_cases<ImazuRunResult>(
      options.cases.size(), options.threads,
      [&](std::size_t i) { return run_imazu_case(ship, imazu_case(options.cases[i]), options); },
      [&](std::size_t i) { return "Imazu case " + std::to_string(options.cases[i]); });
  ImazuBatchResult out;
  out.threads_used = batch.threads_used;
  out.own_speed_mps = batch.results.empty() ? 0.0 : batch.results.front().own_speed_mps;
  out.runs = std::move(batch.results);
  return out;
}

}  // namespace colav::sim
