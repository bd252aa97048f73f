// Internal to libvoyage's analysis (not installed): the one parallel loop its per-target work
// uses (building the targets' tracks, writing their GeoJSON).
#pragma once

#include <omp.h>

#include <cstddef>
#include <exception>
#include <vector>

namespace voyage::analysis::detail {

// body(i) for every i in [0, n) on `threads` OpenMP threads (0 = OpenMP's default), handed out
// one at a time (targets differ widely in size). Each i must write only its own results, so they
// do not depend on the thread count. An exception cannot leave an OpenMP region: each is kept
// and the lowest index's is rethrown after the loop, whatever the threads.
template <class Body>
void parallel_for(std::size_t n, int threads, const Body& body) {
  std::vector<std::exception_ptr> errors(n);
  const auto count = static_cast<long long>(n);
  const int team = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team) if (count > 1)
  for (long long k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(k);
    try {
      body(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace voyage::analysis::detail
