// The batch entry point: the same numbers as single runs, at any thread count.
#include <catch2/catch.hpp>

#include <random>

#include "guidance/batch.hpp"
#include "guidance/config.hpp"

using namespace guidance;

TEST_CASE("batch evaluation equals single runs and does not depend on the thread count", "[batch][property]") {
  Scenario sc = default_scenario(Mode::coastal);
  sc.simulation.horizon_s = 300.0;
  const PreparedScenario ps(sc);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> k1(0.1, 30.0), k2(1.0, 100.0);
  std::vector<LosGains<double>> cands;
  for (int i = 0; i < 37; ++i) cands.push_back({k1(rng), k2(rng), 241.5, 0.2});

  const auto one = evaluate_batch(ps, cands, {1});
  const auto two = evaluate_batch(ps, cands, {2});
  const auto three = evaluate_batch(ps, cands, {3});
  REQUIRE(one.size() == cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i) {
    Scenario s1 = sc;
    s1.los.K1 = cands[i].K1;
    s1.los.K2 = cands[i].K2;
    const double single = simulate(s1).cost.J;
    CHECK(one[i].cost.J == single);  // bitwise: the same code path, no reduction across candidates
    CHECK(two[i].cost.J == single);
    CHECK(three[i].cost.J == single);
    CHECK(one[i].metrics.max_abs_cross_track_m == two[i].metrics.max_abs_cross_track_m);
  }
}

TEST_CASE("a diverging run scores a large finite cost instead of NaN", "[batch][bad-input]") {
  Scenario sc = default_scenario(Mode::coastal);
  sc.simulation.horizon_s = 10.0;
  const PreparedScenario ps(sc);
  const std::vector<LosGains<double>> cands = {{std::nan(""), 54.0, 241.5, 0.2}, {14.0, 54.0, 241.5, 0.2}};
  const auto r = evaluate_batch(ps, cands);
  CHECK(r[0].metrics.diverged);
  CHECK(r[0].cost.J == kDivergedCost);
  CHECK_FALSE(r[1].metrics.diverged);
  CHECK(std::isfinite(r[1].cost.J));
}
