// Config boundary: strict keys, ranges that name key/value/range, embedded defaults,
// and a resolved config that loads back to the same scenario.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "guidance/config.hpp"
#include "guidance/simulate.hpp"

using namespace guidance;
using Catch::Matchers::Contains;

namespace {
Scenario from_yaml(const std::string& text) {
  Scenario s = apply_yaml_text(default_scenario(Mode::coastal), text, "test.yaml");
  validate(s);
  return s;
}
}  // namespace

TEST_CASE("embedded defaults are the paper's setting", "[config]") {
  const Scenario c = default_scenario(Mode::coastal);
  CHECK(c.mode == Mode::coastal);
  CHECK(c.criterion.penalty.enabled);
  CHECK(c.ship.speed_mps == 7.7);
  CHECK(c.ship.nomoto_K_per_s == 0.185);
  CHECK(c.ship.nomoto_T_s == 107.3);
  CHECK(c.ship.rudder_max_rad == Approx(deg_to_rad(35.0)).epsilon(1e-15));
  CHECK(c.ship.rudder_rate_max_radps == Approx(deg_to_rad(2.32)).epsilon(1e-15));
  CHECK(c.current.speed_mps == 0.75);
  CHECK(c.current.direction_deg == 90.0);
  CHECK(c.criterion.penalty.corridor_m == 10.0);
  CHECK(c.simulation.dt_s == 0.1);
  CHECK(c.los.K1 == 14.0);
  CHECK(c.los.K2 == 54.0);
  // The default path runs north (course 000), so a current toward 090 crosses it to starboard.
  const auto legs = make_legs(c.route);
  CHECK(legs.front().course == 0.0);
  REQUIRE_NOTHROW(validate(c));

  const Scenario o = default_scenario(Mode::ocean);
  CHECK(o.mode == Mode::ocean);
  CHECK_FALSE(o.criterion.penalty.enabled);
  CHECK(o.los.K1 == 1.0);
  CHECK(o.los.K2 == 72.0);
  CHECK(o.current.speed_mps == 0.75);  // ocean.yaml only states what differs
}

TEST_CASE("the committed configs/*.yaml files equal the embedded defaults", "[config]") {
  const std::string dir = std::string(GUIDANCE_SOURCE_DIR) + "/configs/";
  const Scenario file = load_scenario_file(dir + "coastal.yaml");
  CHECK(to_json(file) == to_json(default_scenario(Mode::coastal)));
  const Scenario ocean = load_scenario_file(dir + "ocean.yaml");
  CHECK(to_json(ocean) == to_json(default_scenario(Mode::ocean)));
  const Scenario peer = load_scenario_file(dir + "peer-benchmark.yaml");
  CHECK(peer.ship.rudder_rate_max_radps == 0.0);
  CHECK(peer.simulation.dt_s == 0.5);
}

TEST_CASE("mode override wins over the file's mode", "[config]") {
  const std::string dir = std::string(GUIDANCE_SOURCE_DIR) + "/configs/";
  const Scenario s = load_scenario_file(dir + "coastal.yaml", Mode::ocean);
  CHECK(s.mode == Mode::ocean);
  CHECK_FALSE(s.criterion.penalty.enabled);
}

TEST_CASE("the resolved config loads back to the same scenario", "[config][property]") {
  Scenario s = from_yaml(
      "guidance: {law: ilos, lookahead_lpp: 1.25, ilos_kappa: 0.35}\n"
      "current: {speed_mps: 0.5, direction_deg: 120, frame: paper-eq7}\n"
      "route: {waypoints_m: [[0, 0], [3000, 500], [9000, -200]], switch_distance_m: 150}\n"
      "criterion: {heading_error: desired-minus-heading, penalty: {form: linear, scale: 10}}\n");
  CHECK(s.los.lookahead_m == Approx(1.25 * 161.0));
  // JSON is YAML: feed the resolved config back in.
  const Scenario back = from_yaml(to_json(s).dump());
  CHECK(to_json(back) == to_json(s));
  CHECK(simulate(back).cost.J == simulate(s).cost.J);
}

TEST_CASE("unknown keys are rejected with the allowed keys listed", "[config][bad-input]") {
  CHECK_THROWS_WITH(from_yaml("current: {sped_mps: 1}\n"),
                    Contains("current.sped_mps") && Contains("unknown key") && Contains("speed_mps"));
  CHECK_THROWS_WITH(from_yaml("colour: red\n"), Contains("'colour'") && Contains("allowed"));
  CHECK_THROWS_AS(from_yaml("criterion: {penalty: {corridor: 5}}\n"), ConfigError);
}

