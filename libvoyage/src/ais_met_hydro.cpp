// Type 8, DAC 1 "Meteorological and Hydrographic data" (see ais_met_hydro.hpp). Layouts and codes:
// FID 31 per IMO SN.1/Circ.289 (annex, "Meteorological and hydrographic data"), FID 11 per IMO
// SN/Circ.236 (application 1). Field names and units are gpsd's AIVDM JSON ones. Every raw value
// that is no measurement ("not available", "sensor not available", reserved codes) is null; the
// trend, precipitation and ice codes are integers (gpsd's -u form), 3/7/3 = not available.
#include "ais_met_hydro.hpp"

#include <cstdint>
#include <string_view>

namespace voyage {

namespace {

// Bits after the FID through the last field (ice); the spare bits at the end are optional.
constexpr std::size_t kFid11Bits = 290;  // + 6 spare
constexpr std::size_t kFid31Bits = 294;  // + 10 spare

class Reader {
public:
  Reader(const AisBits& b, std::size_t at) : b_(b), at_(at) {}
  std::uint64_t u(std::size_t len) {
    const auto v = b_.u(at_, len);
    at_ += len;
    return v;
  }
  std::int64_t s(std::size_t len) {
    const auto v = b_.s(at_, len);
    at_ += len;
    return v;
  }

private:
  const AisBits& b_;
  std::size_t at_;
};

// Integer field valid in [lo, hi], null otherwise.
void int_in(FieldSink& s, std::string_view key, std::int64_t raw, std::int64_t lo, std::int64_t hi) {
  if (raw < lo || raw > hi) s.null(key);
  else s.integer(key, raw);
}
// Scaled field: value = raw * scale + offset when raw is in [lo, hi], null otherwise.
void real_in(FieldSink& s, std::string_view key, std::int64_t raw, std::int64_t lo, std::int64_t hi,
             double scale, double offset, int decimals) {
  if (raw < lo || raw > hi) s.null(key);
  else s.real(key, static_cast<double>(raw) * scale + offset, decimals);
}

// Position in 1/1000 minute; 181 / 91 degrees = not available.
void position(FieldSink& s, std::int64_t lon, std::int64_t lat) {
  if (lon == 181 * 60000) s.null("lon");
  else s.real("lon", static_cast<double>(lon) / 60000.0, 6);
  if (lat == 91 * 60000) s.null("lat");
  else s.real("lat", static_cast<double>(lat) / 60000.0, 6);
}

// UTC day (0 = n/a), hour (24 = n/a), minute (60 = n/a); gpsd's "DDTHH:MMZ" only when all exist.
void time_of(FieldSink& s, unsigned day, unsigned hour, unsigned minute) {
  const bool ok = day >= 1 && day <= 31 && hour <= 23 && minute <= 59;
  if (ok) {
    // Formatted by hand: snprintf was most of the cost of decoding these messages.
    const char ts[] = {static_cast<char>('0' + day / 10), static_cast<char>('0' + day % 10), 'T',
                       static_cast<char>('0' + hour / 10), static_cast<char>('0' + hour % 10), ':',
                       static_cast<char>('0' + minute / 10), static_cast<char>('0' + minute % 10), 'Z'};
    s.text("timestamp", std::string_view(ts, sizeof ts));
  } else {
    s.null("timestamp");
  }
  int_in(s, "day", day, 1, 31);
  int_in(s, "hour", hour, 0, 23);
  int_in(s, "minute", minute, 0, 59);
}

// A surface or sub-surface current: speed 0.1 kn (0..250, 251 = 25.1 kn or more; 252..254
// reserved, 255 n/a), direction 0..359 degrees, depth 0..30 m (31 n/a).
void current(FieldSink& s, Reader& r, std::string_view speed, std::string_view dir, std::string_view depth) {
  real_in(s, speed, static_cast<std::int64_t>(r.u(8)), 0, 251, 0.1, 0.0, 1);
  int_in(s, dir, static_cast<std::int64_t>(r.u(9)), 0, 359);
  if (!depth.empty()) int_in(s, depth, static_cast<std::int64_t>(r.u(5)), 0, 30);
}

// Waves or swell: height 0.1 m (0..251 as currents), period 0..60 s (63 n/a), direction 0..359.
void waves(FieldSink& s, Reader& r, std::string_view height, std::string_view period, std::string_view dir) {
  real_in(s, height, static_cast<std::int64_t>(r.u(8)), 0, 251, 0.1, 0.0, 1);
  int_in(s, period, static_cast<std::int64_t>(r.u(6)), 0, 60);
  int_in(s, dir, static_cast<std::int64_t>(r.u(9)), 0, 359);
}

std::int64_t i(std::uint64_t v) { return static_cast<std::int64_t>(v); }

// FID 31, IMO SN.1/Circ.289. Signed fields are two's complement.
void fid31(FieldSink& s, Reader& r) {
  const auto lon = r.s(25);
  const auto lat = r.s(24);
  position(s, lon, lat);
  s.boolean("accuracy", r.u(1) != 0);
  const auto day = static_cast<unsigned>(r.u(5));
  const auto hour = static_cast<unsigned>(r.u(5));
  const auto minute = static_cast<unsigned>(r.u(6));
  time_of(s, day, hour, minute);
  int_in(s, "wspeed", i(r.u(7)), 0, 126);   // knots; 126 = 126 kn or more, 127 n/a
  int_in(s, "wgust", i(r.u(7)), 0, 126);
  int_in(s, "wdir", i(r.u(9)), 0, 359);     // 360 n/a, 361.. reserved
  int_in(s, "wgustdir", i(r.u(9)), 0, 359);
  real_in(s, "airtemp", r.s(11), -600, 600, 0.1, 0.0, 1);  // deg C; -1024 n/a
  int_in(s, "humidity", i(r.u(7)), 0, 100);                 // %; 101 n/a
  real_in(s, "dewpoint", r.s(10), -200, 500, 0.1, 0.0, 1);  // deg C; 501 n/a
  // hPa: 0 = 799 or less, 1..401 = 800..1200, 402 = 1201 or more; 403..510 reserved, 511 n/a.
  int_in(s, "pressure", i(r.u(9)) + 799, 799, 1201);
  int_in(s, "pressuretend", i(r.u(2)), 0, 2);  // 0 steady, 1 decreasing, 2 increasing, 3 n/a
  s.boolean("visgreater", r.u(1) != 0);       // visibility is "this or more"
  real_in(s, "visibility", i(r.u(7)), 0, 126, 0.1, 0.0, 1);  // NM; 127 n/a
  real_in(s, "waterlevel", i(r.u(12)), 0, 4000, 0.01, -10.0, 2);  // m above chart datum; 4001 n/a
  int_in(s, "leveltrend", i(r.u(2)), 0, 2);
  current(s, r, "cspeed", "cdir", {});
  current(s, r, "cspeed2", "cdir2", "cdepth2");
  current(s, r, "cspeed3", "cdir3", "cdepth3");
  waves(s, r, "waveheight", "waveperiod", "wavedir");
  waves(s, r, "swellheight", "swellperiod", "swelldir");
  int_in(s, "seastate", i(r.u(4)), 0, 12);                   // Beaufort; 13 n/a
  real_in(s, "watertemp", r.s(10), -100, 500, 0.1, 0.0, 1);  // deg C; 501 n/a
  int_in(s, "preciptype", i(r.u(3)), 0, 6);                  // 7 n/a
  // Per mille: 0..500; 501 n/a, 502..510 reserved, 511 sensor not available.
  real_in(s, "salinity", i(r.u(9)), 0, 500, 0.1, 0.0, 1);
  int_in(s, "ice", i(r.u(2)), 0, 2);  // 0 no, 1 yes, 3 n/a
}

// FID 11, IMO SN/Circ.236: latitude first, no accuracy or visgreater flags, offset (unsigned)
// temperatures and levels, 511 = n/a for directions.
void fid11(FieldSink& s, Reader& r) {
  const auto lat = r.s(24);
  const auto lon = r.s(25);
  position(s, lon, lat);
  const auto day = static_cast<unsigned>(r.u(5));
  const auto hour = static_cast<unsigned>(r.u(5));
  const auto minute = static_cast<unsigned>(r.u(6));
  time_of(s, day, hour, minute);
  int_in(s, "wspeed", i(r.u(7)), 0, 126);  // knots; 127 n/a
  int_in(s, "wgust", i(r.u(7)), 0, 126);
  int_in(s, "wdir", i(r.u(9)), 0, 359);    // 511 n/a
  int_in(s, "wgustdir", i(r.u(9)), 0, 359);
  real_in(s, "airtemp", i(r.u(11)), 0, 1200, 0.1, -60.0, 1);  // -60.0..+60.0 deg C; 2047 n/a
  int_in(s, "humidity", i(r.u(7)), 0, 100);                   // 127 n/a
  real_in(s, "dewpoint", i(r.u(10)), 0, 700, 0.1, -20.0, 1);  // -20.0..+50.0 deg C; 1023 n/a
  int_in(s, "pressure", i(r.u(9)) + 800, 800, 1202);          // 800..1200 hPa (+ 2); 511 n/a
  int_in(s, "pressuretend", i(r.u(2)), 0, 2);
  real_in(s, "visibility", i(r.u(8)), 0, 250, 0.1, 0.0, 1);   // NM; 255 n/a
  real_in(s, "waterlevel", i(r.u(9)), 0, 500, 0.1, -10.0, 1);  // -10.0..+40.0 m; 511 n/a
  int_in(s, "leveltrend", i(r.u(2)), 0, 2);
  current(s, r, "cspeed", "cdir", {});
  current(s, r, "cspeed2", "cdir2", "cdepth2");
  current(s, r, "cspeed3", "cdir3", "cdepth3");
  waves(s, r, "waveheight", "waveperiod", "wavedir");
  waves(s, r, "swellheight", "swellperiod", "swelldir");
  int_in(s, "seastate", i(r.u(4)), 0, 12);
  real_in(s, "watertemp", i(r.u(10)), 0, 600, 0.1, -10.0, 1);  // -10.0..+50.0 deg C; 1023 n/a
  int_in(s, "preciptype", i(r.u(3)), 0, 6);
  real_in(s, "salinity", i(r.u(9)), 0, 500, 0.1, 0.0, 1);      // 511 n/a
  int_in(s, "ice", i(r.u(2)), 0, 2);
}

}  // namespace

bool emit_met_hydro(const AisBits& bits, std::size_t start, int fid, FieldSink& sink) {
  const std::size_t need = fid == 31 ? kFid31Bits : fid == 11 ? kFid11Bits : 0;
  if (need == 0 || bits.size() < start || bits.size() - start < need) return false;
  Reader r(bits, start);
  if (fid == 31) fid31(sink, r);
  else fid11(sink, r);
  return true;
}

}  // namespace voyage
