// JSON output helpers: non-finite numbers are written explicitly, never as null.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace guidance {

// Replaces every NaN / +inf / -inf number by the strings "NaN", "Infinity",
// "-Infinity" (JSON has no literal for them; nlohmann would write null).
nlohmann::json explicit_non_finite(const nlohmann::json& j);

// Dumps with two-space indentation after explicit_non_finite().
std::string dump_json(const nlohmann::json& j);

}  // namespace guidance
