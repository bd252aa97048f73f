// What `colav grid` and `colav imazu` share: how they write numbers, read a --config file's
// block, describe the own ship in summary.json and commit --out whole or not at all. One place,
// so the two commands' files and messages cannot drift apart.
#pragma once

#include <nlohmann/json.hpp>

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "guidance/ship.hpp"

namespace YAML {
class Node;
}

namespace guidance::apps {

// ---- numbers in CSV, report.md, file names and messages ------------------------------------

// `v` printed with the printf format `f`; the default is short and exact enough to name a value.
std::string num(double v, const char* f = "%.6g");
// `v` with `digits` decimals (the CSV columns' fixed precision).
std::string fix(double v, int digits);
// fix(*v * scale, digits), or an empty CSV field when there is no value.
std::string opt(const std::optional<double>& v, double scale = 1.0, int digits = 3);
// The value, or JSON null when there is none.
nlohmann::json opt_json(const std::optional<double>& v);

// ---- --config files ------------------------------------------------------------------------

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
// ConfigError naming `key` (the block's name and `k`) and listing `allowed` unless k is in it.
void require_known_key(const std::set<std::string>& allowed, const std::string& k, const std::string& key,
                       const YAML::Node& value, const std::string& source);

// ---- summary.json, replays and --out -------------------------------------------------------

// summary.json's `ship`: the own ship's particulars and its straight-run speed over ground.
nlohmann::json own_ship_json(const guidance::Ship& ship, double trim_speed_mps);
// The hull beam drawn in replays: the MMG ship's breadth, else L / 6.5 (a typical L/B when the
// model has none).
double replay_beam_m(const guidance::Ship& ship);
// OutputError when --out exists and is not a directory: checked before the run, so a file in the
// way costs no simulation time.
void check_out_dir(const std::string& out_dir);
// Creates out_dir (and out_dir/replay when `with_replay_dir`) and writes every (name relative to
// out_dir, content) into it, all staged first and then all renamed: whole or absent.
void commit_outputs(const std::string& out_dir, std::vector<std::pair<std::string, std::string>> files,
                    bool with_replay_dir);

}  // namespace guidance::apps