TEST_CASE("out-of-range values name the key, the value and the range", "[config][bad-input]") {
  try {
    from_yaml("ship: {T_s: -5}\n");
    FAIL("negative T accepted");
  } catch (const ConfigError& e) {
    CHECK(e.key() == "ship.T_s");
    CHECK(e.value() == "-5");
    CHECK_THAT(e.allowed(), Contains("(0, 10000]"));
  }
  CHECK_THROWS_WITH(from_yaml("guidance: {K2: 0}\n"), Contains("guidance.K2") && Contains("> 0"));
  CHECK_THROWS_WITH(from_yaml("guidance: {K2: -1}\n"), Contains("guidance.K2") && Contains("-1"));
  CHECK_THROWS_WITH(from_yaml("simulation: {dt_s: 0.5, horizon_s: 0.2}\n"),
                    Contains("simulation.horizon_s") && Contains("0.2") && Contains(">= simulation.dt_s"));
  CHECK_THROWS_WITH(from_yaml("simulation: {dt_s: 0.3, horizon_s: 1}\n"), Contains("whole number of steps"));
  CHECK_THROWS_WITH(from_yaml("ship: {rudder_max_deg: 120}\n"), Contains("ship.rudder_max_deg") && Contains("(0, 90]"));
  CHECK_THROWS_WITH(from_yaml("route: {waypoints_m: [[0, 0]]}\n"), Contains("at least 2"));
  CHECK_THROWS_WITH(from_yaml("route: {waypoints_m: [[0, 0], [0, 0]]}\n"), Contains("route.waypoints_m[1]"));
  CHECK_THROWS_WITH(from_yaml("guidance: {law: pure-pursuit}\n"), Contains("paper, lookahead, ilos"));
  CHECK_THROWS_WITH(from_yaml("mode: harbour\n"), Contains("coastal, ocean"));
  CHECK_THROWS_WITH(from_yaml("guidance: {lookahead_m: 100, lookahead_lpp: 1}\n"), Contains("not both"));
}

TEST_CASE("NaN, infinity and non-numbers are rejected at the boundary", "[config][bad-input]") {
  CHECK_THROWS_WITH(from_yaml("guidance: {K1: .nan}\n"), Contains("guidance.K1") && Contains("finite"));
  CHECK_THROWS_WITH(from_yaml("current: {speed_mps: .inf}\n"), Contains("current.speed_mps") && Contains("finite"));
  CHECK_THROWS_WITH(from_yaml("guidance: {K1: fourteen}\n"), Contains("guidance.K1") && Contains("must be a number"));
  CHECK_THROWS_WITH(from_yaml("route: {waypoints_m: [[0, 0], [1, .nan]]}\n"), Contains("route.waypoints_m[1]"));
  // A NaN that arrives after parsing (a command-line override) is caught by validate().
  Scenario s = default_scenario(Mode::coastal);
  s.los.K1 = std::nan("");
  CHECK_THROWS_WITH(validate(s), Contains("guidance.K1") && Contains("nan"));
  s = default_scenario(Mode::coastal);
  s.current.direction_deg = INFINITY;
  CHECK_THROWS_WITH(validate(s), Contains("current.direction_deg"));
}

TEST_CASE("unreadable and malformed files are input errors", "[config][bad-input]") {
  CHECK_THROWS_AS(load_scenario_file("/nonexistent/scenario.yaml"), InputError);
  const std::string path = "test_config_malformed.yaml";
  {
    std::ofstream(path) << "guidance: {K1: [1, 2\n";
  }
  CHECK_THROWS_AS(load_scenario_file(path), InputError);
  std::remove(path.c_str());
  CHECK_THROWS_WITH(from_yaml("ship: titanic\n"), Contains("unknown ship") && Contains("mariner"));
}

#include "guidance/gain_export.hpp"

TEST_CASE("exported floats always carry a decimal point and read back exactly", "[export]") {
  for (double v : {60.0, 14.0, 1.0, 0.0, -3.0, 2.5e-5, 3e-5, 0.185, 1e20, 127.11455986320482, 0.040491638646268}) {
    const std::string s = float_literal(v);
    INFO(v << " -> " << s);
    CHECK(s.find('.') != std::string::npos);
    CHECK(std::strtod(s.c_str(), nullptr) == v);
  }
  CHECK(float_literal(60.0) == "60.0");
  CHECK(float_literal(0.02) == "0.02");
}
