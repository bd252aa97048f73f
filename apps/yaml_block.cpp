#include "yaml_block.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "guidance/config.hpp"

namespace guidance::apps {

namespace fs = std::filesystem;

std::string read_config_text(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError("--config '" + path + "' is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read --config '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError("cannot read --config '" + path + "'");
  return s.str();
}

std::string yaml_shown(const YAML::Node& n) {
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

double yaml_number(const YAML::Node& n, const std::string& key, const std::string& src) {
  if (!n.IsScalar()) throw ConfigError(key, yaml_shown(n), "must be a number", src);
  // A quoted "12" is a string in YAML: refused, so a typo'd quote is not silently a number.
  if (n.Tag() == "!") throw ConfigError(key, "\"" + n.Scalar() + "\"", "must be a number, not a quoted string", src);
  const std::string s = n.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v))
    throw ConfigError(key, s, "must be a finite number", src);
  return v;
}

std::vector<double> yaml_values(const YAML::Node& n, const std::string& key, const std::string& src) {
  std::vector<double> out;
  if (n.IsSequence()) {
    for (const YAML::Node& x : n) out.push_back(yaml_number(x, key, src));
    return out;
  }
  if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.as<std::string>();
      if (k != "from" && k != "to" && k != "step")
        throw ConfigError(key + "." + k, yaml_shown(kv.second), "unknown key; a range has from, to, step", src);
    }
    for (const char* k : {"from", "to", "step"})
      if (!n[k]) throw ConfigError(key + "." + k, "(missing)", "a range needs from, to and step", src);
    const double from = yaml_number(n["from"], key + ".from", src), to = yaml_number(n["to"], key + ".to", src),
                 step = yaml_number(n["step"], key + ".step", src);
    if (!(step > 0.0)) throw ConfigError(key + ".step", yaml_shown(n["step"]), "must be > 0", src);
    if (!((to - from) / step <= 10000.0)) throw ConfigError(key, yaml_shown(n), "gives more than 10000 values", src);
    // `to` is included within step/1e6, so a range whose end is a rounding away still reaches it.
    for (int i = 0;; ++i) {
      const double v = from + i * step;
      if (v > to + 1e-6 * step) break;
      out.push_back(v);
    }
    if (out.empty()) throw ConfigError(key, yaml_shown(n), "is an empty range (from > to)", src);
    return out;
  }
  throw ConfigError(key, yaml_shown(n), "must be a list of numbers or a range {from, to, step}", src);
}

std::optional<YAML::Node> yaml_config_block(const std::string& text, const std::string& block, const std::string& src) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(src + ": not YAML: " + e.what());
  }
  if (!root || root.IsNull()) return std::nullopt;  // an empty file: the built-in settings
  const char* article = std::string("aeiou").find(block.front()) != std::string::npos ? "an" : "a";
  if (!root.IsMap())
    throw ConfigError("(top level)", yaml_shown(root), std::string("must be a mapping with ") + article + " `" + block + ":` block",
                      src);
  for (const auto& kv : root) {
    const std::string k = kv.first.as<std::string>();
    if (k != block) throw ConfigError(k, yaml_shown(kv.second), "unknown key; allowed: " + block, src);
  }
  const YAML::Node b = root[block];
  if (!b || b.IsNull()) return std::nullopt;
  if (!b.IsMap()) throw ConfigError(block, yaml_shown(b), "must be a mapping", src);
  return b;
}

void require_known_key(const std::set<std::string>& allowed, const std::string& k, const std::string& key,
                       const YAML::Node& value, const std::string& src) {
  if (allowed.count(k)) return;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  throw ConfigError(key, yaml_shown(value), "unknown key; allowed: " + list, src);
}

std::size_t yaml_choice(const YAML::Node& n, const std::string& key, const std::vector<std::string>& names,
                        const std::string& source) {
  const std::string v = n.IsScalar() ? n.as<std::string>() : std::string();
  std::string allowed;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == v) return i;
    allowed += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  }
  throw ConfigError(key, yaml_shown(n), "must be " + allowed, source);
}

}  // namespace guidance::apps
