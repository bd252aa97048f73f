// AIS message contents (ITU-R M.1371-5, types 1-27): decoded from a complete payload into a
// FieldSink with gpsd's AIVDM JSON field names and scaled units, plus typed access to the
// position reports and static data that the encounter analysis needs.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "voyage/ais_bits.hpp"
#include "voyage/field_sink.hpp"
#include "voyage/reject.hpp"

namespace voyage {

struct AisDecodeOptions {
  // strict: reject payloads longer than the type's defined length (extra bits) with
  // Reject::payload_too_long; lenient (default) accepts them and ignores the extra bits.
  bool strict = false;
};

// Decodes one complete payload (fragments reassembled, fill bits dropped). The length is checked
// before anything is emitted, so on a reject the sink has received nothing. Emits "type",
// "repeat", "mmsi", then the type's fields in gpsd's order; "not available" values as null.
// Returns unknown_type (type 0 or > 27), too_short, payload_too_long (strict only) or none.
// `detail` (may be null) receives what was wrong on a reject, e.g. "type 5: 400 bits, needs at
// least 420"; it is left alone on success.
Reject decode_ais(const AisBits& bits, FieldSink& sink, const AisDecodeOptions& options = {},
                  std::string* detail = nullptr);

// Position report of types 1, 2, 3 (class A), 18, 19 (class B) and 27 (long range).
// Optional members are empty when the message says "not available" (or the type lacks them).
struct AisPositionReport {
  unsigned type = 0;
  unsigned repeat = 0;
  std::uint32_t mmsi = 0;
  std::optional<double> lat_deg;      // raw 91 deg: not available
  std::optional<double> lon_deg;      // raw 181 deg: not available
  std::optional<double> sog_kn;       // 102.2 means 102.2 kn or more; 27: whole knots
  std::optional<double> cog_deg;      // 0.1 deg (27: whole degrees)
  std::optional<int> heading_deg;     // true heading; types 1-3, 18, 19
  std::optional<int> second;          // UTC second of the fix, 0..59; types 1-3, 18, 19
  unsigned second_raw = 60;           // 60 n/a, 61 manual input, 62 dead reckoning, 63 inoperative
  std::optional<int> turn_raw;        // ROT_AIS -128..127; types 1-3 only
  std::optional<unsigned> nav_status; // types 1-3, 27
  bool accuracy = false;              // position accuracy flag (true: < 10 m)
  bool raim = false;
  bool class_b = false;               // types 18, 19
  // The remaining fields of the layouts, kept so decode_ais emits from this struct alone.
  unsigned maneuver = 0;              // 1-3
  std::optional<std::uint32_t> radio; // communication state: 1-3 (19 bits; empty on a 163-bit
                                      // report), 18 (20 bits)
  unsigned reserved = 0;              // 18, 19 (regional reserved, 8 bits)
  unsigned regional = 0;              // 18 (2 bits), 19 (4 bits)
  bool cs = false, display = false, dsc = false, band = false, msg22 = false;  // 18
  bool assigned = false;              // 18, 19
  bool gnss = false;                  // 27: raw bit 94 (0 = current GNSS position), as gpsd
};

// Decodes types 1, 2, 3, 18, 19 and 27; empty for any other type or a payload too short for it.
std::optional<AisPositionReport> position_report(const AisBits& bits);

// Ship dimensions to the reference point (metres; 0 = not available, 511/63 = that or more).
struct AisDimensions {
  unsigned to_bow = 0, to_stern = 0, to_port = 0, to_starboard = 0;
};

// Voyage-independent data of types 5, 19 (name, type, dimensions, epfd, dte) and 24 (A or B).
struct AisStaticData {
  unsigned type = 0;
  unsigned repeat = 0;
  std::uint32_t mmsi = 0;
  char part = 0;                               // 'A' / 'B' for type 24, 0 otherwise
  std::optional<std::uint32_t> imo;            // 5
  std::optional<unsigned> ais_version;         // 5
  std::optional<std::string> callsign;         // 5, 24B
  std::optional<std::string> shipname;         // 5, 19, 24A
  std::optional<unsigned> shiptype;            // 5, 19, 24B
  std::optional<AisDimensions> dimensions;     // 5, 19, 24B (not for auxiliary craft)
  std::optional<unsigned> epfd;                // 5, 19
  std::optional<double> draught_m;             // 5 (0.0 is sent when not available)
  std::optional<std::string> destination;      // 5
  unsigned eta_month = 0, eta_day = 0, eta_hour = 24, eta_minute = 60;  // 5 (0/0/24/60: n/a)
  std::optional<bool> dte;                     // 5, 19 (raw bit: 0 = DTE ready)
  std::optional<std::string> vendorid;         // 24B (3 characters, M.1371-5)
  unsigned model = 0;                          // 24B unit model code
  std::uint32_t serial = 0;                    // 24B serial number
  std::optional<std::uint32_t> mothership_mmsi;  // 24B of an auxiliary craft (MMSI 98xxxxxxx)
};

// Decodes types 5, 19 and 24; empty for any other type or a payload too short for it.
std::optional<AisStaticData> static_data(const AisBits& bits);

}  // namespace voyage
