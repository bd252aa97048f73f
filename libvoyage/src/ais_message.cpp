// AIS message-content decoders, types 1-27 (ITU-R M.1371-5), with gpsd's AIVDM JSON names and
// scaled units. Bit offsets are those of M.1371-5 annex 8 (as also tabulated on gpsd's "AIVDM/AIVDO
// protocol decoding" page). Every decoder first validates the length (check_length), then emits.
#include "voyage/ais_message.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>

#include "ais_met_hydro.hpp"

namespace voyage {

namespace {

// ---------------------------------------------------------------------------------------------
// Lengths

// Bits a type needs (min) and its defined maximum (max: the longest conforming payload; longer
// ones are rejected only in strict mode). Variable-length types use their longest form.
struct Limits {
  std::size_t min = 0;
  std::size_t max = 0;
};

constexpr std::size_t kHeaderBits = 38;  // type 6 + repeat 2 + mmsi 30
constexpr std::size_t kFiveSlots = 1008;  // longest multi-slot message (types 6, 8, 12, 14, 17)

bool auxiliary_mmsi(std::uint32_t mmsi) { return mmsi / 10000000u == 98u; }

// Type 25/26 layouts depend on the addressed/structured flags at bits 38 and 39.
std::size_t binary_payload_start(const AisBits& b) {
  std::size_t start = 40;
  if (b.flag(38)) start += 30;  // destination MMSI
  if (b.flag(39)) start += 16;  // application identifier (DAC + FI)
  return start;
}

Limits limits_for(const AisBits& b, unsigned type) {
  switch (type) {
    // Class A reports of 163 bits (the communication state cut short) occur in the wild and gpsd
    // decodes them; every field but the radio status is there.
    case 1: case 2: case 3: return {163, 168};
    case 4: case 9: case 11: case 18: case 22: return {168, 168};
    // Some transmitters drop the dte/spare bits (420 bits); the destination's last character then
    // reads a few zero bits, as gpsd does.
    case 5: return {420, 424};
    case 6: return {88, kFiveSlots};
    case 7: case 13: return {72, 168};  // 1 to 4 acknowledged MMSIs
    case 8: return {56, kFiveSlots};
    case 10: return {72, 72};
    case 12: return {72, kFiveSlots};
    case 14: return {40, kFiveSlots};
    case 15: return {88, 168};  // 1 to 3 interrogations (88, 110/112, 160/168)
    case 16: return {96, 168};  // 1 or 2 assignments (96, 144); 168 seen in the wild
    case 17: return {80, 816};
    case 19: return {312, 312};
    case 20: return {72, 160};  // 1 to 4 slot reservations
    case 21: return {272, 360};  // + name extension up to 14 characters
    case 23: return {160, 160};
    case 24:
      // Part A is 168 bits with its spare; 160 and 162 are common. Part B needs 162 (its spare is
      // 6 bits).
      return b.u(38, 2) == 0 ? Limits{160, 168} : Limits{162, 168};
    case 25: return {binary_payload_start(b), 168};
    case 26: return {binary_payload_start(b) + 20, 1064};  // + communication state
    // Type 27 is defined as 96 bits; some stations send it in a full 168-bit slot (both accepted).
    case 27: return {96, 168};
    default: return {};
  }
}

// `detail` (may be null) is written on a reject only.
Reject check(const AisBits& b, const AisDecodeOptions& opt, std::string* detail = nullptr) {
  const std::size_t n = b.size();
  auto why = [&](Reject r, unsigned type, const char* what, std::size_t limit) {
    if (detail) {
      detail->assign(type ? "type " + std::to_string(type) + ": " : std::string());
      detail->append(std::to_string(n)).append(" bits, ").append(what).append(std::to_string(limit));
    }
    return r;
  };
  if (n < 6) return why(Reject::too_short, 0, "the message type needs ", 6);
  const auto type = static_cast<unsigned>(b.u(0, 6));
  if (type == 0 || type > 27) {
    if (detail) *detail = "message type " + std::to_string(type) + " (defined: 1-27)";
    return Reject::unknown_type;
  }
  // The header, and type 24's part number / type 25-26's flags, must exist before limits_for.
  if (n < 40) return why(Reject::too_short, type, "the header needs ", 40);
  if (type == 24 && b.u(38, 2) > 1) {  // parts C/D are not defined
    if (detail) *detail = "type 24 part number " + std::to_string(b.u(38, 2)) + " (defined: 0 = A, 1 = B)";
    return Reject::unknown_type;
  }
  const Limits lim = limits_for(b, type);
  if (n < lim.min) return why(Reject::too_short, type, "needs at least ", lim.min);
  if (opt.strict && n > lim.max) return why(Reject::payload_too_long, type, "the defined maximum is ", lim.max);
  return Reject::none;
}

// ---------------------------------------------------------------------------------------------
// Scaling and "not available" sentinels

// Positions in 1/10 000 minute (28/27 bits; 181 / 91 degrees = not available).
std::optional<double> lon_1e4min(std::int64_t raw) {
  if (raw == 181 * 600000) return std::nullopt;
  return static_cast<double>(raw) / 600000.0;
}
std::optional<double> lat_1e4min(std::int64_t raw) {
  if (raw == 91 * 600000) return std::nullopt;
  return static_cast<double>(raw) / 600000.0;
}
// Positions in 1/10 minute (types 17, 22, 23, 27: 18/17 bits).
std::optional<double> lon_10min(std::int64_t raw) {
  if (raw == 181 * 600) return std::nullopt;
  return static_cast<double>(raw) / 600.0;
}
std::optional<double> lat_10min(std::int64_t raw) {
  if (raw == 91 * 600) return std::nullopt;
  return static_cast<double>(raw) / 600.0;
}
// SOG in 0.1 kn (1023 = not available; 1022 = 102.2 kn or more, kept as 102.2).
std::optional<double> sog_01kn(std::uint64_t raw) {
  if (raw == 1023) return std::nullopt;
  return static_cast<double>(raw) / 10.0;
}
// COG in 0.1 deg (3600 = not available; 3601.. are invalid but passed on, as gpsd does).
std::optional<double> cog_01deg(std::uint64_t raw) {
  if (raw == 3600) return std::nullopt;
  return static_cast<double>(raw) / 10.0;
}
std::optional<int> heading(std::uint64_t raw) {
  if (raw == 511) return std::nullopt;
  return static_cast<int>(raw);
}
// Time stamp second: 60 n/a, 61 manual, 62 dead reckoning, 63 inoperative: no valid second.
std::optional<int> second_of(std::uint64_t raw) {
  if (raw >= 60) return std::nullopt;
  return static_cast<int>(raw);
}

// ---------------------------------------------------------------------------------------------
// Emitting

void emit(FieldSink& s, std::string_view key, const std::optional<double>& v, int decimals) {
  if (v) s.real(key, *v, decimals);
  else s.null(key);
}
void emit(FieldSink& s, std::string_view key, const std::optional<int>& v) {
  if (v) s.integer(key, *v);
  else s.null(key);
}
void emit_u(FieldSink& s, std::string_view key, std::uint64_t v) {
  s.integer(key, static_cast<std::int64_t>(v));
}

void emit_header(FieldSink& s, const AisBits& b) {
  emit_u(s, "type", b.u(0, 6));
  emit_u(s, "repeat", b.u(6, 2));
  emit_u(s, "mmsi", b.u(8, 30));
}
void emit_header(FieldSink& s, unsigned type, unsigned repeat, std::uint32_t mmsi) {
  emit_u(s, "type", type);
  emit_u(s, "repeat", repeat);
  emit_u(s, "mmsi", mmsi);
}

// gpsd's form of a binary payload: "<bits>:<hex>", the hex in whole bytes, zero-padded.
void emit_data(FieldSink& s, const AisBits& b, std::size_t start, std::size_t len) {
  char count[24];
  const int n = std::snprintf(count, sizeof count, "%zu:", len);
  std::string out(count, static_cast<std::size_t>(n));
  out += b.hex(start, len);
  if (((len + 3) / 4) % 2 != 0) out.push_back('0');
  s.text("data", out);
}

// ROT_AIS: deg/min = sign * (raw / 4.733)^2; +-127 = turning faster than 5 deg/30 s without a
// turn indicator (gpsd's "fastright"/"fastleft"); -128 = not available.
void emit_turn(FieldSink& s, int raw) {
  s.integer("turn_raw", raw);
  if (raw == -128) {
    s.null("turn");
  } else if (raw == 127) {
    s.text("turn", "fastright");
  } else if (raw == -127) {
    s.text("turn", "fastleft");
  } else {
    const double mag = static_cast<double>(raw) / 4.733;
    const double deg = (raw < 0 ? -1.0 : 1.0) * mag * mag;
    s.real("turn", std::round(deg * 1000.0) / 1000.0, 3);
  }
}

void emit_radio(FieldSink& s, const std::optional<std::uint32_t>& radio) {
  if (radio) emit_u(s, "radio", *radio);
  else s.null("radio");
}

void emit_dims(FieldSink& s, const AisDimensions& d) {
  emit_u(s, "to_bow", d.to_bow);
  emit_u(s, "to_stern", d.to_stern);
  emit_u(s, "to_port", d.to_port);
  emit_u(s, "to_starboard", d.to_starboard);
}

AisDimensions dims_at(const AisBits& b, std::size_t at) {
  return {static_cast<unsigned>(b.u(at, 9)), static_cast<unsigned>(b.u(at + 9, 9)),
          static_cast<unsigned>(b.u(at + 18, 6)), static_cast<unsigned>(b.u(at + 24, 6))};
}

// ---------------------------------------------------------------------------------------------
// Typed decoders (no length check: the callers have done it)

void header_into(const AisBits& b, unsigned& type, unsigned& repeat, std::uint32_t& mmsi) {
  type = static_cast<unsigned>(b.u(0, 6));
  repeat = static_cast<unsigned>(b.u(6, 2));
  mmsi = static_cast<std::uint32_t>(b.u(8, 30));
}

AisPositionReport class_a_report(const AisBits& b) {
  AisPositionReport r;
  header_into(b, r.type, r.repeat, r.mmsi);
  r.nav_status = static_cast<unsigned>(b.u(38, 4));
  r.turn_raw = static_cast<int>(b.s(42, 8));
  r.sog_kn = sog_01kn(b.u(50, 10));
  r.accuracy = b.flag(60);
  r.lon_deg = lon_1e4min(b.s(61, 28));
  r.lat_deg = lat_1e4min(b.s(89, 27));
  r.cog_deg = cog_01deg(b.u(116, 12));
  r.heading_deg = heading(b.u(128, 9));
  r.second_raw = static_cast<unsigned>(b.u(137, 6));
  r.second = second_of(r.second_raw);
  r.maneuver = static_cast<unsigned>(b.u(143, 2));
  r.raim = b.flag(148);
  if (b.size() >= 168) r.radio = static_cast<std::uint32_t>(b.u(149, 19));
  return r;
}

// Types 18 and 19 share the layout up to bit 139 (19's regional field is 4 bits, not 2 + flags).
AisPositionReport class_b_report(const AisBits& b) {
  AisPositionReport r;
  header_into(b, r.type, r.repeat, r.mmsi);
  r.class_b = true;
  r.reserved = static_cast<unsigned>(b.u(38, 8));
  r.sog_kn = sog_01kn(b.u(46, 10));
  r.accuracy = b.flag(56);
  r.lon_deg = lon_1e4min(b.s(57, 28));
  r.lat_deg = lat_1e4min(b.s(85, 27));
  r.cog_deg = cog_01deg(b.u(112, 12));
  r.heading_deg = heading(b.u(124, 9));
  r.second_raw = static_cast<unsigned>(b.u(133, 6));
  r.second = second_of(r.second_raw);
  if (r.type == 18) {
    r.regional = static_cast<unsigned>(b.u(139, 2));
    r.cs = b.flag(141);
    r.display = b.flag(142);
    r.dsc = b.flag(143);
    r.band = b.flag(144);
    r.msg22 = b.flag(145);
    r.assigned = b.flag(146);
    r.raim = b.flag(147);
    r.radio = static_cast<std::uint32_t>(b.u(148, 20));
  } else {
    r.regional = static_cast<unsigned>(b.u(139, 4));
    r.raim = b.flag(305);
    r.assigned = b.flag(307);
  }
  return r;
}

// Type 27: position in 1/10 minute, speed in knots (63 n/a), course in degrees (511 n/a).
AisPositionReport long_range_report(const AisBits& b) {
  AisPositionReport r;
  header_into(b, r.type, r.repeat, r.mmsi);
  r.accuracy = b.flag(38);
  r.raim = b.flag(39);
  r.nav_status = static_cast<unsigned>(b.u(40, 4));
  r.lon_deg = lon_10min(b.s(44, 18));
  r.lat_deg = lat_10min(b.s(62, 17));
  const auto sog = b.u(79, 6);
  if (sog != 63) r.sog_kn = static_cast<double>(sog);
  const auto cog = b.u(85, 9);
  if (cog != 511) r.cog_deg = static_cast<double>(cog);
  r.gnss = b.flag(94);
  return r;
}

AisPositionReport position_of(const AisBits& b, unsigned type) {
  if (type == 27) return long_range_report(b);
  if (type == 18 || type == 19) return class_b_report(b);
  return class_a_report(b);
}

AisStaticData static_5(const AisBits& b) {
  AisStaticData d;
  header_into(b, d.type, d.repeat, d.mmsi);
  d.ais_version = static_cast<unsigned>(b.u(38, 2));
  d.imo = static_cast<std::uint32_t>(b.u(40, 30));
  d.callsign = b.text(70, 7);
  d.shipname = b.text(112, 20);
  d.shiptype = static_cast<unsigned>(b.u(232, 8));
  d.dimensions = dims_at(b, 240);
  d.epfd = static_cast<unsigned>(b.u(270, 4));
  d.eta_month = static_cast<unsigned>(b.u(274, 4));
  d.eta_day = static_cast<unsigned>(b.u(278, 5));
  d.eta_hour = static_cast<unsigned>(b.u(283, 5));
  d.eta_minute = static_cast<unsigned>(b.u(288, 6));
  d.draught_m = static_cast<double>(b.u(294, 8)) / 10.0;
  d.destination = b.text(302, 20);
  d.dte = b.flag(422);  // reads 0 (DTE ready) on a 420-bit payload, as gpsd
  return d;
}

AisStaticData static_19(const AisBits& b) {
  AisStaticData d;
  header_into(b, d.type, d.repeat, d.mmsi);
  d.shipname = b.text(143, 20);
  d.shiptype = static_cast<unsigned>(b.u(263, 8));
  d.dimensions = dims_at(b, 271);
  d.epfd = static_cast<unsigned>(b.u(301, 4));
  d.dte = b.flag(306);
  return d;
}

AisStaticData static_24(const AisBits& b) {
  AisStaticData d;
  header_into(b, d.type, d.repeat, d.mmsi);
  if (b.u(38, 2) == 0) {
    d.part = 'A';
    d.shipname = b.text(40, 20);
    return d;
  }
  d.part = 'B';
  d.shiptype = static_cast<unsigned>(b.u(40, 8));
  d.vendorid = b.text(48, 3);
  d.model = static_cast<unsigned>(b.u(66, 4));
  d.serial = static_cast<std::uint32_t>(b.u(70, 20));
  d.callsign = b.text(90, 7);
  // An auxiliary craft (MMSI 98xxxxxxx) sends its mother ship's MMSI instead of dimensions.
  if (auxiliary_mmsi(d.mmsi)) d.mothership_mmsi = static_cast<std::uint32_t>(b.u(132, 30));
  else d.dimensions = dims_at(b, 132);
  return d;
}

AisStaticData static_of(const AisBits& b, unsigned type) {
  if (type == 5) return static_5(b);
  if (type == 19) return static_19(b);
  return static_24(b);
}

// ---------------------------------------------------------------------------------------------
// Per-type emitters (length already checked)

void emit_position_common(FieldSink& s, const AisPositionReport& r) {
  emit(s, "speed", r.sog_kn, 1);
  s.boolean("accuracy", r.accuracy);
  emit(s, "lon", r.lon_deg, 7);
  emit(s, "lat", r.lat_deg, 7);
  emit(s, "course", r.cog_deg, 1);
  emit(s, "heading", r.heading_deg);
  emit(s, "second", r.second);
}

void emit_class_a(FieldSink& s, const AisBits& b) {
  const AisPositionReport r = class_a_report(b);
  emit_header(s, r.type, r.repeat, r.mmsi);
  emit_u(s, "status", *r.nav_status);
  emit_turn(s, *r.turn_raw);
  emit_position_common(s, r);
  emit_u(s, "maneuver", r.maneuver);
  s.boolean("raim", r.raim);
  emit_radio(s, r.radio);
}

void emit_18(FieldSink& s, const AisBits& b) {
  const AisPositionReport r = class_b_report(b);
  emit_header(s, r.type, r.repeat, r.mmsi);
  emit_u(s, "reserved", r.reserved);
  emit_position_common(s, r);
  emit_u(s, "regional", r.regional);
  s.boolean("cs", r.cs);
  s.boolean("display", r.display);
  s.boolean("dsc", r.dsc);
  s.boolean("band", r.band);
  s.boolean("msg22", r.msg22);
  s.boolean("assigned", r.assigned);
  s.boolean("raim", r.raim);
  emit_radio(s, r.radio);
}

void emit_19(FieldSink& s, const AisBits& b) {
  const AisPositionReport r = class_b_report(b);
  const AisStaticData d = static_19(b);
  emit_header(s, r.type, r.repeat, r.mmsi);
  emit_u(s, "reserved", r.reserved);
  emit_position_common(s, r);
  emit_u(s, "regional", r.regional);
  s.text("shipname", *d.shipname);
  emit_u(s, "shiptype", *d.shiptype);
  emit_dims(s, *d.dimensions);
  emit_u(s, "epfd", *d.epfd);
  s.boolean("raim", r.raim);
  emit_u(s, "dte", *d.dte ? 1 : 0);
  s.boolean("assigned", r.assigned);
}

void emit_27(FieldSink& s, const AisBits& b) {
  const AisPositionReport r = long_range_report(b);
  emit_header(s, r.type, r.repeat, r.mmsi);
  emit_u(s, "status", *r.nav_status);
  s.boolean("accuracy", r.accuracy);
  emit(s, "lon", r.lon_deg, 4);
  emit(s, "lat", r.lat_deg, 4);
  // Whole knots and degrees: integers, as gpsd prints them.
  if (r.sog_kn) s.integer("speed", static_cast<std::int64_t>(*r.sog_kn));
  else s.null("speed");
  if (r.cog_deg) s.integer("course", static_cast<std::int64_t>(*r.cog_deg));
  else s.null("course");
  s.boolean("raim", r.raim);
  s.boolean("gnss", r.gnss);
}

void emit_5(FieldSink& s, const AisBits& b) {
  const AisStaticData d = static_5(b);
  emit_header(s, d.type, d.repeat, d.mmsi);
  emit_u(s, "imo", *d.imo);
  emit_u(s, "ais_version", *d.ais_version);
  s.text("callsign", *d.callsign);
  s.text("shipname", *d.shipname);
  emit_u(s, "shiptype", *d.shiptype);
  emit_dims(s, *d.dimensions);
  emit_u(s, "epfd", *d.epfd);
  // gpsd's ETA form, "MM-DDTHH:MMZ" (00-00T24:60Z when not available).
  char eta[32];
  std::snprintf(eta, sizeof eta, "%02u-%02uT%02u:%02uZ", d.eta_month, d.eta_day, d.eta_hour,
                d.eta_minute);
  s.text("eta", eta);
  s.real("draught", *d.draught_m, 1);
  s.text("destination", *d.destination);
  emit_u(s, "dte", *d.dte ? 1 : 0);
}

void emit_24(FieldSink& s, const AisBits& b) {
  const AisStaticData d = static_24(b);
  emit_header(s, d.type, d.repeat, d.mmsi);
  if (d.part == 'A') {
    s.text("part", "A");
    s.text("shipname", *d.shipname);
    return;
  }
  s.text("part", "B");
  emit_u(s, "shiptype", *d.shiptype);
  s.text("vendorid", *d.vendorid);
  emit_u(s, "model", d.model);
  emit_u(s, "serial", d.serial);
  s.text("callsign", *d.callsign);
  if (d.mothership_mmsi) emit_u(s, "mothership_mmsi", *d.mothership_mmsi);
  else emit_dims(s, *d.dimensions);
}

// Types 4 and 11: base station report / UTC date response.
void emit_4_11(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  char ts[48];
  std::snprintf(ts, sizeof ts, "%04u-%02u-%02uT%02u:%02u:%02uZ", static_cast<unsigned>(b.u(38, 14)),
                static_cast<unsigned>(b.u(52, 4)), static_cast<unsigned>(b.u(56, 5)),
                static_cast<unsigned>(b.u(61, 5)), static_cast<unsigned>(b.u(66, 6)),
                static_cast<unsigned>(b.u(72, 6)));
  s.text("timestamp", ts);
  s.boolean("accuracy", b.flag(78));
  emit(s, "lon", lon_1e4min(b.s(79, 28)), 7);
  emit(s, "lat", lat_1e4min(b.s(107, 27)), 7);
  emit_u(s, "epfd", b.u(134, 4));
  s.boolean("raim", b.flag(148));
  emit_u(s, "radio", b.u(149, 19));
}

// Type 6: addressed binary message. Application payloads are passed on as data, not decoded.
void emit_6(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "seqno", b.u(38, 2));
  emit_u(s, "dest_mmsi", b.u(40, 30));
  s.boolean("retransmit", b.flag(70));
  emit_u(s, "dac", b.u(72, 10));
  emit_u(s, "fid", b.u(82, 6));
  emit_data(s, b, 88, b.size() - 88);
}

// Types 7 and 13: acknowledgements of up to four messages. gpsd prints all four MMSIs (0 when
// absent); each is followed by a 2-bit sequence number that gpsd does not report.
void emit_7_13(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "mmsi1", b.u(40, 30));
  emit_u(s, "mmsi2", b.u(72, 30));
  emit_u(s, "mmsi3", b.u(104, 30));
  emit_u(s, "mmsi4", b.u(136, 30));
}

