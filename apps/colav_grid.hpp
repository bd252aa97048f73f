// `colav grid`: seed 000's simulation grid (Yang 2006, Figs. 7-18, Table 2) on an own ship
// (default the MMG container ship `yang-container`), written whole into --out DIR or not at all.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "colav/sim/yang_grid.hpp"
#include "guidance/ship.hpp"

namespace guidance::apps {

struct GridFlags {
  std::string ship = "yang-container";  // embedded ship name or ship YAML file
  std::string config;                   // YAML with a `grid:` block; empty = the paper's grid
  std::string out_dir;                  // output directory (created when the run succeeds)
  bool no_plots = false;                // skip the PNGs (and the need for gnuplot)
  bool no_replay = false;               // skip the HTML replay pages (replay/*.html)
  int threads = 0;                      // OpenMP threads; 0 = every hardware thread
};

// Registers `grid` on app; returns the subcommand (test `*sub` after parsing).
CLI::App* add_grid_command(CLI::App& app, GridFlags& f);

// Applies a config's `grid:` block (YAML text) onto `grid`; throws guidance::ConfigError naming
// the key, the value and what is allowed (unknown keys, wrong types, empty ranges).
void apply_grid_yaml(colav::sim::YangGrid& grid, const std::string& yaml_text, const std::string& source);

// The subcommand's body: loads ship and config, runs the grid, writes grid.csv, table2.csv,
// summary.json, report.md, (unless --no-plots) one PNG per (rudder, speed ratio) and (unless
// --no-replay) one self-contained HTML replay page per case under replay/ into out_dir, all
// committed together. Returns the exit code; throws the library's errors
// (ConfigError -> 2, InputError -> 3, OutputError -> 4 through run_guarded).
int run_grid(const GridFlags& f);

}  // namespace guidance::apps
