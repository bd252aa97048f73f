// tune-los: tune LOS guidance gains for a ship and a sea state, explain the answer,
// and hand the gains over in forms an autopilot loads. A thin shell over
// guidance::opt::run_optimizer.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "exit_codes.hpp"
#include "gnuplot.hpp"
#include "guidance/config.hpp"
#include "guidance/gain_export.hpp"
#include "guidance/json_io.hpp"
#include "guidance/opt/optimizer.hpp"
#include "guidance/run_report.hpp"
#include "guidance/version.hpp"
#include "output_files.hpp"
#include "run_guarded.hpp"

namespace {

using namespace guidance;
using namespace guidance::apps;
namespace fs = std::filesystem;

extern "C" void on_sigint(int) { opt::stop_requested().store(true); }

struct Flags {
  std::string mode = "coastal", optimizer = "ga", config, json, out, law;
  std::uint64_t seed = 1;
  int threads = 0;
  bool quiet = false, corridor_constraint = false;
};

std::string history_csv(const opt::OptimResult& r) {
  std::ostringstream o;
  o.precision(12);
  o << "iteration,evaluations,best_J,current_J\n";
  for (const auto& h : r.history) o << h.iteration << ',' << h.evaluations << ',' << h.best_J << ',' << h.current_J << '\n';
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "tune-los: find the LOS guidance gains that minimise the Koyama energy criterion (plus the corridor penalty in\n"
      "coastal mode) for a ship under current, with the paper's real-coded GA or an NLopt / Ceres baseline on the same\n"
      "budget. Coastal mode tunes K1 and K2; ocean mode fixes K1 = 1 and tunes K2 (seed 001).\n\n"
      "Read the answer as Delta = K2*u/K1 (lookahead_m): at constant speed J depends on K1 and K2 only through it, so the\n"
      "optimum is a ray of equal Delta, not a point; the K1, K2 printed are one point on it.\n\n"
      "Examples:\n"
      "  tune-los --mode coastal                          # the paper's GA, seed 1, JSON on stdout\n"
      "  tune-los --mode coastal --out out/coastal        # plus history, plots, gains files, C++ header\n"
      "  tune-los --mode ocean --optimizer nlopt:LN_BOBYQA --seed 3\n"
      "  tune-los --optimizer nlopt:LN_COBYLA --corridor-constraint   # max |Pe| <= corridor as a constraint\n"
      "  tune-los --config configs/peer-benchmark.yaml     # the Python peer's scenario\n"};
  app.footer(std::string("\n") + kExitCodesHelp);
  Flags f;
  app.add_option("--mode", f.mode, "coastal (K1 and K2, corridor penalty) or ocean (K2 with K1 = 1, no penalty)")
      ->check(CLI::IsMember({"coastal", "ocean"}));
  app.add_option("--optimizer", f.optimizer, "ga (default), ceres, or nlopt:ALGORITHM (any NLopt name, e.g. nlopt:LN_SBPLX)");
  app.add_option("--seed", f.seed, "seed of every random choice (same seed, same result at any thread count)");
  app.add_option("--threads", f.threads, "simulation threads; 0 = all cores")->check(CLI::Range(0, 1024));
  app.add_option("--config", f.config, "scenario YAML (its tuning: section holds bounds and GA settings)");
  app.add_option("--law", f.law, "law to tune: paper (K1, K2), lookahead (Delta), ilos (Delta, kappa)")
      ->check(CLI::IsMember({"paper", "lookahead", "ilos"}));
  app.add_flag("--corridor-constraint", f.corridor_constraint,
               "NLopt only: impose max |Pe| after the settling time <= corridor as a constraint instead of the penalty");
  app.add_option("--json", f.json, "write the result JSON to this file instead of stdout");
  app.add_option("--out", f.out, "directory for result.json, history.csv, best_run.csv, plots, gains.{yaml,json}, "
                                 "ros2_params.yaml, los_gains.hpp");
  app.add_flag("--quiet", f.quiet, "no progress or notes on stderr");
  app.set_version_flag("--version", std::string("tune-los ") + kVersion);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  return run_guarded("tune-los", [&]() -> int {
    const Mode mode = *parse_mode(f.mode);
    Scenario sc = f.config.empty() ? default_scenario(mode) : load_scenario_file(f.config, mode);
    if (!f.law.empty()) sc.los.law = *parse_law(f.law);  // CLI11 already checked the spelling
    validate(sc);
    opt::LosTuningProblem problem(sc, sc.tuning.bounds, f.threads);
    const opt::RunRequest req{f.optimizer, f.seed, f.corridor_constraint};
    opt::validate(req, problem);
    if (!f.json.empty()) check_writable(f.json);
    if (!f.out.empty()) {
      std::error_code ec;
      fs::create_directories(f.out, ec);
      check_writable((fs::path(f.out) / "result.json").string());
    }

    std::signal(SIGINT, on_sigint);
    const bool tty = ::isatty(STDERR_FILENO);
    const bool is_ga = f.optimizer == "ga";
    opt::ProgressCallback progress;
    if (!f.quiet) {
      progress = [&](const opt::HistoryRow& h) {
        if (!is_ga && h.iteration % 100 != 0) return;
        if (tty)
          std::cerr << "\r" << (is_ga ? "generation " : "iteration ") << h.iteration << "  evaluations " << h.evaluations
                    << "  best J " << h.best_J << "        " << std::flush;
        else if (h.iteration % 10 == 0)
          std::cerr << (is_ga ? "generation " : "iteration ") << h.iteration << "  evaluations " << h.evaluations
                    << "  best J " << h.best_J << "\n";
      };
    }
    const opt::OptimResult res = opt::run_optimizer(problem, sc.tuning, req, progress);
    if (!f.quiet && tty) std::cerr << "\n";
    if (res.x.empty()) throw std::runtime_error("the optimiser stopped before its first evaluation");

    // The best point as a scenario; its run gives the breakdown and the time series.
    const Scenario best = problem.scenario_at(res.x);
    Trace trace;
    const RunResult<double> run = simulate(best, &trace);
    const Scenario paper_sc = with_paper_gains(sc);
    const RunResult<double> paper = simulate(paper_sc);
    const double u = sc.ship.speed_mps;

    nlohmann::json warnings = nlohmann::json::array();
    const auto names = problem.names();
    const bool ray = sc.los.law == LosLaw::paper && sc.mode == Mode::coastal;
    if (ray) {
      // Only Delta matters: a K1 or K2 bound is harmless unless Delta reaches the
      // box's own extremes K2_min*u/K1_max or K2_max*u/K1_min.
      const TuningBounds& b = sc.tuning.bounds;
      const double d = lookahead_distance(best.los, u), dmin = b.K2_min * u / b.K1_max, dmax = b.K2_max * u / b.K1_min;
      if (d <= dmin * (1 + 5e-3) || d >= dmax * (1 - 5e-3))
        warnings.push_back("the optimum sits on or next to a bound: Delta = " + std::to_string(d) + " m, the box allows [" +
                           std::to_string(dmin) + ", " + std::to_string(dmax) + "] m; widen tuning.bounds to see past it");
    }
    for (std::size_t i = 0; i < res.x.size() && !ray; ++i) {
      const double lo = problem.lower()[i], hi = problem.upper()[i], span = hi - lo;
      // Within 0.5 % of the span: a GA rarely lands exactly on the bound it is pressing against.
      if (res.x[i] - lo <= 5e-3 * span || hi - res.x[i] <= 5e-3 * span)
        warnings.push_back("the optimum sits on or next to a bound: " + names[i] + " = " + std::to_string(res.x[i]) + " (bounds [" +
                           std::to_string(lo) + ", " + std::to_string(hi) + "]); widen tuning.bounds to see past it");
    }
    if (run.metrics.diverged) warnings.push_back("the best run diverged");
    double constraint_m = 0.0;
    if (f.corridor_constraint) {
      constraint_m = problem.constraint(res.x);
      if (constraint_m > 1e-3)
        warnings.push_back("the corridor constraint is violated at the answer by " + std::to_string(constraint_m) +
                           " m: no feasible point was found (is the corridor reachable after the settling time?)");
    }

    nlohmann::json doc;
    doc["tool"] = "tune-los";
    doc["version"] = kVersion;
    doc["mode"] = to_string(sc.mode);
    doc["law"] = to_string(sc.los.law);
    doc["optimizer"] = res.optimizer;
    doc["seed"] = res.seed;
    doc["threads"] = f.threads;
    doc["K1"] = best.los.K1;
    doc["K2"] = best.los.K2;
    doc["lookahead_m"] = lookahead_distance(best.los, u);
    doc["ilos_kappa"] = best.los.ilos_kappa;
    doc["x"] = res.x;
    doc["x_names"] = names;
    doc["J"] = run.cost.J;
    doc["J_optimizer"] = res.J;
    doc["J_koyama"] = run.cost.J_koyama;
    doc["penalty"] = run.cost.penalty;
    nlohmann::json parts = nlohmann::json::object();
    for (const auto& [k, v] : res.breakdown) parts[k] = v;
    doc["breakdown"] = parts;  // of the objective the optimiser saw (penalty off under --corridor-constraint)
    doc["evaluations"] = res.evaluations;
    doc["budget"] = sc.tuning.budget();
    doc["wall_s"] = res.wall_s;
    doc["termination"] = res.termination;
    doc["interrupted"] = res.interrupted;
    doc["corridor_constraint"] = f.corridor_constraint;
    if (f.corridor_constraint) {
      doc["constraint_excess_m"] = constraint_m;  // max |Pe| after settling minus corridor; <= 0 is feasible
      doc["constraint_satisfied"] = constraint_m <= 1e-3;
    }
    doc["run"] = run_summary(best, run);
    doc["paper_gains"] = {{"K1", paper_sc.los.K1}, {"K2", paper_sc.los.K2},
                          {"lookahead_m", lookahead_distance(paper_sc.los, u)}, {"J", paper.cost.J},
                          {"tuned_J_le_paper_J", run.cost.J <= paper.cost.J}};
    nlohmann::json notes = nlohmann::json::array();
    if (sc.los.law == LosLaw::paper && sc.mode == Mode::coastal)
      notes.push_back("J depends on K1 and K2 only through Delta = K2*u/K1 = " + std::to_string(lookahead_distance(best.los, u)) +
                      " m: every (c*K1, c*K2) inside the bounds is equally optimal; load Delta, or any pair on the ray");
    doc["notes"] = notes;
    doc["warnings"] = warnings;
    doc["config"] = to_json(sc);
    if (!f.config.empty()) doc["config_file"] = f.config;

    const std::string result_text = dump_json(doc);
    if (!f.out.empty()) {
      const fs::path d(f.out);
      std::ostringstream csv;
      write_trace_csv(csv, trace);
      write_file_atomically((d / "result.json").string(), result_text);
      write_file_atomically((d / "history.csv").string(), history_csv(res));
      write_file_atomically((d / "best_run.csv").string(), csv.str());
      write_file_atomically((d / "gains.yaml").string(), gains_yaml(best));
      write_file_atomically((d / "gains.json").string(), dump_json(gains_json(best)));
      write_file_atomically((d / "ros2_params.yaml").string(), ros2_params_yaml(best));
      write_file_atomically((d / "los_gains.hpp").string(), cpp_gains_header(best));
      try {
        const std::string title = "'tune-los " + std::string(to_string(sc.mode)) + ", " + res.optimizer + ", Delta " +
                                  std::to_string(lookahead_distance(best.los, u)) + " m'";
        render_plot("plots/sim-los", csv.str(), (d / "best_run.png").string(),
                    {{"corridor", std::to_string(sc.criterion.penalty.corridor_m)}, {"title", title}});
        render_plot("plots/convergence", history_csv(res), (d / "convergence.png").string(), {{"title", title}});
      } catch (const OutputError& e) {
        std::cerr << "tune-los: warning: plots not written: " << e.what() << "\n";
      }
    }
    if (!f.json.empty()) write_file_atomically(f.json, result_text);
    if (f.json.empty()) std::cout << result_text;
    if (!f.quiet) {
      std::cerr << "tune-los: " << res.optimizer << " seed " << res.seed << ": J = " << run.cost.J << " at K1 = " << best.los.K1
                << ", K2 = " << best.los.K2 << " (Delta = " << lookahead_distance(best.los, u) << " m) after "
                << res.evaluations << " simulations, " << res.wall_s << " s, " << res.termination << "\n";
      std::cerr << "tune-los: paper's gains (" << doc["paper_gains"]["K1"] << ", " << doc["paper_gains"]["K2"] << "): J = " << paper.cost.J
                << "\n";
      for (const auto& n : notes) std::cerr << "tune-los: note: " << n.get<std::string>() << "\n";
      for (const auto& w : warnings) std::cerr << "tune-los: warning: " << w.get<std::string>() << "\n";
    }
    return res.interrupted ? kExitInterrupted : kExitOk;
  });
}
