// Optimisers: the GA's selection pressure, seeds and budgets; NLopt and Ceres on the
// same problem; the least-squares form; the paper's gains as a bar to clear.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "guidance/config.hpp"
#include "guidance/opt/ceres_adapter.hpp"
#include "guidance/opt/ga.hpp"
#include "guidance/opt/nlopt_adapter.hpp"
#include "guidance/opt/optimizer.hpp"

using namespace guidance;
using namespace guidance::opt;
using Catch::Matchers::Contains;

namespace {
Scenario peer(double horizon_s = 1500.0) {
  Scenario s = apply_yaml_text(default_scenario(Mode::coastal), *embedded_config_text("peer-benchmark"), "peer-benchmark");
  s.simulation.horizon_s = horizon_s;
  validate(s);
  return s;
}
// Share of spins that pick index i.
std::vector<double> pick_share(const std::vector<double>& f, int spins) {
  std::vector<double> cum(f.size());
  std::partial_sum(f.begin(), f.end(), cum.begin());
  std::vector<double> share(f.size(), 0.0);
  Rng rng(99);
  for (int k = 0; k < spins; ++k) share[roulette_spin(cum, rng.uniform())] += 1.0 / spins;
  return share;
}
}  // namespace

TEST_CASE("rank scaling keeps selection pressure when every J is nearly equal", "[ga][selection]") {
  // 50 individuals whose J differ by 1e-10 relative, as near the end of a coastal run.
  std::vector<double> J(50);
  for (int i = 0; i < 50; ++i) J[i] = 2721.1203 * (1.0 + 1e-10 * ((i * 17) % 50));
  const auto best = std::min_element(J.begin(), J.end()) - J.begin();
  const auto worst = std::max_element(J.begin(), J.end()) - J.begin();

  const auto f = roulette_fitness(J, FitnessScaling::rank, 2.0);
  CHECK(f[best] == Approx(2.0));
  CHECK(f[worst] == Approx(0.0).margin(1e-15));
  const auto share = pick_share(f, 200000);
  CHECK(share[best] > 0.03);          // expected 2/50 = 0.04
  CHECK(share[worst] < 0.001);        // expected 0
  CHECK(share[best] > 10 * (share[worst] + 1e-3));

  // The window scaling is relative to the spread too, so it also keeps pressure.
  const auto fw = pick_share(roulette_fitness(J, FitnessScaling::window, 2.0), 200000);
  CHECK(fw[best] > 5 * fw[worst]);

  // The textbook 1/(1+J) is flat here: this is why it is not the default.
  const auto fi = roulette_fitness(J, FitnessScaling::inverse, 2.0);
  CHECK(fi[best] / fi[worst] < 1.0 + 1e-8);
}

TEST_CASE("roulette fitness survives non-finite J and equal J", "[ga][selection]") {
  const std::vector<double> J = {1.0, INFINITY, 3.0, 1e300};
  for (auto s : {FitnessScaling::rank, FitnessScaling::window, FitnessScaling::inverse}) {
    const auto f = roulette_fitness(J, s, 2.0);
    for (double v : f) CHECK((std::isfinite(v) && v >= 0.0));
    CHECK(std::accumulate(f.begin(), f.end(), 0.0) > 0.0);
  }
  const std::vector<double> same(5, 7.0);
  const auto f = roulette_fitness(same, FitnessScaling::window, 2.0);
  CHECK(std::accumulate(f.begin(), f.end(), 0.0) > 0.0);
}

TEST_CASE("the GA's generator is a fixed stream in [0, 1)", "[ga][rng]") {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.uniform();
    CHECK(x == b.uniform());
    CHECK((x >= 0.0 && x < 1.0));
    differs = differs || (x != c.uniform());
  }
  CHECK(differs);
  // std::mt19937_64's 10000th output is fixed by the C++ standard: 9981545732273789042.
  std::mt19937_64 g(5489u);
  g.discard(9999);
  CHECK(g() == 9981545732273789042ULL);
}

