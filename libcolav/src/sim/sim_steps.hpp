// Internal to libcolav's simulations (not installed): the integration step and the batch runner
// that encounter_run.cpp, imazu.cpp and yang_grid.cpp share, kept in one place so a run and a
// batch of runs cannot come to differ between the programs.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "colav/vec2.hpp"
#include "guidance/current.hpp"
#include "guidance/nomoto_plant.hpp"

namespace colav::detail {

// One RK4 step of `plant` from `s` with the rudder `delta` held; empty when any state component
// left the finite numbers, so the caller stops there and reports the run as diverged rather
// than carrying NaN into its distances and verdicts.
template <class Plant, class State>
std::optional<State> finite_rk4_step(const Plant& plant, const State& s, double delta, const guidance::CurrentModel& current,
                                     double dt) {
  State next = guidance::rk4_step(plant, s, delta, current, dt);
  for (double v : next)
    if (!std::isfinite(v)) return std::nullopt;
  return next;
}

// Where along a straight stretch of relative motion, from d0 to d1, the range is least: the
// fraction in [0, 1] of the stretch (`if_still` when the relative position does not move). The
// distances of a run are refined with it inside each step, and a predicted path is tested with it.
inline double closest_fraction(Vec2 d0, Vec2 d1, double if_still) {
  const Vec2 dd = d1 - d0;
  const double dd2 = squared_norm(dd);
  return dd2 > 0.0 ? std::clamp(-dot(d0, dd) / dd2, 0.0, 1.0) : if_still;
}

// What run_cases gives back: one result per index, in index order, and the team's size.
template <class Result>
struct CaseResults {
  std::vector<Result> results;
  int threads_used = 1;
};

// results[i] = run(i) for every i in [0, n), on `threads` OpenMP threads (0 = omp_get_max_threads()).
// Each index writes only its own slot and a case reads nothing shared but constants, and the
// cases are handed out one at a time (dynamic, 1: they differ widely in length), so the results
// are identical at any thread count. An exception cannot leave the parallel loop: each is kept
// as "label(i): what()" and the lowest index's is thrown as std::runtime_error afterwards.
template <class Result, class Run, class Label>
CaseResults<Result> run_cases(std::size_t n, int threads, const Run& run, const Label& label) {
  const long long count = static_cast<long long>(n);
  CaseResults<Result> out;
  out.results.resize(n);
  std::vector<std::string> errors(n);
  const int team = threads > 0 ? threads : omp_get_max_threads();
  int used = 1;
#pragma omp parallel for schedule(dynamic, 1) num_threads(team)
  for (long long i = 0; i < count; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    if (i == 0) used = omp_get_num_threads();
    try {
      out.results[k] = run(k);
    } catch (const std::exception& e) {
      errors[k] = label(k) + ": " + e.what();
    }
  }
  for (const std::string& e : errors)
    if (!e.empty()) throw std::runtime_error(e);
  out.threads_used = used;
  return out;
}

}  // namespace colav::detail
