#include "guidance/json_io.hpp"

#include <cmath>

namespace guidance {

nlohmann::json explicit_non_finite(const nlohmann::json& j) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    return j;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : j) out.push_back(explicit_non_finite(e));
    return out;
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = explicit_non_finite(it.value());
    return out;
  }
  return j;
}

std::string dump_json(const nlohmann::json& j) { return explicit_non_finite(j).dump(2) + "\n"; }

}  // namespace guidance
