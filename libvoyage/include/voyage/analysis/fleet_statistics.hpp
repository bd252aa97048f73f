// Statistics per ship (seed 002's Tables 4.1-4.3 are one table per ship): the encounters of several
// `voyage analyse` runs, grouped by their own ship, summarised per encounter type as in one run
// (statistics_by_type: NDCPA and NTCPA at the avoidance start and end, |z| >= 2 removed).
//
// A run is read back from what it wrote: encounters.csv (one row per encounter, the figures at the
// start and the end) and statistics.json (the own ship's MMSI and length). Several voyages of one
// ship (one MMSI) are pooled; a run whose own ship has no MMSI (GPS only) is a ship of its own,
// named by its directory.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "voyage/analysis/encounters.hpp"

namespace voyage::analysis {

// What the statistics need of one encounter: its class at the start and its figures.
struct EncounterFigures {
  colav::EncounterClass type = colav::EncounterClass::SF;
  bool avoided = false;
  double start_ndcpa = kNaN, start_ntcpa = kNaN, end_ndcpa = kNaN, end_ntcpa = kNaN;
};

std::vector<EncounterFigures> figures_of(const EncounterResult& r);

// Per encounter type present, in the order HO, OT, SO, SF, GW, ST; the summaries are over the
// avoided encounters (the same as statistics_by_type(EncounterResult)).
std::vector<TypeStatistics> statistics_by_type(std::span<const EncounterFigures> encounters);

// encounters.csv as voyage analyse writes it. A row that does not parse is not used and is listed
// in `rejected` ("line N: reason"), never dropped silently; a header without the needed columns
// rejects the whole file (rows empty, one entry in `rejected`).
struct FiguresCsv {
  std::vector<EncounterFigures> rows;
  std::vector<std::string> rejected;
};
FiguresCsv parse_encounters_csv(std::string_view text);

// One ship's pooled encounters.
struct ShipEncounters {
  std::string ship;                  // "MMSI 257000001", or the run's directory when it has no MMSI
  std::uint32_t mmsi = 0;            // 0: unknown
  double length_m = kNaN;            // L_own the runs used (NaN when they disagree or had none)
  std::vector<std::string> runs;     // the analysis directories pooled here
  std::vector<EncounterFigures> encounters;
};

nlohmann::json fleet_statistics_json(std::span<const ShipEncounters> ships, const std::string& version);
// One row per ship, type, moment (start, end) and quantity (ndcpa, ntcpa): n, kept, mean, median, std.
std::string fleet_statistics_csv(std::span<const ShipEncounters> ships);
// One table per ship, as the thesis' Tables 4.1-4.3.
std::string fleet_report_markdown(std::span<const ShipEncounters> ships, const std::string& version);

}  // namespace voyage::analysis
