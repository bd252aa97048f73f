#include "colav_imazu.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "cli_options.hpp"
#include "colav/angles.hpp"
#include "colav/domain.hpp"
#include "colav/encounter.hpp"
#include "colav/replay_html.hpp"
#include "colav/safe_guard_ring.hpp"
#include "colav_output.hpp"
#include "exit_codes.hpp"
#include "gnuplot.hpp"
#include "guidance/config.hpp"
#include "guidance/json_io.hpp"
#include "guidance/version.hpp"

namespace guidance::apps {

namespace {

using colav::kMetresPerNauticalMile;
using colav::rad_to_deg;
using colav::sim::ImazuBatchResult;
using colav::sim::ImazuOptions;
using colav::sim::ImazuRunResult;
using colav::sim::ImazuTargetResult;
using nlohmann::json;

std::string case_tag(int n) {
  char b[16];
  std::snprintf(b, sizeof b, "case%02d", n);
  return b;
}
// A CSV field that may hold commas or quotes.
std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

double least_distance(const ImazuRunResult& r) {
  double m = std::numeric_limits<double>::infinity();
  for (const ImazuTargetResult& t : r.targets) m = std::min(m, t.min_distance_m);
  return m;
}
int domain_violations(const ImazuRunResult& r) {
  int n = 0;
  for (const ImazuTargetResult& t : r.targets) n += t.domain_violated ? 1 : 0;
  return n;
}
std::string classes(const ImazuRunResult& r) {
  std::string s;
  for (const ImazuTargetResult& t : r.targets) s += (s.empty() ? "" : " ") + std::string(colav::to_string(t.encounter));
  return s;
}

// ---- outputs ------------------------------------------------------------------------------

std::string cases_csv(const ImazuBatchResult& b) {
  std::ostringstream o;
  o << "case,targets,encounters,passed,failures,min_distance_m,domain_violations,turn_side,colreg_side_ok,"
       "t_first_action_s,first_target,first_alpha_deg,max_course_change_deg,plans,infeasible_plans,return_steps,"
       "resumes,t_resumed_s,"
       "max_starboard_deviation_m,max_port_deviation_m,final_cross_track_m,goal_reached,returned_to_route,"
       "distance_sailed_m,extra_distance_m,duration_s\n";
  for (const ImazuRunResult& r : b.runs) {
    o << r.case_number << ',' << r.targets.size() << ',' << classes(r) << ',' << (r.passed ? 1 : 0) << ','
      << quoted(r.failures) << ',' << fix(least_distance(r), 1) << ',' << domain_violations(r) << ','
      << to_string(r.turn_side) << ',' << (r.colreg_side_ok ? 1 : 0) << ',' << opt(r.t_first_action_s, 1.0, 1) << ','
      << (r.first_target ? std::to_string(*r.first_target + 1) : std::string()) << ','
      << fix(rad_to_deg(r.first_alpha_rad), 2) << ',' << fix(rad_to_deg(r.max_course_change_rad), 2) << ',' << r.plans
      << ',' << r.infeasible_plans << ',' << r.return_steps << ',' << r.resumes << ',' << opt(r.t_resumed_s, 1.0, 1) << ',' << fix(r.max_starboard_deviation_m, 1)
      << ',' << fix(r.max_port_deviation_m, 1) << ',' << fix(r.final_cross_track_m, 1) << ',' << (r.goal_reached ? 1 : 0)
      << ',' << (r.returned_to_route ? 1 : 0) << ',' << fix(r.distance_sailed_m, 1) << ','
      << (r.goal_reached ? fix(r.extra_distance_m, 1) : std::string()) << ',' << fix(r.duration_s, 1) << '\n';
  }
  return o.str();
}

std::string targets_csv(const ImazuBatchResult& b) {
  std::ostringstream o;
  o << "case,target,target_course_deg,target_speed_mps,target_start_north_m,target_start_east_m,encounter,own_role,"
       "min_distance_m,t_min_s,domain_violated,domain_time_s,ring_entered,caused_avoidance\n";
  for (const ImazuRunResult& r : b.runs)
    for (std::size_t i = 0; i < r.targets.size(); ++i) {
      const ImazuTargetResult& t = r.targets[i];
      o << r.case_number << ',' << i + 1 << ',' << fix(rad_to_deg(t.initial.course_rad), 3) << ','
        << fix(t.initial.speed_mps, 4) << ',' << fix(t.initial.north_m, 1) << ',' << fix(t.initial.east_m, 1) << ','
        << colav::to_string(t.encounter) << ',' << colav::to_string(t.role) << ',' << fix(t.min_distance_m, 1) << ','
        << fix(t.t_min_s, 1) << ',' << (t.domain_violated ? 1 : 0) << ',' << fix(t.domain_time_s, 1) << ','
        << (t.ring_entered ? 1 : 0) << ',' << (t.caused_avoidance ? 1 : 0) << '\n';
    }
  return o.str();
}

json options_json(const ImazuOptions& o) {
  return {{"cases", o.cases},
          {"start_range_m", o.start_range_m},
          {"route_beyond_m", o.route_beyond_m},
          {"passing_distance_m", o.passing_distance_m},
          {"tcpa_trigger_s", o.tcpa_trigger_s},
          {"stand_on_trigger_s", o.stand_on_trigger_s},
          {"rudder_deg", rad_to_deg(o.rudder_rad)},
          {"max_course_change_deg", rad_to_deg(o.max_course_change_rad)},
          {"course_step_deg", rad_to_deg(o.course_step_rad)},
          {"replan_fraction", o.replan_fraction},
          {"replan_interval_s", o.replan_interval_s},
          {"min_hold_s", o.min_hold_s},
          {"resume", colav::sim::to_string(o.resume)},
          {"way_back", colav::sim::to_string(o.way_back)},
          {"return_step_deg", rad_to_deg(o.return_step_rad)},
          {"converging_steps", o.converging_steps},
          {"lookahead_lengths", o.lookahead_lengths},
          {"side_threshold_m", o.side_threshold_m},
          {"return_tolerance_m", o.return_tolerance_m},
          {"rd_m", o.rd_m},
          {"domain", {{"type", "Fujii-Tanaka"}, {"semi_major_lengths", o.domain.semi_major_lengths},
                      {"semi_minor_lengths", o.domain.semi_minor_lengths}}},
          {"dt_s", o.dt_s},
          {"max_duration_s", o.max_duration_s},
          {"sample_interval_s", o.sample_interval_s}};
}

json run_json(const ImazuRunResult& r) {
  json tg = json::array();
  for (const ImazuTargetResult& t : r.targets)
    tg.push_back({{"course_deg", rad_to_deg(t.initial.course_rad)},
                  {"speed_mps", t.initial.speed_mps},
                  {"start_north_m", t.initial.north_m},
                  {"start_east_m", t.initial.east_m},
                  {"encounter", colav::to_string(t.encounter)},
                  {"own_role", colav::to_string(t.role)},
                  {"min_distance_m", t.min_distance_m},
                  {"t_min_s", t.t_min_s},
                  {"domain_violated", t.domain_violated},
                  {"domain_time_s", t.domain_time_s},
                  {"ring_entered", t.ring_entered},
                  {"caused_avoidance", t.caused_avoidance}});
  return {{"case", r.case_number},
          {"passed", r.passed},
          {"failures", r.failures},
          {"targets", tg},
          {"turn_side", to_string(r.turn_side)},
          {"colreg_side_ok", r.colreg_side_ok},
          {"t_first_action_s", opt_json(r.t_first_action_s)},
          {"first_target", r.first_target ? json(*r.first_target + 1) : json(nullptr)},
          {"first_alpha_deg", rad_to_deg(r.first_alpha_rad)},
          {"max_course_change_deg", rad_to_deg(r.max_course_change_rad)},
          {"plans", r.plans},
          {"infeasible_plans", r.infeasible_plans},
          {"return_steps", r.return_steps},
          {"resumes", r.resumes},
          {"t_resumed_s", opt_json(r.t_resumed_s)},
          {"max_starboard_deviation_m", r.max_starboard_deviation_m},
          {"max_port_deviation_m", r.max_port_deviation_m},
          {"final_cross_track_m", r.final_cross_track_m},
          {"goal_reached", r.goal_reached},
          {"returned_to_route", r.returned_to_route},
          {"distance_sailed_m", r.distance_sailed_m},
          {"extra_distance_m", r.goal_reached ? json(r.extra_distance_m) : json(nullptr)},
          {"duration_s", r.duration_s}};
}

const char* kChoices =
    "- Case table: Imazu (1987) itself was not available. Used: Sawada, Sato & Majima (2021, J. Mar. Sci. Technol.)\n"
    "  as coded in the open-source TUD_RL environment MMG_Imazu (\"the 22 ship encounter situations of Imazu (1987)\n"
    "  as detailed in Sawada et al. (2021)\"), cross-checked against a second public transcription (an IR-SIM scenario\n"
    "  generator citing \"Table 4\", positions in NM). Frame of both: own ship at (-6, 0) NM heading 000, every ship at\n"
    "  the origin at the same time, targets given by their course. Disagreements and what is used: case 8 equals case\n"
    "  5 in both sources (kept); case 12 TUD_RL {180, 315, 350} (used) against IR-SIM {180, 010, 315}; case 16 the\n"
    "  045 target at full speed (TUD_RL, used) or slow (IR-SIM); case 22 TUD_RL repeats case 15, IR-SIM's distinct\n"
    "  {000 slow, 270, 330} used; the overtaken target's speed is 0.7 x own (IR-SIM's 4.2 NM; TUD_RL gives only a\n"
    "  lower propeller speed). Least certain: cases 8, 12, 16, 22.\n"
    "- Speeds: the own ship at its straight-run trim (speed over ground); equal-speed targets at that speed, so they\n"
    "  start 6 NM from the origin; the overtaken target 0.7 of it (4.2 NM).\n"
    "- Route and guidance: straight north from the start to imazu.route_beyond_m (6 NM) beyond the origin (the goal);\n"
    "  proportional LOS with\n"
    "  look-ahead imazu.lookahead_lengths x L and the toolkit's PD autopilot (libguidance), called step by step, not\n"
    "  through simulate(), which cannot switch to an avoidance course.\n"
    "- Several targets: all constraints at once. A target triggers when, on the way LOS steers (imazu.way_back:\n"
    "  los-path, the path LOS guidance takes back to the route, predicted kinematically once a second; on the route,\n"
    "  its straight line), DCPA < D with\n"
    "  0 < TCPA < imazu.tcpa_trigger_s (a stand-on target only below imazu.stand_on_trigger_s, Rule 17(a)(ii)). The\n"
    "  plan is the smallest starboard course change that passes EVERY target within the horizon at >= D: the largest\n"
    "  of the conflicting targets' exact Yang alphas (libcolav course_change), checked against all, raised in\n"
    "  imazu.course_step_deg steps up to imazu.max_course_change_deg from the route course; when none exists, the\n"
    "  course with the largest least pass (counted as an infeasible plan). Most-dangerous-first was not used: a turn\n"
    "  sized for one target can steer into another.\n"
    "- Manoeuvre (Yang): the fixed starboard rudder imazu.rudder_deg until the heading reaches the course, then the PD\n"
    "  holds it; a predicted pass below imazu.replan_fraction x D re-plans further to starboard (the turn is not\n"
    "  instant). Resume (imazu.resume: clear-return): the way back passes everybody at >= D and the course was held\n"
    "  imazu.min_hold_s (past-cpa: also every target that caused a plan is past its CPA on the commanded course).\n"
    "  While the way back still conflicts, the ship steps back towards the route every imazu.min_hold_s: to the\n"
    "  course of the grid route course + k x imazu.return_step_deg nearest the LOS course on which everybody passes\n"
    "  at >= D over twice the horizon (0 = hold the avoidance course). The first version tested the LOS course of the moment as a straight\n"
    "  line (imazu.way_back: los-course): off the route that line crosses ahead of a target the curved way back does\n"
    "  not, so the ship resumed, met the target again and re-planned: up to 4 resumes in a passing case, 11 in a slow\n"
    "  overtaking (COLREG Rule 8(b): avoid a succession of small alterations). With imazu.converging_steps (default\n"
    "  true) the steps go on to courses converging on the route at 30 degrees or less, each tested as the dogleg to the\n"
    "  route and along it and captured on the route course there; and a clear LOS way back steeper than 30 degrees is\n"
    "  taken at 30 degrees instead when that is clear too (a steep kinematic way back is optimistic: the ship slows and\n"
    "  lags in the turn). Without them, step courses stop at the route course: a held converging course would carry\n"
    "  the ship across the route, ahead of the traffic it avoids.\n"
    "  Variants compared in results/colav-imazu (scripts/imazu-variants.sh).\n"
    "- Pass: no target inside the own ship's Fujii-Tanaka domain (ellipse 4 L x 1.6 L semi-axes about the own ship),\n"
    "  COLREG-consistent side (the first cross-track excursion beyond imazu.side_threshold_m is to starboard when any\n"
    "  target is HO or GW at t = 0, Tam & Bucknall classes; never to port otherwise), goal reached, and back on the\n"
    "  route there (|cross-track| <= imazu.return_tolerance_m). Also reported: each target's Safe-Guard Ring entered.\n"
    "- Extra distance: distance sailed from the start to the goal minus the route's length (imazu.start_range_m + imazu.route_beyond_m, 12 NM by default).\n";

std::string report_md(const ImazuBatchResult& b, const ImazuOptions& o, const Ship& ship, const std::string& config,
                      double seconds) {
  int passed = 0;
  for (const ImazuRunResult& r : b.runs) passed += r.passed ? 1 : 0;
  std::ostringstream s;
  s << "# colav imazu: the Imazu (1987) problems with Yang's course change\n\n";
  s << "Own ship: `" << ship.name << "` (" << to_string(ship.model) << "), L = " << num(ship.length_m) << " m, trim speed "
    << fix(b.own_speed_mps, 3) << " m/s over ground. D = " << fix(o.passing_distance_m, 0) << " m, rudder "
    << num(rad_to_deg(o.rudder_rad)) << " deg. Config: " << (config.empty() ? "the defaults" : "`" + config + "`") << ". "
    << b.runs.size() << " cases on " << b.threads_used << " thread(s) in " << fix(seconds, 2) << " s; " << passed
    << " passed.\n\n";
  s << "## Choices where the sources are silent\n\n" << kChoices << "\n";
  s << "## Pass/fail\n\n| case | targets (class) | passed | min dist [m] | domain violations | turn side | COLREG side | "
       "first action [s] | alpha [deg] | max course change [deg] | max dev stb/port [m] | back on route | extra distance [m] "
       "| why not |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const ImazuRunResult& r : b.runs)
    s << "| " << r.case_number << " | " << r.targets.size() << " (" << classes(r) << ") | " << (r.passed ? "yes" : "**no**")
      << " | " << fix(least_distance(r), 0) << " | " << domain_violations(r) << " | " << to_string(r.turn_side) << " | "
      << (r.colreg_side_ok ? "ok" : "wrong") << " | " << (r.t_first_action_s ? fix(*r.t_first_action_s, 0) : "-") << " | "
      << fix(rad_to_deg(r.first_alpha_rad), 1) << " | " << fix(rad_to_deg(r.max_course_change_rad), 1) << " | "
      << fix(r.max_starboard_deviation_m, 0) << " / " << fix(r.max_port_deviation_m, 0) << " | "
      << (r.returned_to_route ? "yes" : "no") << " | " << (r.goal_reached ? fix(r.extra_distance_m, 0) : "-") << " | "
      << (r.failures.empty() ? "" : r.failures) << " |\n";
  s << "\n## Case table used\n\n| case | target courses [deg] (speed ratio) | note |\n|---|---|---|\n";
  for (int n : o.cases) {
    const colav::sim::ImazuCase& c = colav::sim::imazu_case(n);
    std::string t;
    for (const auto& x : c.targets)
      t += (t.empty() ? "" : ", ") + fix(rad_to_deg(x.course_rad), 0) + (x.speed_ratio != 1.0 ? " (" + num(x.speed_ratio) + ")" : "");
    s << "| " << n << " | " << t << " | " << c.note << " |\n";
  }
  return s.str();
}

// ---- plots and replays --------------------------------------------------------------------

const char* kPlotScript = R"gp(
if (!exists("out")) out = 'imazu.png'
if (!exists("title")) title = 'colav imazu'
set terminal pngcairo size 1000,1000 noenhanced font ',10'
set output out
set datafile separator ','
set grid
set size ratio -1
set title title
set xlabel 'east [NM]'
set ylabel 'north [NM]'
set key outside right top
plot route using 1:2 with lines lw 1 dt 3 lc rgb '#7f7f7f' title 'route', \
     own using 1:2 with lines lw 2 lc rgb '#1f4fbf' title 'own ship', \
     avoid using 1:2 with points pt 7 ps 0.3 lc rgb '#1f9f1f' title 'avoiding', \
     targets using 1:2 with lines lw 1 lc rgb '#bf1f1f' title 'targets', \
     cpa using 1:2 with lines lw 1 dt 2 lc rgb '#000000' title 'CPA', \
     lab using 1:2:3 with labels offset 0,0.8 textcolor rgb '#bf1f1f' notitle
)gp";

std::string plot_png(const ImazuRunResult& r, const ImazuOptions& o) {
  const double nm = 1.0 / kMetresPerNauticalMile;
  std::ostringstream route, own, avoid, targets, cpa, lab;
  route << 0.0 << ',' << -o.start_range_m * nm << '\n' << 0.0 << ',' << o.route_beyond_m * nm << '\n';
  for (const auto& s : r.trace) {
    own << s.own_y_m * nm << ',' << s.own_x_m * nm << '\n';
    if (s.avoiding) avoid << s.own_y_m * nm << ',' << s.own_x_m * nm << '\n';
  }
  if (avoid.str().empty()) avoid << "NaN,NaN\n";  // gnuplot needs a point in every file
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    for (const auto& s : r.trace) targets << s.targets_m[i].east * nm << ',' << s.targets_m[i].north * nm << '\n';
    targets << "\n\n";
    const ImazuTargetResult& t = r.targets[i];
    cpa << t.own_at_min_m.east * nm << ',' << t.own_at_min_m.north * nm << '\n'
        << t.target_at_min_m.east * nm << ',' << t.target_at_min_m.north * nm << "\n\n\n";
    lab << t.initial.east_m * nm << ',' << t.initial.north_m * nm << ",T" << i + 1 << ' ' << colav::to_string(t.encounter)
        << '\n';
  }
  const std::string title = "Imazu case " + std::to_string(r.case_number) + ": " + (r.passed ? "pass" : "FAIL") +
                            ", least distance " + fix(least_distance(r), 0) + " m, turn " + to_string(r.turn_side);
  return render_titled_png(kPlotScript,
                           {{"route", route.str()}, {"own", own.str()}, {"avoid", avoid.str()}, {"targets", targets.str()},
                            {"cpa", cpa.str()}, {"lab", lab.str()}},
                           title);
}