// Type 8: binary broadcast. DAC 1 FID 11/31 (meteorological and hydrographic data) is decoded
// into fields (ais_met_hydro.cpp); other applications, and met/hydro payloads too short for their
// layout, are passed on as data.
void emit_8(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  const auto dac = b.u(40, 10);
  const auto fid = b.u(50, 6);
  emit_u(s, "dac", dac);
  emit_u(s, "fid", fid);
  if (dac == 1 && (fid == 11 || fid == 31) && emit_met_hydro(b, 56, static_cast<int>(fid), s)) return;
  emit_data(s, b, 56, b.size() - 56);
}

// Type 9: SAR aircraft position. Speed in whole knots (1023 n/a), altitude in metres (4095 n/a).
void emit_9(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  const auto alt = b.u(38, 12);
  if (alt == 4095) s.null("alt");
  else emit_u(s, "alt", alt);
  const auto sog = b.u(50, 10);
  if (sog == 1023) s.null("speed");
  else emit_u(s, "speed", sog);
  s.boolean("accuracy", b.flag(60));
  emit(s, "lon", lon_1e4min(b.s(61, 28)), 7);
  emit(s, "lat", lat_1e4min(b.s(89, 27)), 7);
  emit(s, "course", cog_01deg(b.u(116, 12)), 1);
  emit(s, "second", second_of(b.u(128, 6)));
  emit_u(s, "regional", b.u(134, 8));
  emit_u(s, "dte", b.u(142, 1));
  s.boolean("assigned", b.flag(146));
  s.boolean("raim", b.flag(147));
  emit_u(s, "radio", b.u(148, 20));
}

