#include "voyage_stats.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <filesystem>
#include <map>
#include <set>

#include "exit_codes.hpp"
#include "guidance/config.hpp"
#include "guidance/version.hpp"
#include "input_files.hpp"
#include "output_files.hpp"
#include "voyage/analysis/fleet_statistics.hpp"

namespace guidance::apps {
namespace {

namespace va = voyage::analysis;

// The own ship of a run, from its statistics.json: MMSI (0 when the run had none) and L_own.
struct RunShip {
  std::uint32_t mmsi = 0;
  double length_m = va::kNaN;
};

RunShip ship_of(const std::string& path) {
  const std::string text = read_all(path);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    if (j.value("tool", "") != "voyage analyse") throw InputError(path + ": not the statistics.json of voyage analyse (no \"tool\": \"voyage analyse\")");
    const nlohmann::json& own = j.at("own_ship");
    RunShip s;
    s.mmsi = own.at("mmsi").get<std::uint32_t>();
    const nlohmann::json& len = own.at("length_m");
    s.length_m = len.is_number() ? len.get<double>() : va::kNaN;  // "NaN" when the run had none
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not the statistics.json of voyage analyse (" + e.what() + ")");
  }
}

}  // namespace

CLI::App* add_stats_command(CLI::App& app, StatsFlags& f) {
  CLI::App* s = app.add_subcommand("stats",
      "Avoidance statistics per ship over several `voyage analyse` runs (seed 002's Tables 4.1-4.3, one table per\n"
      "ship): each RUN is a voyage analyse --out directory; its encounters.csv gives the figures at the avoidance\n"
      "start and end, its statistics.json the own ship (MMSI, L_own). Runs of one MMSI are pooled; a run without an\n"
      "own MMSI is a ship of its own. Writes into --out: fleet_statistics.json, fleet_statistics.csv, fleet_report.md.\n"
      "A row of an encounters.csv that does not parse is not used and is reported (a warning per row).\n"
      "Example: voyage stats ferry-day1 ferry-day2 tanker --out fleet");
  s->add_option("runs", f.runs, "voyage analyse output directories")->required();
  s->add_option("--out", f.out_dir, "output directory (created; files are written whole or not at all)")->required();
  s->add_flag("--quiet", f.quiet, "no summary on stderr (warnings are still printed)");
  return s;
}

int run_stats(const StatsFlags& f) {
  // The same run twice would count its encounters twice, silently.
  std::set<std::string> seen;
  for (const std::string& run : f.runs) {
    std::error_code ec;
    const std::filesystem::path canonical = std::filesystem::weakly_canonical(run, ec);
    if (!seen.insert(ec ? run : canonical.string()).second)
      throw UsageError("runs", "'" + run + "' is given twice (its encounters would be counted twice)");
  }
  check_out_dir(f.out_dir);
  std::map<std::string, va::ShipEncounters> by_ship;  // ordered by key: "MMSI ..." then directories
  std::vector<std::string> order;
  std::size_t rejected = 0;
  for (const std::string& run : f.runs) {
    const std::string stats_path = run + "/statistics.json", csv_path = run + "/encounters.csv";
    check_readable(stats_path);
    check_readable(csv_path);
    const RunShip rs = ship_of(stats_path);
    const va::FiguresCsv csv = va::parse_encounters_csv(read_all(csv_path));
    for (const std::string& r : csv.rejected) std::cerr << "voyage: warning: " << csv_path << ": " << r << " (row not used)\n";
    rejected += csv.rejected.size();
    const std::string key = rs.mmsi ? "MMSI " + std::to_string(rs.mmsi) : run;
    auto [it, fresh] = by_ship.try_emplace(key);
    va::ShipEncounters& ship = it->second;
    if (fresh) {
      order.push_back(key);
      ship.ship = key;
      ship.mmsi = rs.mmsi;
      ship.length_m = rs.length_m;
    } else if (!(ship.length_m == rs.length_m)) {
      ship.length_m = va::kNaN;  // the runs disagree on L_own: the report says so
    }
    ship.runs.push_back(run);
    ship.encounters.insert(ship.encounters.end(), csv.rows.begin(), csv.rows.end());
  }
  std::vector<va::ShipEncounters> ships;
  for (const std::string& k : order) ships.push_back(std::move(by_ship.at(k)));  // in the order the runs were given
  std::vector<std::pair<std::string, std::string>> files;
  files.emplace_back("fleet_statistics.json", va::fleet_statistics_json(ships, kVersion).dump(2) + "\n");
  files.emplace_back("fleet_statistics.csv", va::fleet_statistics_csv(ships));
  files.emplace_back("fleet_report.md", va::fleet_report_markdown(ships, kVersion));
  commit_outputs(f.out_dir, std::move(files), false);
  if (!f.quiet) {
    std::size_t encounters = 0;
    for (const auto& s : ships) encounters += s.encounters.size();
    std::cerr << "voyage stats: " << f.runs.size() << " runs, " << ships.size() << " ships, " << encounters << " encounters"
              << (rejected ? ", " + std::to_string(rejected) + " rows not used" : std::string()) << "; wrote " << f.out_dir << "\n";
  }
  return 0;
}

}  // namespace guidance::apps