std::string replay_page(const ImazuRunResult& r, const ImazuOptions& o, const Ship& ship) {
  colav::Replay rp;
  rp.title = "colav imazu: case " + std::to_string(r.case_number) + " (" + classes(r) + ")";
  colav::ReplayShip own;
  own.name = "own (" + ship.name + ")";
  own.length_m = ship.length_m;
  own.beam_m = replay_beam_m(ship);
  for (const auto& s : r.trace) own.track.push_back({s.t_s, s.own_x_m, s.own_y_m, s.own_psi_rad});
  rp.ships.push_back(own);
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const ImazuTargetResult& t = r.targets[i];
    colav::ReplayShip ts;
    // Imazu gives the targets no particulars: drawn as large as the own ship.
    ts.name = "T" + std::to_string(i + 1) + " " + colav::to_string(t.encounter);
    ts.length_m = own.length_m;
    ts.beam_m = own.beam_m;
    for (const auto& s : r.trace) ts.track.push_back({s.t_s, s.targets_m[i].north, s.targets_m[i].east, t.initial.course_rad});
    rp.ships.push_back(ts);

    colav::SafeGuardRing ring;  // about the origin: the replay moves it with the target
    ring.course_rad = t.initial.course_rad;
    ring.rd_m = o.rd_m;
    ring.options = o.ring;
    colav::ReplayShape sg;
    sg.label = "T" + std::to_string(i + 1) + " Safe-Guard Ring";
    sg.outline = colav::safe_guard_ring_outline(ring);
    sg.ship = static_cast<int>(i + 1);
    colav::ReplayShape limit;
    limit.label = "T" + std::to_string(i + 1) + " limit area";
    limit.outline = colav::circle_outline(ring.limit_radius_m());
    limit.ship = static_cast<int>(i + 1);
    limit.dashed = true;
    rp.shapes.push_back(sg);
    rp.shapes.push_back(limit);
  }
  colav::FujiiTanakaDomain dom = o.domain;
  dom.length_m = ship.length_m;
  colav::ReplayShape ds;
  ds.label = "own Fujii-Tanaka domain";
  ds.outline = colav::domain_outline(dom);
  ds.ship = 0;
  ds.rotate_with_heading = true;
  ds.dashed = true;
  rp.shapes.push_back(ds);
  colav::ReplayShape route;
  route.label = "route";
  route.outline = {{-o.start_range_m, 0.0}, {o.route_beyond_m, 0.0}, {o.route_beyond_m, 0.5}, {-o.start_range_m, 0.5}};
  route.ship = -1;
  route.dashed = true;
  rp.shapes.push_back(route);

  // A CPA line per target; the closest target's is the main one (the slider mark and the button).
  std::size_t closest = 0;
  for (std::size_t i = 1; i < r.targets.size(); ++i)
    if (r.targets[i].min_distance_m < r.targets[closest].min_distance_m) closest = i;
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const ImazuTargetResult& t = r.targets[i];
    colav::ReplayCpa c;
    c.t_s = t.t_min_s;
    c.own_m = t.own_at_min_m;
    c.target_m = t.target_at_min_m;
    c.label = "CPA T" + std::to_string(i + 1) + " " + fix(t.min_distance_m, 0) + " m";
    if (i == closest) rp.cpa = c;
    else rp.other_cpas.push_back(c);
  }
  rp.legend.push_back({"case", std::to_string(r.case_number) + (r.passed ? " (pass)" : " (FAIL)")});
  if (!r.failures.empty()) rp.legend.push_back({"why not", r.failures});
  for (std::size_t i = 0; i < r.targets.size(); ++i) {
    const ImazuTargetResult& t = r.targets[i];
    rp.legend.push_back({"T" + std::to_string(i + 1),
                         std::string(colav::to_string(t.encounter)) + ", course " + fix(rad_to_deg(t.initial.course_rad), 0) +
                             " deg, " + fix(t.initial.speed_mps, 2) + " m/s; min distance " + fix(t.min_distance_m, 0) +
                             " m at " + fix(t.t_min_s, 0) + " s" + (t.domain_violated ? "; DOMAIN VIOLATED" : "") +
                             (t.ring_entered ? "; ring entered" : "")});
  }
  rp.legend.push_back({"D / rudder", fix(o.passing_distance_m, 0) + " m / " + num(rad_to_deg(o.rudder_rad)) + " deg stb"});
  rp.legend.push_back({"first action", r.t_first_action_s ? fix(*r.t_first_action_s, 0) + " s, alpha " +
                                                                fix(rad_to_deg(r.first_alpha_rad), 1) + " deg"
                                                          : std::string("none")});
  rp.legend.push_back({"max course change", fix(rad_to_deg(r.max_course_change_rad), 1) + " deg (" + std::to_string(r.plans) +
                                                " plans, " + std::to_string(r.infeasible_plans) + " infeasible)"});
  rp.legend.push_back({"turn side", std::string(to_string(r.turn_side)) + (r.colreg_side_ok ? " (COLREG ok)" : " (COLREG wrong)")});
  rp.legend.push_back({"deviation stb / port", fix(r.max_starboard_deviation_m, 0) + " / " + fix(r.max_port_deviation_m, 0) + " m"});
  rp.legend.push_back({"extra distance", r.goal_reached ? fix(r.extra_distance_m, 0) + " m" : std::string("goal not reached")});
  return colav::replay_html(rp);
}

}  // namespace