TEST_CASE("the same seed gives the same GA history at 1, 2 and 3 threads", "[ga][reproducible]") {
  const Scenario sc = peer(300.0);
  GaOptions o;
  o.population = 20;
  o.generations = 8;
  o.seed = 2024;
  OptimResult runs[3];
  for (int t = 1; t <= 3; ++t) {
    const LosTuningProblem p(sc, sc.tuning.bounds, t);
    runs[t - 1] = run_ga(p, o);
  }
  for (int t = 1; t < 3; ++t) {
    REQUIRE(runs[t].history.size() == runs[0].history.size());
    CHECK(runs[t].x == runs[0].x);
    CHECK(runs[t].J == runs[0].J);
    for (std::size_t i = 0; i < runs[0].history.size(); ++i) {
      CHECK(runs[t].history[i].best_J == runs[0].history[i].best_J);
      CHECK(runs[t].history[i].current_J == runs[0].history[i].current_J);
    }
  }
  o.seed = 2025;
  const LosTuningProblem p(sc, sc.tuning.bounds, 1);
  CHECK(run_ga(p, o).history[0].current_J != runs[0].history[0].current_J);
}

TEST_CASE("GA budget, elitism and stop request", "[ga]") {
  const Scenario sc = peer(300.0);
  const LosTuningProblem p(sc, sc.tuning.bounds, 0);
  GaOptions o;
  o.population = 16;
  o.generations = 5;
  o.elites = 2;
  const OptimResult r = run_ga(p, o);
  CHECK(r.evaluations == 16 + 5 * 14);  // elites are not re-simulated
  CHECK(r.history.size() == 6);
  for (std::size_t i = 1; i < r.history.size(); ++i) CHECK(r.history[i].best_J <= r.history[i - 1].best_J);
  CHECK(r.termination == "MAX_GENERATIONS");
  // The reported best is what a fresh simulation of that point gives.
  double J = 0.0;
  p.evaluate(r.x, {&J, 1});
  CHECK(J == r.J);

  stop_requested().store(true);
  const OptimResult s = run_ga(p, o);
  stop_requested().store(false);
  CHECK(s.interrupted);
  CHECK(s.termination == "INTERRUPTED");
  CHECK(s.evaluations == 16);  // the initial population, then it stopped
  CHECK(std::isfinite(s.J));
}

TEST_CASE("bad optimiser settings are rejected with the allowed values", "[optimizers][bad-input]") {
  const Scenario sc = peer(100.0);
  LosTuningProblem p(sc, sc.tuning.bounds, 1);
  CHECK_THROWS_WITH(validate(RunRequest{"simplex"}, p), Contains("ga, ceres, nlopt:"));
  CHECK_THROWS_WITH(validate(RunRequest{"nlopt:LN_NOPE"}, p), Contains("unknown NLopt algorithm") && Contains("LN_SBPLX"));
  CHECK_THROWS_WITH(validate(RunRequest{"nlopt:LN_SBPLX", 1, true}, p), Contains("LN_COBYLA"));
  CHECK_THROWS_WITH(validate(RunRequest{"ga", 1, true}, p), Contains("constraint"));
  GaOptions o;
  o.population = 0;
  CHECK_THROWS_WITH(validate(o), Contains("tuning.ga.population"));
  o = GaOptions{};
  o.mutation_prob = 1.5;
  CHECK_THROWS_WITH(validate(o), Contains("per gene"));
  TuningBounds b;
  b.K1_min = 5;
  b.K1_max = 1;
  CHECK_THROWS_WITH(LosTuningProblem(sc, b, 1), Contains("tuning.bounds.K1") && Contains("inverted"));
  b = TuningBounds{};
  b.K2_min = b.K2_max = 3;
  CHECK_THROWS_WITH(LosTuningProblem(sc, b, 1), Contains("tuning.bounds.K2"));
  b = TuningBounds{};
  b.K1_max = NAN;
  CHECK_THROWS_WITH(LosTuningProblem(sc, b, 1), Contains("finite"));
}

