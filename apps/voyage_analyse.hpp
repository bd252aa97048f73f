// `voyage analyse`: voyage logs -> tracks -> encounters -> avoidance statistics (seed 002), written
// whole into --out DIR or not at all.
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace guidance::apps {

struct AnalyseFlags {
  std::vector<std::string> logs;          // input logs of one voyage, read in order onto one clock
  std::string sqlite;                     // or: read the observations from this database (voyage decode --sqlite)
  std::optional<std::uint32_t> own_mmsi;  // the own ship; default: the VDO sender
  std::optional<double> own_length_m;     // L_own; default: the own ship's AIS static length
  std::string config;                     // YAML with an `analysis:` block (thresholds); empty = defaults
  std::string out_dir;                    // output directory
  bool no_plots = false;                  // no PNGs (gnuplot not needed)
  bool no_replay = false;                 // no HTML replay pages (replay/encounter-N.html)
  bool quiet = false;                     // no summary on stderr
  int threads = 0;                        // threads for the targets (0 = every hardware thread)
  double ais_memory_mb = 64.0;            // AIS reports held in memory; the rest go to temporary files [MB]
};

// Registers `analyse` on app; returns the subcommand (test `*sub` after parsing).
CLI::App* add_analyse_command(CLI::App& app, AnalyseFlags& f);

// The subcommand's body: returns the exit code, throws the library's errors (ConfigError -> 2,
// InputError -> 3, OutputError -> 4 through run_guarded).
int run_analyse(const AnalyseFlags& f);

}  // namespace guidance::apps