void emit_10(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "dest_mmsi", b.u(40, 30));
}

void emit_12(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "seqno", b.u(38, 2));
  emit_u(s, "dest_mmsi", b.u(40, 30));
  s.boolean("retransmit", b.flag(70));
  s.text("text", b.text(72, (b.size() - 72) / 6));
}

void emit_14(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  s.text("text", b.text(40, (b.size() - 40) / 6));
}

// Type 15: interrogation. gpsd prints every slot of the longest form (0 when absent).
void emit_15(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "mmsi1", b.u(40, 30));
  emit_u(s, "type1_1", b.u(70, 6));
  emit_u(s, "offset1_1", b.u(76, 12));
  emit_u(s, "type1_2", b.u(90, 6));
  emit_u(s, "offset1_2", b.u(96, 12));
  emit_u(s, "mmsi2", b.u(110, 30));
  emit_u(s, "type2_1", b.u(140, 6));
  emit_u(s, "offset2_1", b.u(146, 12));
}

// Type 16: assigned mode command, one or two stations.
void emit_16(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "mmsi1", b.u(40, 30));
  emit_u(s, "offset1", b.u(70, 12));
  emit_u(s, "increment1", b.u(82, 10));
  // The one-station form (96 bits) ends in 4 spare bits: not a second station.
  const bool two = b.size() >= 144;
  emit_u(s, "mmsi2", two ? b.u(92, 30) : 0);
  emit_u(s, "offset2", two ? b.u(122, 12) : 0);
  emit_u(s, "increment2", two ? b.u(134, 10) : 0);
}