TEST_CASE("the residuals' sum of squares is J", "[ceres][property]") {
  for (Mode m : {Mode::coastal, Mode::ocean}) {
    Scenario sc = peer(600.0);
    set_mode(sc, m);
    const LosTuningProblem p(sc, sc.tuning.bounds, 1);
    const std::vector<double> x = m == Mode::coastal ? std::vector<double>{1.0, 20.0} : std::vector<double>{20.0};
    std::vector<double> r;
    p.residuals<double>(x.data(), r);
    CHECK(r.size() == p.residual_count());
    double ss = 0.0;
    for (double v : r) ss += v * v;
    double J = 0.0;
    p.evaluate(x, {&J, 1});
    CHECK(ss == Approx(J).epsilon(1e-12));
  }
}

TEST_CASE("GA, NLopt (local, global, gradient) and Ceres agree on Delta within 2 % on the peer scenario", "[optimizers][slow]") {
  const Scenario sc = peer();
  const double u = sc.ship.speed_mps;
  // J* and Delta* from the peer's README: NLopt local methods reach 2721.120309 at K1/K2 = 0.060575.
  const double J_star = 2721.120309, delta_star = u / 0.060575;
  for (const char* name : {"ga", "nlopt:LN_BOBYQA", "nlopt:GN_DIRECT_L", "nlopt:LD_MMA", "ceres"}) {
    LosTuningProblem p(sc, sc.tuning.bounds, 0);
    const OptimResult r = run_optimizer(p, sc.tuning, RunRequest{name, 1});
    const double delta = r.x[1] * u / r.x[0];
    INFO(name << ": J = " << r.J << ", Delta = " << delta << ", evaluations " << r.evaluations);
    CHECK(r.evaluations <= sc.tuning.budget() + 1);
    CHECK(std::abs(delta - delta_star) / delta_star < 0.02);
    CHECK(r.J <= J_star * (1.0 + 1e-6));
  }
}

TEST_CASE("the corridor as a true constraint gives a feasible run", "[optimizers][constraint]") {
  // With this slow autopilot the 10 m corridor cannot hold 500 s after a 100 m offset
  // (the report shows it); starting on the path with a 15 m corridor it can. Without
  // the penalty, Koyama alone prefers a long look-ahead, so the constraint is active.
  Scenario sc = peer();
  sc.initial.y_m = 0.0;
  sc.criterion.penalty.corridor_m = 15.0;
  LosTuningProblem p(sc, sc.tuning.bounds, 0);
  const OptimResult r = run_optimizer(p, sc.tuning, RunRequest{"nlopt:LN_COBYLA", 3, true});
  INFO("x = " << r.x[0] << ", " << r.x[1] << ", J = " << r.J << ", " << r.termination);
  CHECK(p.constraint(r.x) <= 1e-3);  // max |Pe| after settling within the corridor
  const double delta = r.x[1] * sc.ship.speed_mps / r.x[0];
  CHECK(delta < 160.0);  // steady offset 0.098*Delta <= 15 m
  CHECK(delta > 60.0);
  CHECK(p.constraint(r.x) > -1.0);  // active: the answer sits on the corridor's edge
}

TEST_CASE("tuned gains beat or equal the paper's own gains on the default scenarios", "[optimizers][paper]") {
  for (Mode m : {Mode::coastal, Mode::ocean}) {
    Scenario sc = default_scenario(m);
    sc.simulation.dt_s = 0.5;  // the same coarser step for both sides keeps the test quick
    validate(sc);
    TuningSettings t = sc.tuning;
    t.ga.population = 20;
    t.ga.generations = 10;
    LosTuningProblem p(sc, t.bounds, 0);
    const OptimResult r = run_optimizer(p, t, RunRequest{"ga", 1});
    Scenario paper_gains = sc;
    paper_gains.los.K1 = m == Mode::coastal ? 14.0 : 1.0;
    paper_gains.los.K2 = m == Mode::coastal ? 54.0 : 72.0;
    const double J_paper = simulate(paper_gains).cost.J;
    INFO(to_string(m) << ": tuned J = " << r.J << ", paper J = " << J_paper);
    CHECK(r.J <= J_paper);
  }
}
