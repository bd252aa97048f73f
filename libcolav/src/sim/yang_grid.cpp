#include "colav/sim/yang_grid.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "colav/course_change.hpp"
#include "colav/yang_equations.hpp"
#include "guidance/config.hpp"
#include "guidance/ship_plant.hpp"
#include "option_checks.hpp"
#include "sim_steps.hpp"

namespace colav::sim {

namespace {

using checks::must;
using checks::num;

void list_must(const std::vector<double>& v, const std::string& key, double lo, double hi, bool lo_open,
               const std::string& unit, double scale) {
  must(!v.empty(), key, "[]", "must not be empty");
  for (double x : v)
    must(checks::within(x, lo, hi, lo_open), key, num(x * scale),
         "every value must be in " + checks::range_text(lo, hi, lo_open, unit, scale));
}

double ratio_rd(const YangGrid& g, std::size_t ik) { return g.rd_m[ik]; }

double passing_distance(const YangGrid& g, const guidance::Ship& ship, std::size_t ik) {
  return g.passing_distance_m ? *g.passing_distance_m : ratio_rd(g, ik) + ship.length_m;
}

std::optional<double> paper_rd(double ratio) {
  for (int i = 0; i < 4; ++i)
    if (std::abs(ratio - kPaperRatios[i]) < 1e-9) return kPaperRdM[i];
  return std::nullopt;
}

// Eq. 9 for the smallest turn on `side` at encounter theta, target on a collision course starting
// range_m away; empty when no course change exists.
std::optional<double> rd_eq9_at(const ShipState& own, double ship_speed, double length, double ratio, double theta,
                                double range_m, double d, TurnSide side) {
  CaseSpec c;
  c.speed_ratio = ratio;
  c.encounter_rad = theta;
  const ShipState probe = target_on_collision_course(own, ship_speed, c, 1.0);
  const double closing = norm(position(probe) - position(own));  // range per second of TCPA0
  if (!(closing > 0.0)) return std::nullopt;
  const double tcpa = range_m / closing;
  const ShipState tgt = target_on_collision_course(own, ship_speed, c, tcpa);
  CourseChangeOptions o;
  o.own_length_m = length;
  const CourseChangeResult r = course_change(own, tgt, d, side, o);
  if (!r.alpha_rad) return std::nullopt;
  return yang::rd_eq9(tcpa, own.speed_mps, length, *r.alpha_rad, o.rd_floor_m);
}

// Best (range, D) for one alpha definition: the ratios with a paper Rd above the floor are
// matched (relative error), and a ratio whose paper value is the floor must not exceed it.
Table2Fit fit_table2(const ShipState& own, double ship_speed, double length, double theta, TurnSide side) {
  Table2Fit best;
  best.alpha_definition = side == TurnSide::starboard ? "starboard" : "port";
  best.rms_relative_error = std::numeric_limits<double>::infinity();
  for (double range = 500.0; range <= 20000.0 + 1e-9; range += 250.0) {
    for (double d = 100.0; d <= 1000.0 + 1e-9; d += 10.0) {
      if (d >= range) continue;
      double sum = 0.0;
      int n = 0;
      bool ok = true;
      std::vector<double> rd;
      for (int i = 0; i < 4 && ok; ++i) {
        const auto v = rd_eq9_at(own, ship_speed, length, kPaperRatios[i], theta, range, d, side);
        if (!v) {
          ok = false;
          break;
        }
        rd.push_back(*v);
        if (kPaperRdM[i] > 400.0) {
          sum += std::pow(*v / kPaperRdM[i] - 1.0, 2);
          ++n;
        } else if (*v > 400.0 + 1e-9) {
          sum += std::pow(*v / 400.0 - 1.0, 2);  // the paper's value is the floor: above it is an error
        }
      }
      if (!ok || n == 0) continue;
      const double rms = std::sqrt(sum / n);
      if (rms < best.rms_relative_error) {
        best.rms_relative_error = rms;
        best.range_m = range;
        best.passing_distance_m = d;
        best.rd_m = rd;
      }
    }
  }
  return best;
}

bool near(double a, double b) { return std::abs(a - b) < 1e-9; }

}  // namespace

void validate(const YangGrid& g, const guidance::Ship& ship) {
  const double r2d = 180.0 / kPi;
  list_must(g.rudders_rad, "grid.rudders_deg", 0.0, kPi / 2.0, true, "deg", r2d);
  for (double r : g.rudders_rad)
    must(r <= ship.rudder_max_rad * (1.0 + 1e-12), "grid.rudders_deg", num(r * r2d),
         "the ship '" + ship.name + "' cannot reach this rudder angle: its limit is " + num(ship.rudder_max_rad * r2d) + " deg");
  list_must(g.speed_ratios, "grid.speed_ratios", 0.0, 10.0, true, "", 1.0);
  list_must(g.encounter_angles_rad, "grid.target_courses_deg", deg_to_rad(1.0), deg_to_rad(180.0), false, "deg", r2d);
  list_must(g.rd_m, "grid.rd_m", 0.0, 1e5, false, "m", 1.0);
  must(g.rd_m.size() == g.speed_ratios.size(), "grid.rd_m", std::to_string(g.rd_m.size()) + " values",
       "must have one value per speed ratio (" + std::to_string(g.speed_ratios.size()) + ")");
  if (g.passing_distance_m)
    must(std::isfinite(*g.passing_distance_m) && *g.passing_distance_m > 0.0 && *g.passing_distance_m <= 1e5,
         "grid.passing_distance_m", num(*g.passing_distance_m), "must be in (0, 100000] m");
  must(std::isfinite(g.psi0_rad), "grid.own_course_deg", num(g.psi0_rad * r2d), "must be finite");
  must(std::isfinite(g.tcpa_min_s) && g.tcpa_min_s > 0.0, "grid.tcpa_min_s", num(g.tcpa_min_s), "must be > 0 s");
  must(std::isfinite(g.tcpa_max_s) && g.tcpa_max_s > g.tcpa_min_s && g.tcpa_max_s <= 86400.0, "grid.tcpa_max_s",
       num(g.tcpa_max_s), "must be in (grid.tcpa_min_s = " + num(g.tcpa_min_s) + ", 86400] s");
  must(std::isfinite(g.tcpa_tolerance_s) && g.tcpa_tolerance_s > 0.0 && g.tcpa_tolerance_s <= g.tcpa_max_s,
       "grid.tcpa_tolerance_s", num(g.tcpa_tolerance_s), "must be in (0, grid.tcpa_max_s] s");
  must(std::isfinite(g.table2_encounter_rad) && g.table2_encounter_rad > 0.0 && g.table2_encounter_rad <= kPi,
       "grid.table2_encounter_deg", num(g.table2_encounter_rad * r2d), "must be in (0, 180] deg");
  must(std::isfinite(g.table2_range_m) && g.table2_range_m > 0.0 && g.table2_range_m <= 1e6, "grid.table2_range_m",
       num(g.table2_range_m), "must be in (0, 1e6] m");
  must(std::isfinite(g.run.dt_s) && g.run.dt_s > 0.0 && g.run.dt_s <= 10.0, "grid.dt_s", num(g.run.dt_s), "must be in (0, 10] s");
  must(std::isfinite(g.run.max_duration_s) && g.run.max_duration_s >= g.tcpa_max_s && g.run.max_duration_s / g.run.dt_s <= 1e8,
       "grid.max_duration_s", num(g.run.max_duration_s), "must be >= grid.tcpa_max_s and at most 1e8 steps of grid.dt_s");
  must(std::isfinite(g.run.sample_interval_s) && g.run.sample_interval_s >= 0.0, "grid.sample_interval_s",
       num(g.run.sample_interval_s), "must be >= 0 s");
  must(std::isfinite(g.run.open_margin_m) && g.run.open_margin_m >= 0.0, "grid.open_margin_m", num(g.run.open_margin_m),
       "must be >= 0 m");
  must(g.threads >= 0 && g.threads <= 1024, "threads", std::to_string(g.threads), "must be in [0, 1024]");
}

ShipState own_trim_state(const guidance::Ship& ship, double psi0_rad) {
  const auto trim = guidance::with_plant(ship, [](const auto& p) {
    const auto t = p.trim();
    return guidance::StraightTrim{t.u_mps, t.v_mps, t.delta_rad, t.residual};
  });
  return {0.0, 0.0, psi0_rad + std::atan2(trim.v_mps, trim.u_mps), std::hypot(trim.u_mps, trim.v_mps)};
}

ShipState target_on_collision_course(const ShipState& own, double ship_speed_mps, const CaseSpec& c, double tcpa0_s) {
  ShipState t;
  t.course_rad = wrap_2pi(own.course_rad - c.encounter_rad);  // theta counter-clockwise (paper frame)
  t.speed_mps = c.speed_ratio * ship_speed_mps;
  const Vec2 meet = position(own) + tcpa0_s * velocity(own);
  const Vec2 start = meet - tcpa0_s * velocity(t);
  t.north_m = start.north;
  t.east_m = start.east;
  return t;
}

bool rule2_holds(const guidance::Ship& ship, const YangGrid& grid, const CaseSpec& c, double tcpa0_s) {
  const ShipState own = own_trim_state(ship, grid.psi0_rad);
  const ShipState tgt = target_on_collision_course(own, ship.speed_mps, c, tcpa0_s);
  const RuleGeometryResult g = rule_geometry(own, tgt, c.rd_m, grid.run.ring);
  if (!g.geometry) return false;
  EncounterRunOptions o = grid.run;
  o.record_trace = false;
  o.record_track = true;
  o.stop_when_rule2_decided = *g.geometry;
  o.stop_at_s = g.geometry->tcpa_s + o.dt_s;
  EncounterSetup su;
  su.psi0_rad = grid.psi0_rad;
  su.target = tgt;
  su.rudder_rad = c.rudder_rad;
  su.passing_distance_m = c.passing_distance_m;
  su.rd_m = c.rd_m;
  try {
    const EncounterRunResult r = run_encounter(ship, su, o);
    if (r.diverged) return false;
    return rule2_clears_oh2(*g.geometry, r.own_track);
  } catch (const std::domain_error&) {
    return false;  // no course change at this range (D not less than it, say): Rule 2 cannot hold
  }
}

Placement place_target(const guidance::Ship& ship, const YangGrid& grid, const CaseSpec& c) {
  Placement p;
  std::optional<double> fail;
  double t = grid.tcpa_min_s;
  for (;;) {
    if (rule2_holds(ship, grid, c, t)) break;
    fail = t;
    if (t >= grid.tcpa_max_s) {
      p.tcpa0_s = grid.tcpa_max_s;
      p.tcpa0_fail_s = fail;
      p.rule2_satisfied = false;
      return p;
    }
    t = std::min(1.25 * t, grid.tcpa_max_s);
  }
  double hi = t;
  if (fail) {
    double lo = *fail;
    while (hi - lo > grid.tcpa_tolerance_s) {
      const double mid = 0.5 * (lo + hi);
      if (rule2_holds(ship, grid, c, mid)) hi = mid;
      else lo = mid;
    }
    fail = lo;
  }
  p.tcpa0_s = hi;
  p.tcpa0_fail_s = fail;
  p.rule2_satisfied = true;
  return p;
}

namespace {

struct CaseOut {
  GridRow row;
  std::vector<EncounterSample> trace;
};

CaseOut run_case(const guidance::Ship& ship, const YangGrid& grid, const CaseSpec& c) {
  const Placement pl = place_target(ship, grid, c);
  const ShipState own = own_trim_state(ship, grid.psi0_rad);
  const ShipState tgt = target_on_collision_course(own, ship.speed_mps, c, pl.tcpa0_s);
  EncounterSetup su;
  su.psi0_rad = grid.psi0_rad;
  su.target = tgt;
  su.rudder_rad = c.rudder_rad;
  su.passing_distance_m = c.passing_distance_m;
  su.rd_m = c.rd_m;
  EncounterRunResult r = run_encounter(ship, su, grid.run);
  if (r.diverged)
    throw std::runtime_error("the run diverged (the state left the finite numbers) at t = " + num(r.duration_s) + " s");
  CaseOut out;
  GridRow& w = out.row;
  w.rudder_rad = c.rudder_rad;
  w.speed_ratio = c.speed_ratio;
  w.encounter_rad = c.encounter_rad;
  w.target_course_rad = tgt.course_rad;
  w.target_speed_mps = tgt.speed_mps;
  w.passing_distance_m = c.passing_distance_m;
  w.rd_m = c.rd_m;
  w.alpha_rad = r.alpha_rad;
  w.beta_rad = yang::beta_eq8(c.rd_m, pl.tcpa0_s, own.speed_mps);
  w.rd_eq9_m = yang::rd_eq9(pl.tcpa0_s, own.speed_mps, ship.length_m, r.alpha_rad);
  w.tcpa0_s = pl.tcpa0_s;
  w.initial_range_m = norm(position(tgt) - position(own));
  w.target_start_m = position(tgt);
  w.rule2_satisfied = pl.rule2_satisfied;
  w.min_distance_m = r.min_distance_m;
  w.t_cpa_s = r.t_min_s;
  w.deficit_m = c.passing_distance_m - r.min_distance_m;
  w.ring_entered = r.ring_entered;
  w.ring_penetration_m = r.ring_penetration_m;
  w.t_course_reached_s = r.t_course_reached_s;
  w.max_heading_change_rad = r.max_heading_change_rad;
  out.trace = std::move(r.trace);
  return out;
}

}  // namespace

Table2Comparison table2_comparison(const guidance::Ship& ship, const YangGrid& grid, const std::vector<GridRow>& rows) {
  Table2Comparison t;
  const ShipState own = own_trim_state(ship, grid.psi0_rad);
  const double theta = grid.table2_encounter_rad;
  t.encounter_rad = theta;
  t.reference_range_m = grid.table2_range_m;
  t.reference_passing_distance_m = passing_distance(grid, ship, 0);
  for (std::size_t ik = 0; ik < grid.speed_ratios.size(); ++ik) {
    Table2Row r;
    r.speed_ratio = grid.speed_ratios[ik];
    r.paper_rd_m = paper_rd(r.speed_ratio);
    r.rd_grid_m = grid.rd_m[ik];
    const double d = t.reference_passing_distance_m;
    r.rd_starboard_ref_m =
        rd_eq9_at(own, ship.speed_mps, ship.length_m, r.speed_ratio, theta, grid.table2_range_m, d, TurnSide::starboard)
            .value_or(std::numeric_limits<double>::quiet_NaN());
    r.rd_port_ref_m =
        rd_eq9_at(own, ship.speed_mps, ship.length_m, r.speed_ratio, theta, grid.table2_range_m, d, TurnSide::port)
            .value_or(std::numeric_limits<double>::quiet_NaN());
    for (double rudder : grid.rudders_rad) {
      std::optional<double> v;
      for (const GridRow& w : rows)
        if (near(w.rudder_rad, rudder) && near(w.speed_ratio, r.speed_ratio) && near(w.encounter_rad, theta)) v = w.rd_eq9_m;
      r.rd_at_placement_m.push_back(v);
    }
    t.rows.push_back(r);
  }
  t.fit_starboard = fit_table2(own, ship.speed_mps, ship.length_m, theta, TurnSide::starboard);
  t.fit_port = fit_table2(own, ship.speed_mps, ship.length_m, theta, TurnSide::port);
  const Table2Fit& b = t.fit_port.rms_relative_error < t.fit_starboard.rms_relative_error ? t.fit_port : t.fit_starboard;
  const Table2Fit& o = &b == &t.fit_port ? t.fit_starboard : t.fit_port;
  t.conclusion =
      "Eq. 9 with alpha at 135 deg, the target on a collision course: the best fit of Table 2 over initial range "
      "(500-20000 m) and D (100-1000 m) uses the " + b.alpha_definition + " alpha (" +
      (b.alpha_definition == "port"
           ? std::string("the pass-ahead root, i.e. the paper's m2 branch of eq. 4-6 taken as a starboard turn, as it is "
                         "if the paper's y axis points to starboard")
           : std::string("the smallest starboard turn, libcolav's course_change")) +
      "): range " + num(b.range_m) + " m, D " + num(b.passing_distance_m) + " m, rms error " +
      num(100.0 * b.rms_relative_error) + " %; the " + o.alpha_definition + " alpha fits at best with " +
      num(100.0 * o.rms_relative_error) + " %. " +
      (b.rms_relative_error < 0.005 ? "Table 2 is reproduced within 0.5 %."
                                    : "Neither reproduces all three values: Table 2 is not eq. 9 of one geometry with "
                                      "either alpha; the paper's TCPA and D for it are not given.");
  return t;
}

WeaknessCheck weakness_check(const YangGrid& grid, const std::vector<GridRow>& rows) {
  WeaknessCheck w;
  const double a120 = deg_to_rad(120.0), a130 = deg_to_rad(130.0);
  const bool has_ratio = std::any_of(grid.speed_ratios.begin(), grid.speed_ratios.end(), [](double k) { return near(k, 2.5); });
  const auto has_angle = [&](double a) {
    return std::any_of(grid.encounter_angles_rad.begin(), grid.encounter_angles_rad.end(), [&](double x) { return near(x, a); });
  };
  if (!has_ratio || !has_angle(a120) || !has_angle(a130)) {
    w.verdict = "not evaluated";
    w.details = "the grid lacks speed ratio 2.5 or encounter angles 120 and 130 deg";
    return w;
  }
  w.evaluated = true;
  int close_all = 0, worst_in = 0, n = 0;
  for (double rudder : grid.rudders_rad) {
    const GridRow* worst = nullptr;
    bool close = false;
    for (const GridRow& r : rows) {
      if (!near(r.rudder_rad, rudder) || !near(r.speed_ratio, 2.5)) continue;
      if (worst == nullptr || r.min_distance_m < worst->min_distance_m) worst = &r;
      if ((near(r.encounter_rad, a120) || near(r.encounter_rad, a130)) && r.ring_entered) close = true;
    }
    if (worst == nullptr) continue;
    ++n;
    const bool in = near(worst->encounter_rad, a120) || near(worst->encounter_rad, a130);
    close_all += close ? 1 : 0;
    worst_in += in ? 1 : 0;
    w.details += "rudder " + num(rad_to_deg(rudder)) + " deg: ring entered at 120/130 deg: " + (close ? "yes" : "no") +
                 "; closest pass at " + num(rad_to_deg(worst->encounter_rad)) + " deg (" + num(worst->min_distance_m) +
                 " m). ";
  }
  if (n > 0 && close_all == n && worst_in == n) w.verdict = "confirmed";
  else if (close_all > 0 || worst_in > 0) w.verdict = "partly confirmed";
  else w.verdict = "refuted";
  return w;
}

GridResult run_yang_grid(const guidance::Ship& ship, const YangGrid& grid) {
  validate(grid, ship);
  const std::size_t nr = grid.rudders_rad.size(), nk = grid.speed_ratios.size(), na = grid.encounter_angles_rad.size();
  // Case i in rudder-major, then ratio, then angle order (the rows' order in grid.csv).
  const auto spec = [&](std::size_t i) {
    const std::size_t ia = i % na;
    const std::size_t ik = (i / na) % nk;
    const std::size_t ir = i / (na * nk);
    CaseSpec c;
    c.rudder_rad = grid.rudders_rad[ir];
    c.speed_ratio = grid.speed_ratios[ik];
    c.encounter_rad = grid.encounter_angles_rad[ia];
    c.rd_m = grid.rd_m[ik];
    c.passing_distance_m = passing_distance(grid, ship, ik);
    return c;
  };
  detail::CaseResults<CaseOut> batch = detail::run_cases<CaseOut>(
      nr * nk * na, grid.threads, [&](std::size_t i) { return run_case(ship, grid, spec(i)); },
      [&](std::size_t i) {
        const CaseSpec c = spec(i);
        return "case rudder " + num(rad_to_deg(c.rudder_rad)) + " deg, ratio " + num(c.speed_ratio) + ", angle " +
               num(rad_to_deg(c.encounter_rad)) + " deg";
      });
  std::vector<CaseOut>& cases = batch.results;
  GridResult out;
  out.threads_used = batch.threads_used;
  const ShipState own = own_trim_state(ship, grid.psi0_rad);
  out.own_speed_mps = own.speed_mps;
  out.own_course_rad = own.course_rad;
  for (CaseOut& c : cases) {
    out.rows.push_back(c.row);
    out.traces.push_back(std::move(c.trace));
  }
  out.table2 = table2_comparison(ship, grid, out.rows);
  out.weakness = weakness_check(grid, out.rows);
  return out;
}

}  // namespace colav::sim
