// The 22 Imazu (1987) encounter problems run with the toolkit's ships: the own ship follows a
// route north through the meeting point with libguidance's LOS guidance and PD autopilot, avoids
// the targets with Yang's course change (seed 000, libcolav course_change) and returns to the
// route. The targets run straight at constant velocity (Imazu's targets do not manoeuvre).
//
// The case table. Imazu's own publication (1987, in Japanese) was not available; the table is the
// one of Sawada, Sato & Majima (2021, J. Mar. Sci. Technol., "Automatic ship collision avoidance
// using deep reinforcement learning with LSTM"), as coded in the open-source TUD_RL environments
// (MarWaltz/TUD_RL, envs MMG_Imazu: "the 22 ship encounter situations of Imazu (1987) as detailed
// in Sawada et al. (2021)"), cross-checked against a second public transcription (an IR-SIM
// scenario generator, "Imazu problem ... Table 4", positions in NM). Both agree on the frame:
// own ship at (-6, 0) NM (north, east) heading 000, every ship at the origin at the same time, the
// targets given by their course; an overtaken target is slower. Where they disagree (see `note` of
// each case; the least certain cases are 8, 12, 16 and 22):
//  - case 8 is identical to case 5 (head-on + crossing from starboard) in BOTH sources; kept, so
//    the table has 22 entries, but it adds no new geometry;
//  - case 12: TUD_RL {180, 315, 350} deg, IR-SIM {180, 010, 315} deg; TUD_RL's other (Fossen)
//    environment even has it as a two-target case {315, 350}. TUD_RL's MMG version is used;
//  - case 16: the 045 deg target at full speed (TUD_RL) or slow, 4.2 NM out (IR-SIM); TUD_RL used;
//  - case 22: TUD_RL repeats case 15 verbatim {000 slow, 315, 270}; IR-SIM has {000 slow, 270,
//    330}, a distinct case: IR-SIM's used;
//  - the overtaken target's speed: TUD_RL runs it at a lower propeller speed (0.7 against 1.8 rps
//    of KVLCC2, no speed given); IR-SIM places it 4.2 NM from the origin, i.e. 0.7 of the own
//    speed. 0.7 is used.
// The IR-SIM file's speed column (u = north offset / 2) contradicts its own positions and is
// ignored. So: equal-speed targets start 6 NM from the origin (their range to the own ship varies:
// 12 NM head-on), the slow one 0.7 x 6 = 4.2 NM.
//
// Extension of Yang's model to several targets: ALL CONSTRAINTS AT ONCE, not most dangerous
// first. A target triggers avoidance when, on the way the own ship would go (the LOS way back
// when following the route, the commanded course when avoiding), its DCPA < D with 0 < TCPA <
// tcpa_trigger_s (stand-on targets only from stand_on_trigger_s: Rule 17(a)(ii), act when the
// give-way vessel does not). The plan then takes the smallest starboard course change that keeps
// every target within the horizon at >= D: the largest of the targets' exact Yang alphas
// (course_change, starboard), checked against all the others and, where it is not enough, raised in
// course_step_rad steps up to max_course_change_rad (the total deviation from the route course).
// When no such course exists, the course that maximises the least predicted pass is taken and the
// plan is counted as infeasible. Why not most-dangerous-first: a turn sized for one target alone
// can steer straight into another (Imazu 12-22 are built for that).
//
// The way back (way_back = los_path, the default): the path LOS guidance takes to the route,
// predicted kinematically (the ship on the LOS course at once, constant speed, 10 s midpoint
// steps over the horizon, tested once a second) and tested stretch by stretch for a closing pass
// below D; within 10 m of the route, the LOS course's straight line. way_back = los_course (the
// first version) tests the LOS course of the moment as a straight line: off the route that line
// crosses ahead of a target the curved way back does not, so the ship resumed, met the target
// again on the way and re-planned: up to 4 resumes in a passing case, 11 in a slow overtaking.
//
// The manoeuvre (Yang's, as in encounter_run.hpp): the fixed starboard rudder rudder_rad until the
// heading reaches the commanded course, then the PD autopilot holds it. While avoiding, a predicted
// pass below replan_fraction x D (the turn is not instant) re-plans from the commanded course,
// only further to starboard. Resume (resume = clear_return, the default): the way back passes
// every target at >= D, and the course has been held for min_hold_s; then LOS guidance takes over
// again (resume = past_cpa also waits until every target that caused a plan is past its CPA on the
// commanded course: the rule of the first version, which kept the ship on its avoidance course for
// the whole of a slow overtaking). While the way back still conflicts, the ship steps back towards
// the route at most every min_hold_s: to the course route course + k return_step_rad (k whole)
// nearest the LOS course, at least one step from the held course (the route course itself: 1
// degree or more), on which everybody passes at >= D over twice the trigger horizon (a step is
// held until the way back clears; a held course is a straight line, so that test is exact). With
// converging_steps (the default) the steps go on past the route course to courses converging on
// the route at 30 degrees or less: such a course is tested as the dogleg it is (straight to the
// route, then along it, sampled like the LOS way back) and the ship is captured on the route
// course when it gets there (within 10 m). And when the LOS way back is clear but steeper than 30
// degrees, the ship returns at 30 degrees instead if that is clear too, and resumes once the LOS
// way back is no steeper: the kinematic prediction of a steep way back is optimistic (the ship
// slows and lags in the turn). Without converging_steps, never past the route course: a held
// converging course would carry the ship across the route, ahead of the traffic it avoids (it did
// in case 1, before the capture), and the LOS way back does all the converging. What the rules give
// (results/colav-imazu, scripts/imazu-variants.sh): 16 of 22 pass with the first version
// (weaving: up to 4 resumes in a passing case, 11 in a failing one), 17 with converging_steps
// false and 17 with the default, every passing case one manoeuvre; the extra distance of the
// passing cases is 56 km summed without steps, 35.5 km without converging steps, 31.5 km with
// them. Steps of 20 and 30 degrees pass the same 17; 10, 45 and 90 degrees lose case 3 (its way
// back is marginal: 27 m off at the goal without converging). The five failures (7, 15, 17, 20, 22:
// an overtaken target at 0.7 of the own speed on the route and one or two more) end 0.27-2.9 km
// off the route at the goal (2.0-2.9 km without converging steps); with the goal 12 NM past the
// meeting point (route_beyond_m) all 22 pass, 17 and 20 with a second avoidance of the
// overtaken ship after resuming on a steep way back.
//
// Measured per target: least distance (refined inside each step), Fujii-Tanaka domain of the own
// ship violated (and for how long), the target's Safe-Guard Ring entered; per case: the side of
// the first departure from the route, COLREG consistency (starboard when any target is HO or GW at
// t = 0), largest cross-track deviation each side, extra distance sailed to the goal, whether the
// ship is back on the route there. Pure: nothing printed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "colav/angles.hpp"
#include "colav/domain.hpp"
#include "colav/encounter.hpp"
#include "colav/safe_guard_ring.hpp"
#include "colav/ship_state.hpp"
#include "colav/vec2.hpp"
#include "guidance/pd_autopilot.hpp"
#include "guidance/ship.hpp"