void apply_imazu_yaml(ImazuOptions& o, const std::string& text, const std::string& src) {
  const std::optional<YAML::Node> found = yaml_config_block(text, "imazu", src);
  if (!found) return;  // an empty file or block: the defaults
  const YAML::Node block = *found;
  const double d2r = colav::kPi / 180.0;
  static const std::set<std::string> kKeys = {
      "cases",          "start_range_m",      "route_beyond_m",  "passing_distance_m", "tcpa_trigger_s",
      "stand_on_trigger_s", "rudder_deg",     "max_course_change_deg", "course_step_deg", "replan_fraction",
      "replan_interval_s", "min_hold_s",      "lookahead_lengths", "side_threshold_m", "return_tolerance_m",
      "rd_m",           "dt_s",               "max_duration_s",  "sample_interval_s", "resume",
      "way_back",       "return_step_deg",    "converging_steps"};
  for (const auto& kv : block) {
    const std::string k = kv.first.as<std::string>();
    const std::string key = "imazu." + k;
    const YAML::Node& v = kv.second;
    require_known_key(kKeys, k, key, v, src);
    if (k == "cases") {
      std::vector<int> cases;
      for (double x : yaml_values(v, key, src)) {
        if (x != std::floor(x) || x < 1.0 || x > colav::sim::kImazuCaseCount)
          throw ConfigError(key, num(x), "every case must be a whole number in 1..22", src);
        cases.push_back(static_cast<int>(x));
      }
      o.cases = cases;
      continue;
    }
    if (k == "resume") {
      using colav::sim::ImazuResume;
      o.resume = yaml_choice<ImazuResume>(
          v, key, {{"clear-return", ImazuResume::clear_return}, {"past-cpa", ImazuResume::past_cpa}}, src);
      continue;
    }
    if (k == "converging_steps") {
      o.converging_steps = yaml_choice<bool>(v, key, {{"true", true}, {"false", false}}, src);
      continue;
    }
    if (k == "way_back") {
      using colav::sim::ImazuWayBack;
      o.way_back = yaml_choice<ImazuWayBack>(
          v, key, {{"los-path", ImazuWayBack::los_path}, {"los-course", ImazuWayBack::los_course}}, src);
      continue;
    }

    const double x = yaml_number(v, key, src);
    if (k == "start_range_m") o.start_range_m = x;
    else if (k == "route_beyond_m") o.route_beyond_m = x;
    else if (k == "passing_distance_m") o.passing_distance_m = x;
    else if (k == "tcpa_trigger_s") o.tcpa_trigger_s = x;
    else if (k == "stand_on_trigger_s") o.stand_on_trigger_s = x;
    else if (k == "rudder_deg") o.rudder_rad = x * d2r;
    else if (k == "max_course_change_deg") o.max_course_change_rad = x * d2r;
    else if (k == "course_step_deg") o.course_step_rad = x * d2r;
    else if (k == "return_step_deg") o.return_step_rad = x * d2r;
    else if (k == "replan_fraction") o.replan_fraction = x;
    else if (k == "replan_interval_s") o.replan_interval_s = x;
    else if (k == "min_hold_s") o.min_hold_s = x;
    else if (k == "lookahead_lengths") o.lookahead_lengths = x;
    else if (k == "side_threshold_m") o.side_threshold_m = x;
    else if (k == "return_tolerance_m") o.return_tolerance_m = x;
    else if (k == "rd_m") o.rd_m = x;
    else if (k == "dt_s") o.dt_s = x;
    else if (k == "max_duration_s") o.max_duration_s = x;
    else if (k == "sample_interval_s") o.sample_interval_s = x;
  }
}

