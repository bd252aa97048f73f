// Internal to libcolav's simulations (not installed): the integration step and the batch runner
// that encounter_run.cpp, imazu.cpp and yang_grid.cpp share, kept in one place so a run and a
// batch of runs cannot come to differ between the programs.
#pragma once

#include <omp.h>

#include <cmath>
#include <cstddef>
#include <exception>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
