// A program's own --config file: one top-level block (`grid:`, `imazu:`, `analysis:`) of numbers
// and lists, read with the same messages everywhere (ConfigError names the key, the value and
// what is allowed; InputError for a file that cannot be read or is not YAML).
#pragma once

#include <optional>
#include <set>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace YAML {
class Node;
}

namespace guidance::apps {

// The text of a --config file; InputError when it is missing, a directory or unreadable.
std::string read_config_text(const std::string& path);
// A YAML node as flow text, for messages.
std::string yaml_shown(const YAML::Node& n);
// A YAML scalar as a finite number; ConfigError naming `key` otherwise (quoted strings too).
double yaml_number(const YAML::Node& n, const std::string& key, const std::string& source);
// A list [a, b, ...] or an inclusive range {from, to, step}; ConfigError naming `key` for an
// empty or inverted range, a step that is not > 0, more than 10000 values, unknown range keys.
std::vector<double> yaml_values(const YAML::Node& n, const std::string& key, const std::string& source);
// The mapping under the one top-level key `block` (e.g. "grid") of a config's YAML text; empty
// when the file or the block is empty (nothing to apply). InputError when the text is not YAML,
// ConfigError for any other top-level key or a block that is not a mapping.
std::optional<YAML::Node> yaml_config_block(const std::string& yaml_text, const std::string& block, const std::string& source);
// A YAML scalar that must be one of `names`: its index there; ConfigError naming `key` and the
// names ("must be a, b or c") otherwise.
std::size_t yaml_choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& names,
                        const std::string& source);
// The same, mapped to the value paired with the name.
template <class E>
E yaml_choice(const YAML::Node& n, const std::string& key, const std::vector<std::pair<std::string, E>>& options,
              const std::string& source) {
  std::vector<std::string> names;
  for (const auto& [name, value] : options) names.push_back(name);
  return options[yaml_choice(n, key, names, source)].second;
}
// ConfigError naming `key` (the block's name and `k`) and listing `allowed` unless k is in it.
void require_known_key(const std::set<std::string>& allowed, const std::string& k, const std::string& key,
                       const YAML::Node& value, const std::string& source);

}  // namespace guidance::apps
