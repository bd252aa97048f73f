#include "guidance/batch.hpp"

#include <omp.h>

#include "simd/batch_simd.hpp"

namespace guidance {

bool kernel_applies(const PreparedScenario& ps) {
  // The kernels integrate the Nomoto ship's exact cross-track form; other ships take the reference path.
  return ps.scenario.ship.model == ShipModel::nomoto && ps.legs.size() == 1 && ps.scenario.route.leg_speeds_mps.empty() &&
         ps.scenario.current.frame == CurrentFrame::earth && ps.steps > 0;
}

namespace {
// A one-leg, earth-frame-current scenario of a 3-DOF ship (the full state is integrated).
bool kernel_applies_3dof(const PreparedScenario& ps) {
  return ps.scenario.ship.model != ShipModel::nomoto && ps.legs.size() == 1 && ps.scenario.route.leg_speeds_mps.empty() &&
         ps.scenario.current.frame == CurrentFrame::earth && ps.steps > 0;
}
#if GUIDANCE_SIMD
bool simd_cpu() {
  static const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return cpu;
}
#endif
}  // namespace

bool simd_path_available(const PreparedScenario& ps) {
#if GUIDANCE_SIMD
  static const bool cpu = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return cpu && kernel_applies(ps);
#else
  (void)ps;
  return false;
#endif
}

std::vector<RunResult<double>> evaluate_batch(const PreparedScenario& ps, std::span<const LosGains<double>> candidates,
                                              const BatchOptions& options) {
  std::vector<RunResult<double>> out(candidates.size());
  if (candidates.empty()) return out;
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  if (options.path != BatchPath::scalar && kernel_applies(ps)) {
    const Leg& leg = ps.legs.front();
    const simd::FastLeg fl{leg.course, path_errors(leg, ps.scenario.initial.x_m, ps.scenario.initial.y_m).cross_track,
                            feedforward_rad(ps.scenario.autopilot, 0.0)};  // a Nomoto ship has no trim
    const NomotoCrossTrackPlant plant(ps.scenario.ship, leg, ps.current);
#if GUIDANCE_SIMD
    if (options.path != BatchPath::scalar_kernel && simd_path_available(ps)) {
      static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
      if (avx512 && options.path != BatchPath::simd_avx2)
        simd::evaluate_avx512(ps, fl, plant, candidates.data(), candidates.size(), out.data(), threads);
      else
        simd::evaluate_avx2(ps, fl, plant, candidates.data(), candidates.size(), out.data(), threads);
      return out;
    }
#endif
    simd::evaluate_scalar_kernel(ps, fl, plant, candidates.data(), candidates.size(), out.data(), threads);
    return out;
  }
  // A 3-DOF ship on one leg in an earth-frame current: its lane kernel (the full state integrated).
  if (options.path != BatchPath::scalar && kernel_applies_3dof(ps)) {
    const Ship& ship = ps.scenario.ship;
    auto run = [&](const auto& plant) {
      const simd::ThreeDofLeg leg{plant.template initial<double>(ps.scenario.initial), plant.initial_rudder(ps.scenario.initial),
                                  plant.has_servo(), feedforward_rad(ps.scenario.autopilot, straight_trim_rudder_rad(plant))};
#if GUIDANCE_SIMD
      if (options.path != BatchPath::scalar_kernel && simd_cpu()) {
        static const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq");
        if (avx512 && options.path != BatchPath::simd_avx2)
          simd::evaluate_3dof_avx512(ps, leg, plant, candidates.data(), candidates.size(), out.data(), threads);
        else
          simd::evaluate_3dof_avx2(ps, leg, plant, candidates.data(), candidates.size(), out.data(), threads);
        return;
      }
#endif
      simd::evaluate_3dof_scalar(ps, leg, plant, candidates.data(), candidates.size(), out.data(), threads);
    };
    if (ship.model == ShipModel::mariner_nonlinear)
      run(MarinerNonlinearPlant(MarinerNonlinear(ship.length_m, ship.speed_mps), ship));
    else
      run(MmgPlant(MmgModel(ship.mmg, ship.length_m, ship.speed_mps), ship));
    return out;
  }
  const auto n = static_cast<std::ptrdiff_t>(candidates.size());
  with_plant(ps.scenario.ship, [&](const auto& plant) {
#pragma omp parallel for schedule(dynamic, 4) num_threads(threads) if (n > 1)
    for (std::ptrdiff_t i = 0; i < n; ++i) out[static_cast<std::size_t>(i)] = simulate<double>(ps, plant, candidates[i]);
  });
  return out;
}

}  // namespace guidance
