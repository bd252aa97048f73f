#include "guidance/batch.hpp"

#include <omp.h>

namespace guidance {

std::vector<RunResult<double>> evaluate_batch(const PreparedScenario& ps, std::span<const LosGains<double>> candidates,
                                              const BatchOptions& options) {
  std::vector<RunResult<double>> out(candidates.size());
  const NomotoPlant plant(ps.scenario.ship);
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  const auto n = static_cast<std::ptrdiff_t>(candidates.size());
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (n > 1)
  for (std::ptrdiff_t i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = simulate<double>(ps, plant, candidates[i]);
  return out;
}

}  // namespace guidance
