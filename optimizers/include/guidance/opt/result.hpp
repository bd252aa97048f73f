// What every optimiser returns, whatever its algorithm.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace guidance::opt {

struct HistoryRow {
  int iteration;            // generation (GA) or objective call index (NLopt) or iteration (Ceres)
  std::int64_t evaluations; // simulations so far
  double best_J;            // best J seen so far
  double current_J;         // J at this iteration (GA: population mean)
  std::vector<double> best_x;  // best point so far (the optimiser's path on a landscape)
};

struct OptimResult {
  std::string optimizer;      // "ga", "nlopt:LN_SBPLX", "ceres", ...
  std::uint64_t seed = 0;     // seed of every random choice
  std::vector<double> x;      // best point found
  double J = 0.0;             // its objective
  std::vector<std::pair<std::string, double>> breakdown;  // parts of J at x (problem-defined, e.g. J_koyama, penalty)
  std::int64_t evaluations = 0;  // simulations spent (a Jet simulation counts as one)
  double wall_s = 0.0;
  std::string termination;    // why it stopped, in the optimiser's words (e.g. MAXEVAL_REACHED)
  bool interrupted = false;   // stopped by a stop request (Ctrl-C)
  std::vector<HistoryRow> history;
};

}  // namespace guidance::opt
