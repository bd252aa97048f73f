// Scenario configuration: YAML in, validated Scenario out, resolved config back as JSON.
//
// A config is layered: the embedded defaults of the mode (configs/coastal.yaml or
// configs/ocean.yaml), then the user's file, then command-line overrides; the
// result is validated once, at the boundary.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "guidance/scenario.hpp"

namespace guidance {

// A config that cannot be used: names the key, the value and what is allowed.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string key, std::string value, std::string allowed, std::string source = {});
  const std::string& key() const { return key_; }
  const std::string& value() const { return value_; }
  const std::string& allowed() const { return allowed_; }

 private:
  std::string key_, value_, allowed_;
};

// A file that cannot be read (missing, unreadable, not YAML).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::optional<Mode> parse_mode(const std::string& s);
std::optional<LosLaw> parse_law(const std::string& s);  // paper, lookahead, ilos

// Embedded default scenario of a mode (no file needed).
Scenario default_scenario(Mode mode);

// Applies a YAML document (text) on top of `base`; `source` names it in messages.
// Throws ConfigError for unknown keys, wrong types and non-finite numbers.
Scenario apply_yaml_text(Scenario base, const std::string& yaml_text, const std::string& source);

// Reads a YAML file and applies it on top of the defaults of its mode (its `mode`
// key, or `mode_override` when given, which wins). Throws InputError, ConfigError.
Scenario load_scenario_file(const std::string& path, std::optional<Mode> mode_override = std::nullopt);

// Embedded config by name ("coastal", "ocean", "peer-benchmark", "ships/mariner").
std::optional<std::string> embedded_config_text(const std::string& name);

// Sets mode and everything that follows from it (penalty on in coastal mode).
void set_mode(Scenario& s, Mode m);

// Checks every value against its allowed range; throws ConfigError.
void validate(const Scenario& s);

// Rejects empty, inverted or non-finite tuning bounds; throws ConfigError.
void validate(const TuningBounds& b);

// The fully resolved scenario, in config units (degrees where the YAML uses degrees).
nlohmann::json to_json(const Scenario& s);

}  // namespace guidance
