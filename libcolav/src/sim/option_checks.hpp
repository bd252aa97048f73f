// Validation of the simulations' options (imazu.cpp, yang_grid.cpp): a failed check is a
// guidance::ConfigError naming the key, the value and the allowed range.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "guidance/config.hpp"

namespace colav::sim::checks {

// A value in a message: six significant digits, enough to find it again in the config.
inline std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

inline void must(bool ok, const std::string& key, const std::string& value, const std::string& allowed) {
  if (!ok) throw guidance::ConfigError(key, value, allowed);
}

// Whether lo < v <= hi (lo_open) or lo <= v <= hi, and that range as a message shows it, in the
// config's units (v, lo and hi times scale).
inline bool within(double v, double lo, double hi, bool lo_open) {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
}
inline std::string range_text(double lo, double hi, bool lo_open, const std::string& unit, double scale) {
  return std::string(lo_open ? "(" : "[") + num(lo * scale) + ", " + num(hi * scale) + "] " + unit;
}

}  // namespace colav::sim::checks
