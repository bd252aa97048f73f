#include "guidance/scenario_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <omp.h>

#include "guidance/angles.hpp"
#include "guidance/ship_plant.hpp"

namespace guidance {
namespace {

// SplitMix64 (Steele, Lea & Flood 2014): small, fast, fully specified, so a sample is the same
// on every standard library (std::uniform_real_distribution is not).
class Stream {
 public:
  explicit Stream(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  // In [0, 1): the top 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t s_;
};

double draw(Stream& st, const UncertainRange& r) {
  if (r.distribution == Distribution::uniform) return r.low + st.uniform() * (r.high - r.low);
  const double mean = 0.5 * (r.low + r.high), sd = 0.25 * (r.high - r.low);
  for (;;) {
    // Box-Muller; 1 - u keeps the log's argument in (0, 1]. About 95 % of draws land inside.
    const double u1 = 1.0 - st.uniform(), u2 = st.uniform();
    const double z = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    const double v = mean + sd * z;
    if (v >= r.low && v <= r.high) return v;
  }
}

// One stream per quantity; the index is part of the format: never renumber.
std::vector<double> draws(const UncertainRange& r, std::uint64_t seed, int quantity, int count) {
  std::vector<double> out;
  if (!r.active) return out;
  Stream st(seed ^ (0xD1B54A32D192ED03ULL * static_cast<std::uint64_t>(quantity + 1)));
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back(draw(st, r));
  return out;
}

}  // namespace

std::vector<Scenario> sample_scenarios(const Scenario& base, const Uncertainty& u, std::uint64_t seed, int count) {
  const std::vector<double> vc = draws(u.current_speed_mps, seed, 0, count);
  const std::vector<double> dir = draws(u.current_direction_deg, seed, 1, count);
  const std::vector<double> y0 = draws(u.initial_y_m, seed, 2, count);
  const std::vector<double> psi0 = draws(u.initial_psi_deg, seed, 3, count);
  const std::vector<double> spd = draws(u.speed_mps, seed, 4, count);
  std::vector<Scenario> out(static_cast<std::size_t>(std::max(count, 0)), base);
  for (std::size_t i = 0; i < out.size(); ++i) {
    Scenario& s = out[i];
    if (!vc.empty()) s.current.speed_mps = vc[i];
    if (!dir.empty()) s.current.direction_deg = dir[i];
    if (!y0.empty()) s.initial.y_m = y0[i];
    if (!psi0.empty()) s.initial.psi_rad = deg_to_rad(psi0[i]);
    if (!spd.empty()) {
      // A route's leg speeds are commands relative to the ship's speed: they scale with the draw.
      for (double& leg_u : s.route.leg_speeds_mps) leg_u *= spd[i] / base.ship.speed_mps;
      s.ship = ship_at_speed(s.ship, spd[i]);  // a Nomoto ship's K and T follow its speed
    }
  }
  return out;
}

std::vector<RunResult<double>> simulate_each(std::span<const Scenario> scenarios, int threads) {
  std::vector<RunResult<double>> out(scenarios.size());
  const int t = threads > 0 ? threads : 0;
  // Independent runs: dynamic scheduling balances ships of different cost; order is by index.
#pragma omp parallel for schedule(dynamic, 1) num_threads(t > 0 ? t : omp_get_max_threads())
  for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(scenarios.size()); ++i)
    out[static_cast<std::size_t>(i)] = simulate(scenarios[static_cast<std::size_t>(i)]);
  return out;
}

SampleStatistics sample_statistics(std::span<const double> values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (values.empty()) return {nan, nan, nan, nan};
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  auto quantile = [&](double q) {
    const double p = q * static_cast<double>(v.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(p));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (p - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  SampleStatistics s;
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.p50 = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = v.back();
  return s;
}

SampleCheck check_on_samples(const Scenario& at, const Uncertainty& u, std::uint64_t seed, int count, int threads) {
  const std::vector<Scenario> seas = sample_scenarios(at, u, seed, count);
  const std::vector<RunResult<double>> runs = simulate_each(seas, threads);
  SampleCheck c;
  for (const RunResult<double>& r : runs) {
    c.J.push_back(r.cost.J);
    c.max_pe_after_settling_m.push_back(r.metrics.diverged ? std::numeric_limits<double>::infinity()
                                                           : r.metrics.max_abs_cross_track_after_settling_m);
    if (r.metrics.diverged) ++c.diverged;
  }
  c.J_stats = sample_statistics(c.J);
  c.max_pe_after_settling_stats = sample_statistics(c.max_pe_after_settling_m);
  return c;
}

}  // namespace guidance
