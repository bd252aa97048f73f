// How the analysis outputs write numbers and summaries (analysis_outputs.cpp and
// fleet_statistics.cpp share them, so a run's files and a fleet's read alike).
#pragma once

#include <charconv>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "voyage/analysis/encounters.hpp"

namespace voyage::analysis::output_text {

// A CSV number: the shortest text that reads back as the same double (voyage stats reads
// encounters.csv back and gets the run's own figures), NaN and infinities spelled out; no locale
// or format parsing (snprintf was a third of a large analysis's time).
inline std::string num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// printf's %.*f, through std::to_chars.
inline std::string fixed_text(double v, int decimals) {
  char buf[400];  // %f of the largest double has 309 digits before the point
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  return r.ec == std::errc() ? std::string(buf, r.ptr) : std::string("NaN");
}

// Fixed decimals for the reports' tables; NaN as a dash.
inline std::string fix(double v, int decimals) { return std::isnan(v) ? std::string("–") : fixed_text(v, decimals); }

// A JSON number, or the string "NaN"/"Infinity" (JSON has no literal for them; never null).
inline nlohmann::json jnum(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}

inline nlohmann::json summary_json(const RobustSummary& s) {
  return {{"n", s.n}, {"kept", s.kept}, {"mean", jnum(s.mean)}, {"median", jnum(s.median)}, {"std", jnum(s.std)}};
}

// One entry of statistics_by_type in statistics.json and fleet_statistics.json.
inline nlohmann::json type_statistics_json(const TypeStatistics& s) {
  return {{"encounter", colav::to_string(s.type)},
          {"encounters", s.encounters},
          {"avoided", s.avoided},
          {"start_ndcpa", summary_json(s.start_ndcpa)},
          {"start_ntcpa", summary_json(s.start_ntcpa)},
          {"end_ndcpa", summary_json(s.end_ndcpa)},
          {"end_ntcpa", summary_json(s.end_ntcpa)}};
}

// A table cell "mean / median / std (kept of n)" with two decimals.
inline std::string summary_cell(const RobustSummary& s) {
  return fix(s.mean, 2) + " / " + fix(s.median, 2) + " / " + fix(s.std, 2) + " (" + std::to_string(s.kept) + " of " +
         std::to_string(s.n) + ")";
}

}  // namespace voyage::analysis::output_text
