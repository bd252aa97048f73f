// What a robust tuning run is robust against: ranges of the sea state, the start and the speed,
// sampled into scenarios (`uncertainty:` in the config). Plain data; the sampler is in
// scenario_sampling.hpp, the objective over the samples in tuning_settings.hpp.
#pragma once

#include <cstdint>
#include <optional>

namespace guidance {

enum class Distribution {
  uniform,  // every value in [low, high] equally likely (the default)
  normal,   // mean (low + high)/2, standard deviation (high - low)/4, redrawn until inside [low, high]
};

// One sampled quantity; inactive unless the config names it.
struct UncertainRange {
  bool active = false;                         // sampled (true) or left at the scenario's value
  double low = 0.0;                            // lower end, in the quantity's config unit
  double high = 0.0;                           // upper end; low < high
  Distribution distribution = Distribution::uniform;  // how values are drawn inside [low, high]
};

struct Uncertainty {
  UncertainRange current_speed_mps;      // current.speed_mps [m/s]
  UncertainRange current_direction_deg;  // current.direction_deg, toward which the water flows [deg]
  UncertainRange initial_y_m;            // initial.y_m, the start's east offset (cross-track on the default route) [m]
  UncertainRange initial_psi_deg;        // initial.psi_deg, the start's heading [deg]
  UncertainRange speed_mps;              // ship.speed_mps through the water [m/s] (Nomoto K, T scale with it; leg speeds too)
  int samples = 64;                      // scenarios every candidate is scored on (the same ones for all: common random numbers)
  std::uint64_t seed = 1;                // seed of the tuning sample
  int check_samples = 256;               // scenarios of the out-of-sample check of the answer
  std::optional<std::uint64_t> check_seed;  // seed of the check sample; default seed + 1 (must differ from seed)

  bool any() const {
    return current_speed_mps.active || current_direction_deg.active || initial_y_m.active || initial_psi_deg.active ||
           speed_mps.active;
  }
  std::uint64_t resolved_check_seed() const { return check_seed.value_or(seed + 1); }
};

inline const char* to_string(Distribution d) { return d == Distribution::uniform ? "uniform" : "normal"; }

}  // namespace guidance
