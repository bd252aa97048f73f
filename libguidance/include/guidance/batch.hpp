// Many candidate gain sets of one scenario in one call: the entry point optimisers use.
#pragma once

#include <span>
#include <vector>

#include "guidance/simulate.hpp"

namespace guidance {

struct BatchOptions {
  int threads = 0;  // OpenMP threads; 0 = the runtime's default (OMP_NUM_THREADS or all cores)
};

// Evaluates every candidate with the scenario's law; results[i] belongs to
// candidates[i]. Each candidate is independent and deterministic, so results do
// not depend on the thread count.
std::vector<RunResult<double>> evaluate_batch(const PreparedScenario& ps, std::span<const LosGains<double>> candidates,
                                              const BatchOptions& options = {});

}  // namespace guidance
