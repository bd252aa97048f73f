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
#include "output_files.hpp"
#include "yaml_block.hpp"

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

// ---- summary.json, replays and --out -------------------------------------------------------

// summary.json's `ship`: the own ship's particulars and its straight-run speed over ground.
nlohmann::json own_ship_json(const guidance::Ship& ship, double trim_speed_mps);
// The hull beam drawn in replays: the MMG ship's breadth, else L / 6.5 (a typical L/B when the
// model has none).
double replay_beam_m(const guidance::Ship& ship);
// check_out_dir and commit_outputs (--out whole or absent) are in output_files.hpp.

}  // namespace guidance::apps
