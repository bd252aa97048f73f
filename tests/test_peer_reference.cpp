// configs/peer-benchmark.yaml reproduces the Python peer's pinned scenario: its
// reference table (shared/peers/README.md, section 4) is a source outside our code.
#include <catch2/catch.hpp>

#include <cmath>

#include "guidance/config.hpp"
#include "guidance/simulate.hpp"

using namespace guidance;

namespace {
Scenario peer_scenario(Mode mode) {
  Scenario sc = apply_yaml_text(default_scenario(Mode::coastal), *embedded_config_text("peer-benchmark"), "peer-benchmark");
  set_mode(sc, mode);
  validate(sc);
  return sc;
}
double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }
}  // namespace

TEST_CASE("peer-benchmark reproduces the peer's reference J at the six gain pairs to 1e-9", "[peer][golden]") {
  struct Row {
    double K1, K2, J, J_koyama, penalty, final_pe;
  };
  // Copied from shared/peers/README.md section 4 (printed with 11 significant digits).
  const Row rows[] = {
      {0.1, 100, 1.9028623881e+06, 1.6094111108e-03, 1.9028623864e+06, 613.7630},
      {1.0, 10, 4.7343819744e+03, 2.8788702256e-01, 4.7340940874e+03, 10.8466},
      {1.0, 50, 1.1285371642e+04, 9.6107310892e-03, 1.1285362031e+04, 37.6792},
      {5.0, 20, 2.9729316852e+05, 1.4614747635e+00, 2.9729170705e+05, -138.4636},
      {10.0, 5, 5.3078529943e+05, 1.4942237683e+00, 5.3078380521e+05, 82.6232},
      {30.0, 1, 5.8624763785e+05, 1.5240528953e+00, 5.8624611379e+05, 403.5611},
  };
  const Scenario base = peer_scenario(Mode::coastal);
  REQUIRE(base.steps() == 3000);
  for (const Row& row : rows) {
    Scenario sc = base;
    sc.los.K1 = row.K1;
    sc.los.K2 = row.K2;
    const RunResult<double> r = simulate(sc);
    INFO("K1 = " << row.K1 << ", K2 = " << row.K2 << ", J = " << r.cost.J);
    // The table has 11 significant digits, so 1e-9 relative is within its rounding.
    CHECK(rel(r.cost.J, row.J) < 1e-9);
    CHECK(rel(r.cost.J_koyama, row.J_koyama) < 1e-9);
    CHECK(rel(r.cost.penalty, row.penalty) < 1e-9);
    CHECK(std::abs(r.metrics.final_cross_track_m - row.final_pe) < 6e-5);
  }
}

TEST_CASE("peer-benchmark in ocean (open) mode scores Koyama only", "[peer][golden]") {
  Scenario sc = peer_scenario(Mode::ocean);
  sc.los.K1 = 1.0;
  sc.los.K2 = 10.0;
  const RunResult<double> r = simulate(sc);
  CHECK(r.cost.penalty == 0.0);
  CHECK(rel(r.cost.J, 2.8788702256e-01) < 1e-9);
}