namespace colav::sim {

inline constexpr int kImazuCaseCount = 22;

struct ImazuTarget {
  double course_rad = 0.0;   // course over ground, clockwise from north
  double speed_ratio = 1.0;  // speed / the own ship's speed over ground (0.7: the overtaken ship)
};

struct ImazuCase {
  int number = 0;                    // 1..22
  std::vector<ImazuTarget> targets;  // 1, 2 or 3
  std::string note;                  // where the sources disagree (empty: they agree)
};

// The 22 cases, in order (index = number - 1).
const std::vector<ImazuCase>& imazu_cases();
// Case `number` (1..22); std::out_of_range otherwise.
const ImazuCase& imazu_case(int number);

// When the own ship leaves its avoidance course for LOS guidance (see the header comment).
enum class ImazuResume {
  clear_return,  // the way back passes every target at >= D
  past_cpa,      // and every target that caused a plan is past its CPA on the commanded course
};
const char* to_string(ImazuResume r);  // "clear-return", "past-cpa"

// What "the way back" is when the trigger and the resume test it (see above).
enum class ImazuWayBack {
  los_path,    // the path LOS guidance takes back to the route (kinematic, 5 s steps)
  los_course,  // the LOS course of the moment as a straight line (the first version)
};
const char* to_string(ImazuWayBack w);  // "los-path", "los-course"

struct ImazuOptions {
  std::vector<int> cases = [] {                      // which cases to run (1..22), in this order
    std::vector<int> v;
    for (int i = 1; i <= kImazuCaseCount; ++i) v.push_back(i);
    return v;
  }();
  double start_range_m = 6.0 * kMetresPerNauticalMile;  // own start south of the meeting point (Imazu: 6 NM)
  double route_beyond_m = 6.0 * kMetresPerNauticalMile; // the route (and the goal) this far north of it
  double passing_distance_m = kMetresPerNauticalMile;   // D of Yang's course change (1 NM, open sea)
  double tcpa_trigger_s = 900.0;          // act on a give-way target (HO, GW, OT) when TCPA is below this [s]
  double stand_on_trigger_s = 480.0;      // act on a stand-on target only below this (Rule 17(a)(ii)) [s]
  double rudder_rad = deg_to_rad(20.0);   // fixed starboard rudder of the avoidance turn; <= the ship's limit
  double max_course_change_rad = deg_to_rad(90.0);  // largest deviation from the route course a plan may take
  double course_step_rad = deg_to_rad(1.0);  // scan step where the targets' own alphas conflict
  double replan_fraction = 0.9;           // re-plan while avoiding when a predicted pass < this x D
  double replan_interval_s = 10.0;        // ... at most this often [s]
  double min_hold_s = 30.0;               // hold an avoidance course at least this long [s]
  ImazuResume resume = ImazuResume::clear_return;  // when LOS guidance takes over again (see above)
  ImazuWayBack way_back = ImazuWayBack::los_path;   // the way back the trigger and the resume test
  double return_step_rad = deg_to_rad(30.0);        // step back towards the route in these steps while the way back conflicts; 0 = hold
  bool converging_steps = true;                      // steps may converge on the route at <= 30 deg (tested as the dogleg, captured on the route)
  double lookahead_lengths = 3.0;         // LOS look-ahead Delta = this x own length (proportional LOS)
  double side_threshold_m = 50.0;         // the first cross-track excursion beyond this names the turn side [m]
  double return_tolerance_m = 50.0;       // back on the route: |cross-track| below this at the goal [m]
  double rd_m = 400.0;                    // tip of each target's Safe-Guard Ring (400 m: a circle, Table 2 ratio 1)
  SafeGuardRingOptions ring{};            // limit area 600 m, ring width 100 m (seed 000)
  FujiiTanakaDomain domain{};             // own ship's domain; length_m is replaced by the ship's length
  double dt_s = 0.1;                      // RK4 step; guidance, autopilot and decisions once per step [s]
  double max_duration_s = 5400.0;         // hard stop when the goal is not reached [s]
  double sample_interval_s = 5.0;         // spacing of the trace (plots, replays); 0 = every step [s]
  guidance::PdGains autopilot{};          // PD defaults (kp 2, kd 60 s, error form, trim feed-forward)
  int threads = 0;                        // OpenMP threads; 0 = OpenMP's default
};

// Throws guidance::ConfigError naming the key (imazu.cases, imazu.rudder_deg, imazu.dt_s, ...), the
// value and the allowed range: no cases or a case outside 1..22, a rudder the ship cannot reach,
// non-finite or out-of-range values, stand_on_trigger_s above tcpa_trigger_s.
void validate(const ImazuOptions& options, const guidance::Ship& ship);

// Where everybody starts: the own ship at start_range_m south of the origin heading 000 at its
// trim speed over ground; each target at speed ratio x that speed, placed on its course so that it
// reaches the origin when the own ship does (meet_time_s).
struct ImazuGeometry {
  ShipState own;                  // at t = 0, course = trim course over ground on heading 000
  double meet_time_s = 0.0;       // start_range_m / own speed
  std::vector<ShipState> targets;
};
ImazuGeometry imazu_geometry(const ImazuCase& c, double own_speed_mps, const ImazuOptions& options);

enum class ImazuSide { none, starboard, port };
const char* to_string(ImazuSide side);  // "none", "starboard", "port"

struct ImazuSample {
  double t_s = 0.0;
  double own_x_m = 0.0;          // north [m]
  double own_y_m = 0.0;          // east [m]
  double own_psi_rad = 0.0;      // heading [rad]
  double own_delta_rad = 0.0;    // rudder at the ship, + starboard [rad]
  double cross_track_m = 0.0;    // + = starboard of the route [m]
  bool avoiding = false;         // an avoidance course is being steered
  std::vector<Vec2> targets_m;   // every target's position
};

struct ImazuTargetResult {
  ShipState initial;                        // at t = 0
  EncounterClass encounter = EncounterClass::SF;  // Tam & Bucknall class at t = 0
  OwnRole role = OwnRole::none;             // the own ship's role at t = 0
  double min_distance_m = 0.0;              // least distance between the reference points [m]
  double t_min_s = 0.0;                     // when [s]
  Vec2 own_at_min_m;                        // both positions then
  Vec2 target_at_min_m;
  bool domain_violated = false;             // inside the own ship's Fujii-Tanaka domain at some step
  double domain_time_s = 0.0;               // for how long [s]
  bool ring_entered = false;                // the own ship strictly inside this target's Safe-Guard Ring
  bool caused_avoidance = false;            // in conflict at some plan
};

struct ImazuRunResult {
  int case_number = 0;
  std::vector<ImazuTargetResult> targets;
  std::vector<ImazuSample> trace;           // every sample_interval_s, plus the last step
  double own_speed_mps = 0.0;               // trim speed over ground
  double meet_time_s = 0.0;                 // nominal time at the origin
  std::optional<double> t_first_action_s;   // first plan
  std::optional<int> first_target;          // the target (0-based) with the smallest TCPA in conflict then
  double first_alpha_rad = 0.0;             // the first plan's course change (starboard, >= 0)
  double max_course_change_rad = 0.0;       // largest commanded deviation from the route course
  int plans = 0;                            // plans made (first + re-plans)
  int infeasible_plans = 0;                 // plans with no course passing every target at >= D
  std::optional<double> t_resumed_s;        // last return to LOS guidance
  int return_steps = 0;                     // course changes back towards the route before a resume
  int resumes = 0;                          // returns to LOS guidance (1 for one clean manoeuvre)
  double max_starboard_deviation_m = 0.0;   // largest cross-track error to starboard [m]
  double max_port_deviation_m = 0.0;        // ... to port (a positive number) [m]
  ImazuSide turn_side = ImazuSide::none;    // side of the first excursion beyond side_threshold_m
  bool colreg_side_ok = false;              // starboard when a target is HO or GW; never port otherwise
  bool goal_reached = false;                // along-track reached the route's end
  double final_cross_track_m = 0.0;         // cross-track error at the end [m]
  bool returned_to_route = false;           // goal reached with |cross-track| <= return_tolerance_m
  double distance_sailed_m = 0.0;           // along the own track to the end [m]
  double extra_distance_m = 0.0;            // distance sailed - route length (goal reached only) [m]
  double duration_s = 0.0;                  // simulated time
  bool diverged = false;                    // the state left the finite numbers
  bool passed = false;                      // no domain violation, COLREG side, back on the route, goal
  std::string failures;                     // why not passed ("; "-separated), empty when passed
};

// One case on `ship` (any model, through guidance::with_plant). Does not validate() the options
// beyond what the physics needs: call validate() first (run_imazu does).
ImazuRunResult run_imazu_case(const guidance::Ship& ship, const ImazuCase& c, const ImazuOptions& options);

struct ImazuBatchResult {
  std::vector<ImazuRunResult> runs;  // in options.cases order
  double own_speed_mps = 0.0;        // trim speed over ground
  int threads_used = 1;              // OpenMP threads that ran the cases
};

// validate()s, then runs every case, OpenMP parallel over cases; each case is deterministic and
// stored at its index, so the result is identical at any thread count. A case that throws makes
// the whole call throw (the first failing case by index): a caller writes nothing.
ImazuBatchResult run_imazu(const guidance::Ship& ship, const ImazuOptions& options);

}  // namespace colav::sim