// Type 17: DGNSS corrections; the RTCM payload is passed on as data.
void emit_17(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit(s, "lon", lon_10min(b.s(40, 18)), 4);
  emit(s, "lat", lat_10min(b.s(58, 17)), 4);
  emit_data(s, b, 80, b.size() - 80);
}

// Type 20: data link management, up to four slot reservations of 30 bits from bit 40.
void emit_20(FieldSink& s, const AisBits& b) {
  static constexpr std::string_view kKeys[4][4] = {
      {"offset1", "number1", "timeout1", "increment1"},
      {"offset2", "number2", "timeout2", "increment2"},
      {"offset3", "number3", "timeout3", "increment3"},
      {"offset4", "number4", "timeout4", "increment4"}};
  emit_header(s, b);
  for (std::size_t i = 0; i < 4; ++i) {
    const std::size_t at = 40 + 30 * i;
    emit_u(s, kKeys[i][0], b.u(at, 12));
    emit_u(s, kKeys[i][1], b.u(at + 12, 4));
    emit_u(s, kKeys[i][2], b.u(at + 16, 3));
    emit_u(s, kKeys[i][3], b.u(at + 19, 11));
  }
}

// Type 21 name: 20 characters, continued by the extension after bit 272 only when all 20 are
// used (no '@' padding), as gpsd does; blanks inside the 20 are kept when an extension follows.
std::string aton_name(const AisBits& b) {
  std::string name = b.text(43, 20);
  if (b.size() <= 272) return name;
  for (std::size_t i = 0; i < 20; ++i) {
    if (b.u(43 + 6 * i, 6) == 0) return name;
  }
  const std::string ext = b.text(272, (b.size() - 272) / 6);
  if (!ext.empty()) {
    name.resize(20, ' ');
    name += ext;
  }
  return name;
}

