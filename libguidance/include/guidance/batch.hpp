// Many candidate gain sets of one scenario in one call: the entry point optimisers use.
#pragma once

#include <span>
#include <vector>

#include "guidance/simulate.hpp"

namespace guidance {

enum class BatchPath {
  automatic,  // the SIMD kernel when the scenario and the CPU allow it, else scalar
  scalar,     // one simulate<double> per candidate (the reference)
  simd,       // the widest SIMD kernel the CPU has (AVX-512, else AVX2); scalar where it does not apply
  simd_avx2,  // the AVX2 kernel even on an AVX-512 CPU (for benchmarks and tests)
};

struct BatchOptions {
  int threads = 0;                      // OpenMP threads; 0 = the runtime's default (OMP_NUM_THREADS or all cores)
  BatchPath path = BatchPath::automatic;  // which implementation evaluates the batch
};

// True when a SIMD kernel can run this scenario here: one leg, earth-frame
// current, a CPU with AVX2 and FMA, and a build with GUIDANCE_SIMD.
bool simd_path_available(const PreparedScenario& ps);

// Evaluates every candidate with the scenario's law; results[i] belongs to
// candidates[i]. Each candidate is independent and deterministic, so results do
// not depend on the thread count.
std::vector<RunResult<double>> evaluate_batch(const PreparedScenario& ps, std::span<const LosGains<double>> candidates,
                                              const BatchOptions& options = {});

}  // namespace guidance