std::vector<int> parse_case_flag(const std::string& text) {
  if (text == "all") {
    std::vector<int> v;
    for (int i = 1; i <= colav::sim::kImazuCaseCount; ++i) v.push_back(i);
    return v;
  }
  int n = 0;
  std::size_t used = 0;
  try {
    n = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || n < 1 || n > colav::sim::kImazuCaseCount)
    throw UsageError("--case", "must be a case number 1..22 or 'all', got '" + text + "'");
  return {n};
}

CLI::App* add_imazu_command(CLI::App& app, ImazuFlags& f) {
  CLI::App* g = app.add_subcommand(
      "imazu",
      "The 22 Imazu (1987) encounter problems (one, two and three targets; table of Sawada et al. 2021, see report.md\n"
      "for the sources and where they disagree): the own ship (default: the MMG container ship yang-container) starts at\n"
      "(-6, 0) NM heading 000 and follows its route north through the meeting point with LOS guidance and the PD\n"
      "autopilot; every target reaches the origin when the own ship would. It avoids with Yang's course change (all\n"
      "targets' constraints at once, starboard, fixed rudder then autopilot) and returns to the route. Writes into --out:\n"
      "cases.csv (the pass/fail table: least distance, domain violations, turn side, deviation, extra distance),\n"
      "targets.csv (per target), summary.json, report.md, one PNG per case and one self-contained HTML replay page per\n"
      "case under replay/. All files are written together or not at all.");
  g->footer("Config (--config FILE, YAML): an `imazu:` block with any of cases (a list or a range {from, to, step}),\n"
            "start_range_m, route_beyond_m, passing_distance_m, tcpa_trigger_s, stand_on_trigger_s, rudder_deg,\n"
            "max_course_change_deg, course_step_deg, replan_fraction, replan_interval_s, min_hold_s, lookahead_lengths,\n"
            "side_threshold_m, return_tolerance_m, rd_m, dt_s, max_duration_s, sample_interval_s, return_step_deg, converging_steps\n"
            "(true | false), way_back\n"
            "(los-path | los-course), resume (clear-return |\n"
            "past-cpa). Examples:\n"
            "  colav imazu --out imazu-out\n"
            "  colav imazu --case 13 --no-plots --out case13\n");
  g->add_option("--ship", f.ship, std::string("own ship: an embedded name (") + kShipNames + ") or a ship YAML file")
      ->capture_default_str();
  g->add_option("--config", f.config, "YAML file with an `imazu:` block (default: the built-in settings)");
  g->add_option("--case", f.which, "which case: 1..22 or all (overrides the config's imazu.cases)")
      ->capture_default_str()
      ->each([&f](const std::string&) { f.case_given = true; });
  g->add_option("--out", f.out_dir, "output directory (created when the run succeeds)")->required();
  g->add_flag("--no-plots", f.no_plots, "write no PNGs (gnuplot not needed)");
  g->add_flag("--no-replay", f.no_replay, "write no HTML replay pages (replay/*.html)");
  add_threads_option(*g, f.threads);
  return g;
}