// Type 21: aid-to-navigation report.
void emit_21(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "aid_type", b.u(38, 5));
  s.text("name", aton_name(b));
  emit(s, "lon", lon_1e4min(b.s(164, 28)), 7);
  emit(s, "lat", lat_1e4min(b.s(192, 27)), 7);
  s.boolean("accuracy", b.flag(163));
  emit_dims(s, dims_at(b, 219));
  emit_u(s, "epfd", b.u(249, 4));
  emit(s, "second", second_of(b.u(253, 6)));
  s.boolean("off_position", b.flag(259));
  emit_u(s, "regional", b.u(260, 8));
  s.boolean("raim", b.flag(268));
  s.boolean("virtual_aid", b.flag(269));
  s.boolean("assigned", b.flag(270));
}

// Type 22: channel management; a broadcast one carries a zone (1/10 minute corners), an addressed
// one two destination MMSIs in the same bits.
void emit_22(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  emit_u(s, "channel_a", b.u(40, 12));
  emit_u(s, "channel_b", b.u(52, 12));
  emit_u(s, "txrx", b.u(64, 4));
  s.boolean("power", b.flag(68));
  const bool addressed = b.flag(139);
  if (addressed) {
    emit_u(s, "dest1", b.u(69, 30));
    emit_u(s, "dest2", b.u(104, 30));
  } else {
    s.real("ne_lon", static_cast<double>(b.s(69, 18)) / 600.0, 6);
    s.real("ne_lat", static_cast<double>(b.s(87, 17)) / 600.0, 6);
    s.real("sw_lon", static_cast<double>(b.s(104, 18)) / 600.0, 6);
    s.real("sw_lat", static_cast<double>(b.s(122, 17)) / 600.0, 6);
  }
  s.boolean("addressed", addressed);
  s.boolean("band_a", b.flag(140));
  s.boolean("band_b", b.flag(141));
  emit_u(s, "zonesize", b.u(142, 3));
}

