// The batch entry point: the same numbers as single runs, at any thread count.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "guidance/batch.hpp"
#include "guidance/config.hpp"

using namespace guidance;

TEST_CASE("scalar batch evaluation equals single runs and does not depend on the thread count", "[batch][property]") {
  Scenario sc = default_scenario(Mode::coastal);
  sc.simulation.horizon_s = 300.0;
  const PreparedScenario ps(sc);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> k1(0.1, 30.0), k2(1.0, 100.0);
  std::vector<LosGains<double>> cands;
  for (int i = 0; i < 37; ++i) cands.push_back({k1(rng), k2(rng), 241.5, 0.2});

  const auto one = evaluate_batch(ps, cands, {1, BatchPath::scalar});
  const auto two = evaluate_batch(ps, cands, {2, BatchPath::scalar});
  const auto three = evaluate_batch(ps, cands, {3, BatchPath::scalar});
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

#include "guidance/config.hpp"

namespace {
Scenario peer() {
  Scenario s = apply_yaml_text(default_scenario(Mode::coastal), *embedded_config_text("peer-benchmark"), "peer-benchmark");
  validate(s);
  return s;
}
double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }
}  // namespace

TEST_CASE("the SIMD batch path agrees with the scalar reference to 1e-12 and does not depend on threads", "[batch][simd]") {
  if (!simd_path_available(PreparedScenario(peer()))) {
    WARN("no AVX2 on this CPU or GUIDANCE_SIMD off: SIMD path not tested");
    return;
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> k1(0.1, 30.0), k2(1.0, 100.0);
  for (int variant = 0; variant < 8; ++variant) {
    Scenario sc = peer();
    // 2 s steps: a stage's heading step d = c*h*r exceeds lane_math's kSmallStep for the candidates
    // that turn hard, so within one pack some lanes take the rotation and others the full sine;
    // every path must still choose per candidate alike (bit for bit on this north leg).
    if (variant == 7) sc.simulation.dt_s = 2.0;
    if (variant == 1) set_mode(sc, Mode::ocean);
    if (variant == 2) sc = default_scenario(Mode::coastal);  // dt 0.1, rate limit on
    if (variant == 3) {
      sc.los.law = LosLaw::ilos;
      sc.criterion.heading_error = HeadingErrorDef::desired_minus_heading;
      sc.criterion.penalty.form = PenaltyForm::linear;
    }
    if (variant == 5) {
      sc = default_scenario(Mode::coastal);  // rate limit on, oblique leg below
      sc.autopilot.derivative = DerivativeForm::measurement;
    }
    // The error-form derivative (the default) on the oblique leg: kd/dt = 600 multiplies the
    // few-ulp difference between the two cross-track forms at every step, inside a rate-limit
    // cycle; the bound below is looser for that variant only.
    if (variant == 6) sc = default_scenario(Mode::coastal);
    if (variant >= 4 && variant <= 6) {  // a leg that is not due north, a current at an angle
      sc.route.waypoints = {{0, 0}, {14000, 9000}};
      sc.current.direction_deg = 130.0;
      sc.simulation.horizon_s = 600.0;
      // Score the whole run: with the default window (from the 500 s settling time) the penalty's
      // mean is over the last 100 s only, and the cross-track forms' few ulp at the corridor edge
      // weigh six times as much in it. Variant 2 checks the window itself, bit for bit.
      sc.criterion.penalty.start_s = 0.0;
    }
    validate(sc);
    const PreparedScenario ps(sc);
    std::vector<LosGains<double>> cands;
    for (int i = 0; i < 41; ++i) cands.push_back({k1(rng), k2(rng), 60.0 + 10.0 * i, 0.05 * (i % 7)});
    const auto ref = evaluate_batch(ps, cands, {1, BatchPath::scalar});
    const auto fast1 = evaluate_batch(ps, cands, {1, BatchPath::simd});
    const auto fast2 = evaluate_batch(ps, cands, {2, BatchPath::simd});
    const auto avx2 = evaluate_batch(ps, cands, {2, BatchPath::simd_avx2});  // the 4-lane kernel too
    const auto kernel = evaluate_batch(ps, cands, {2, BatchPath::scalar_kernel});
    double worst = 0.0;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      INFO("variant " << variant << ", candidate " << i << ": K1 " << cands[i].K1 << ", K2 " << cands[i].K2);
      CHECK(fast1[i].cost.J == fast2[i].cost.J);  // identical at any thread count
      // Every kernel evaluates lane_math's sin/atan and the physics templates with the same
      // operations as the reference (no FMA contraction), so where the cross-track form does the
      // reference's arithmetic exactly (a north-running leg: Pe' = u*sin(psi - 0) + Vp is y') the
      // results are bit-identical, limit cycles included.
      if (variant < 4 || variant == 7) {
        CHECK(kernel[i].cost.J == ref[i].cost.J);
        CHECK(fast1[i].cost.J == ref[i].cost.J);
        CHECK(avx2[i].cost.J == ref[i].cost.J);
        CHECK(fast1[i].cost.penalty == ref[i].cost.penalty);
        CHECK(fast1[i].metrics.final_cross_track_m == ref[i].metrics.final_cross_track_m);
        CHECK(fast1[i].metrics.saturation_time_s == ref[i].metrics.saturation_time_s);
      }
      // On an oblique leg the kernel's Pe comes from Pe' = u*sin(psi - chi) + Vp and the
      // reference's from rotating (x, y): equal in exact arithmetic, a few ulp apart in doubles.
      worst = std::max({worst, rel(kernel[i].cost.J, ref[i].cost.J), rel(fast1[i].cost.J, ref[i].cost.J),
                        rel(avx2[i].cost.J, ref[i].cost.J), rel(fast1[i].cost.J_koyama, ref[i].cost.J_koyama)});
      CHECK(std::abs(fast1[i].metrics.final_cross_track_m - ref[i].metrics.final_cross_track_m) <
            1e-9 * (1 + std::abs(ref[i].metrics.final_cross_track_m)));
    }
    INFO("variant " << variant << " worst relative difference in J: " << worst);
    CHECK(worst < (variant == 6 ? 1e-9 : 1e-12));
  }
}
