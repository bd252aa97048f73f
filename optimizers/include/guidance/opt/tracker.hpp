// Shared bookkeeping for the adapters: counts evaluations, keeps the best point
// (so a solver that throws still hands back its best), records the history and
// honours a stop request.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <span>
#include <vector>

#include "guidance/opt/result.hpp"

namespace guidance::opt {

// Set from a signal handler (Ctrl-C) or another thread; every optimiser polls it.
std::atomic<bool>& stop_requested();

// Called after every generation / iteration with the latest history row.
using ProgressCallback = std::function<void(const HistoryRow&)>;

class Tracker {
 public:
  explicit Tracker(ProgressCallback cb = {}) : cb_(std::move(cb)), t0_(std::chrono::steady_clock::now()) {}

  // Records n results; xs holds n candidates of dimension d.
  void record(std::span<const double> xs, std::span<const double> J, std::size_t d) {
    for (std::size_t i = 0; i < J.size(); ++i) {
      ++evaluations_;
      if (J[i] < best_J_) {
        best_J_ = J[i];
        best_x_.assign(xs.begin() + static_cast<std::ptrdiff_t>(i * d), xs.begin() + static_cast<std::ptrdiff_t>((i + 1) * d));
      }
    }
  }
  void iteration(int it, double current_J) {
    history_.push_back({it, evaluations_, best_J_, current_J, best_x_});
    if (cb_) cb_(history_.back());
  }
  double best_J() const { return best_J_; }
  const std::vector<double>& best_x() const { return best_x_; }
  std::int64_t evaluations() const { return evaluations_; }

  OptimResult finish(std::string optimizer, std::uint64_t seed, std::string termination) const {
    OptimResult r;
    r.optimizer = std::move(optimizer);
    r.seed = seed;
    r.x = best_x_;
    r.J = best_J_;
    r.evaluations = evaluations_;
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    r.interrupted = stop_requested().load();
    r.termination = r.interrupted ? "INTERRUPTED" : std::move(termination);
    r.history = history_;
    return r;
  }

 private:
  ProgressCallback cb_;
  std::chrono::steady_clock::time_point t0_;
  double best_J_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_x_;
  std::int64_t evaluations_ = 0;
  std::vector<HistoryRow> history_;
};

}  // namespace guidance::opt