// Type 23: group assignment command.
void emit_23(FieldSink& s, const AisBits& b) {
  emit_header(s, b);
  s.real("ne_lon", static_cast<double>(b.s(40, 18)) / 600.0, 6);
  s.real("ne_lat", static_cast<double>(b.s(58, 17)) / 600.0, 6);
  s.real("sw_lon", static_cast<double>(b.s(75, 18)) / 600.0, 6);
  s.real("sw_lat", static_cast<double>(b.s(93, 17)) / 600.0, 6);
  emit_u(s, "stationtype", b.u(110, 4));
  emit_u(s, "shiptype", b.u(114, 8));
  emit_u(s, "txrx", b.u(144, 2));
  emit_u(s, "interval", b.u(146, 4));
  emit_u(s, "quiet", b.u(150, 4));
}

// Types 25 and 26: single / multiple slot binary messages. gpsd prints dest_mmsi and app_id as 0
// when the flags say they are absent; type 26 ends with a 20-bit communication state.
void emit_25_26(FieldSink& s, const AisBits& b, bool multislot) {
  emit_header(s, b);
  const bool addressed = b.flag(38);
  const bool structured = b.flag(39);
  std::size_t at = 40;
  s.boolean("addressed", addressed);
  s.boolean("structured", structured);
  emit_u(s, "dest_mmsi", addressed ? b.u(at, 30) : 0);
  if (addressed) at += 30;
  emit_u(s, "app_id", structured ? b.u(at, 16) : 0);
  if (structured) at += 16;
  const std::size_t end = multislot ? b.size() - 20 : b.size();
  emit_data(s, b, at, end - at);
  if (multislot) emit_u(s, "radio", b.u(end, 20));
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Public

Reject decode_ais(const AisBits& bits, FieldSink& sink, const AisDecodeOptions& options, std::string* detail) {
  if (const Reject r = check(bits, options, detail); r != Reject::none) return r;
  switch (bits.u(0, 6)) {
    case 1: case 2: case 3: emit_class_a(sink, bits); break;
    case 4: case 11: emit_4_11(sink, bits); break;
    case 5: emit_5(sink, bits); break;
    case 6: emit_6(sink, bits); break;
    case 7: case 13: emit_7_13(sink, bits); break;
    case 8: emit_8(sink, bits); break;
    case 9: emit_9(sink, bits); break;
    case 10: emit_10(sink, bits); break;
    case 12: emit_12(sink, bits); break;
    case 14: emit_14(sink, bits); break;
    case 15: emit_15(sink, bits); break;
    case 16: emit_16(sink, bits); break;
    case 17: emit_17(sink, bits); break;
    case 18: emit_18(sink, bits); break;
    case 19: emit_19(sink, bits); break;
    case 20: emit_20(sink, bits); break;
    case 21: emit_21(sink, bits); break;
    case 22: emit_22(sink, bits); break;
    case 23: emit_23(sink, bits); break;
    case 24: emit_24(sink, bits); break;
    case 25: emit_25_26(sink, bits, false); break;
    case 26: emit_25_26(sink, bits, true); break;
    case 27: emit_27(sink, bits); break;
    default:  // unreachable: check() rejected it
      if (detail) *detail = "message type " + std::to_string(bits.u(0, 6)) + " (defined: 1-27)";
      return Reject::unknown_type;
  }
  return Reject::none;
}

std::optional<AisPositionReport> position_report(const AisBits& bits) {
  if (check(bits, {}) != Reject::none) return std::nullopt;
  const auto type = static_cast<unsigned>(bits.u(0, 6));
  if (type > 3 && type != 18 && type != 19 && type != 27) return std::nullopt;
  return position_of(bits, type);
}

std::optional<AisStaticData> static_data(const AisBits& bits) {
  if (check(bits, {}) != Reject::none) return std::nullopt;
  const auto type = static_cast<unsigned>(bits.u(0, 6));
  if (type != 5 && type != 19 && type != 24) return std::nullopt;
  return static_of(bits, type);
}

}  // namespace voyage
