#include "colav_output.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "colav/angles.hpp"
#include "guidance/config.hpp"
#include "output_files.hpp"

namespace guidance::apps {

namespace fs = std::filesystem;

std::string num(double v, const char* f) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string fix(double v, int digits) {
  char f[16];
  std::snprintf(f, sizeof f, "%%.%df", digits);
  return num(v, f);
}

std::string opt(const std::optional<double>& v, double scale, int digits) {
  return v ? fix(*v * scale, digits) : std::string();
}

nlohmann::json opt_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }

// ---- --config files ------------------------------------------------------------------------

// ---- summary.json, replays and --out -------------------------------------------------------

nlohmann::json own_ship_json(const Ship& ship, double trim_speed_mps) {
  return {{"name", ship.name},
          {"model", to_string(ship.model)},
          {"length_m", ship.length_m},
          {"speed_mps", ship.speed_mps},
          {"trim_speed_mps", trim_speed_mps},
          {"rudder_max_deg", colav::rad_to_deg(ship.rudder_max_rad)},
          {"rudder_rate_max_degps", colav::rad_to_deg(ship.rudder_rate_max_radps)}};
}

double replay_beam_m(const Ship& ship) {
  if (ship.model == ShipModel::mmg && std::isfinite(ship.mmg.breadth_m) && ship.mmg.breadth_m > 0.0) return ship.mmg.breadth_m;
  return ship.length_m / 6.5;
}

}  // namespace guidance::apps
