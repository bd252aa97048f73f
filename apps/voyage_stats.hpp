// `voyage stats`: avoidance statistics per ship over several `voyage analyse` runs (seed 002's
// Tables 4.1-4.3, one per ship), written whole into --out DIR or not at all.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace guidance::apps {

struct StatsFlags {
  std::vector<std::string> runs;  // voyage analyse --out directories
  std::string out_dir;            // output directory
  bool quiet = false;             // no summary on stderr
};

CLI::App* add_stats_command(CLI::App& app, StatsFlags& f);
int run_stats(const StatsFlags& f);

}  // namespace guidance::apps