int run_imazu(const ImazuFlags& f) {
  ImazuOptions o;
  if (!f.config.empty()) apply_imazu_yaml(o, read_config_text(f.config), f.config);
  if (f.case_given || f.which != "all") o.cases = parse_case_flag(f.which);
  Scenario sc = default_scenario(Mode::coastal);
  set_ship(sc, f.ship);
  const Ship& ship = sc.ship;
  o.threads = effective_threads(f.threads);
  colav::sim::validate(o, ship);
  if (!f.no_plots) require_gnuplot("the Imazu PNGs (use --no-plots to skip them)");
  check_out_dir(f.out_dir);

  const auto t0 = std::chrono::steady_clock::now();
  const ImazuBatchResult b = colav::sim::run_imazu(ship, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const ImazuRunResult& r : b.runs)
    if (r.diverged)
      throw SimulationError("Imazu case " + std::to_string(r.case_number) + ": the run diverged at t = " + num(r.duration_s) +
                            " s; nothing written");

  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("cases.csv", cases_csv(b));
  files.emplace_back("targets.csv", targets_csv(b));
  files.emplace_back("report.md", report_md(b, o, ship, f.config, seconds));
  json plots = json::array(), replays = json::array(), runs = json::array();
  for (const ImazuRunResult& r : b.runs) {
    runs.push_back(run_json(r));
    if (!f.no_plots) {
      files.emplace_back(case_tag(r.case_number) + ".png", plot_png(r, o));
      plots.push_back(case_tag(r.case_number) + ".png");
    }
    if (!f.no_replay) {
      files.emplace_back("replay/" + case_tag(r.case_number) + ".html", replay_page(r, o, ship));
      replays.push_back("replay/" + case_tag(r.case_number) + ".html");
    }
  }
  int passed = 0;
  for (const ImazuRunResult& r : b.runs) passed += r.passed ? 1 : 0;
  json doc = {{"tool", "colav"},
              {"version", kVersion},
              {"command", "imazu"},
              {"config", f.config.empty() ? json(nullptr) : json(f.config)},
              {"ship", own_ship_json(ship, b.own_speed_mps)},
              {"imazu", options_json(o)},
              {"case_table", "Sawada et al. 2021 as coded in TUD_RL MMG_Imazu; case 22 and the overtaken speed from an "
                             "IR-SIM transcription; least certain: cases 8, 12, 16, 22 (report.md)"},
              {"multi_target", "all constraints at once"},
              {"cases", b.runs.size()},
              {"passed", passed},
              {"threads", b.threads_used},
              {"elapsed_s", seconds},
              {"runs", runs},
              {"files", plots},
              {"replays", replays}};
  files.emplace_back("summary.json", dump_json(doc));
  commit_outputs(f.out_dir, std::move(files), !replays.empty());
  return kExitOk;
}

}  // namespace guidance::apps
