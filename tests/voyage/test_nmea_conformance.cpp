// NMEA 0183 conformance against ../shared/corpus/nmea (see its README):
//  - synthetic_marine.expect.jsonl: every case's meaning (values, signs, null for "not
//    available", rejects with their reason for the F-cases), written here in our key names;
//  - the real logs' *.truth.jsonl: our values against pynmea2's and Signal K's (SI units converted
//    back), compared where the references agree; where only one reference reads a field, against
//    that one; where they disagree the value is not compared and the pair is counted (the
//    README's Signal K quirks: bad numbers as 0, VTG speed from km/h, ...; we do not follow them).
#include <cmath>
#include <functional>
#include <iostream>
#include <numbers>
#include <set>

#include "test_support.hpp"

using namespace voyage_test;
using voyage::Reject;

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr double kKnPerMps = 3600.0 / 1852.0;

// ---------------------------------------------------------------------------------------------
// synthetic_marine: expectations per case, in our keys (nmea_sentences.hpp), from the case's
// "expect" (the field definitions), not from a parser.

struct Expect {
  std::string id;
  json fields;                 // key -> value every record of the case must have (null = not available)
  std::string reject;          // non-empty: the case's (lenient) outcome is this reject
  std::string strict_reject;   // non-empty: strict mode rejects with this reason
  std::size_t records = 1;     // records the case yields (lenient)
};

const std::vector<Expect>& synthetic_expectations() {
  static const std::vector<Expect> e = {
      {"R01", {{"rudder_starboard_deg", 10.5}, {"rudder_starboard_valid", true}, {"rudder_port_deg", nullptr}}},
      {"R02", {{"rudder_starboard_deg", -32.0}, {"rudder_port_deg", -31.5}}},  // both to port: negative
      {"R03", {{"rudder_starboard_deg", 0.0}, {"rudder_port_deg", nullptr}}},
      {"R04", {{"rudder_starboard_deg", nullptr}, {"rudder_port_deg", nullptr}}},
      {"R05", {{"rudder_starboard_deg", nullptr}, {"rudder_starboard_valid", false}}},  // 5.0 but status V
      {"T01", {{"rate_of_turn_deg_per_min", -2.3}, {"valid", true}}},  // bow to port
      {"T02", {{"rate_of_turn_deg_per_min", 35.6}}},
      {"T03", {{"rate_of_turn_deg_per_min", nullptr}, {"valid", false}}},
      {"T04", {{"rate_of_turn_deg_per_min", nullptr}}},
      {"T05", {{"rate_of_turn_deg_per_min", -0.5}}},
      {"H01", {{"heading_true_deg", 359.9}}},
      {"H02", {{"heading_true_deg", 0.0}}},
      {"H03", {{"heading_true_deg", nullptr}}},
      // 361 is out of range: the value must not come through; we reject the sentence (bad_field).
      {"H04", {}, "bad_field", "bad_field", 0},
      {"H05", {{"heading_magnetic_deg", 101.1}, {"deviation_deg", nullptr}, {"variation_deg", -7.1}, {"heading_true_deg", 94.0}}},
      {"G01", {{"time_utc", "12:35:19"}, {"lat_deg", 48.1173}, {"lon_deg", 11.516666667}, {"fix_quality", 1},
               {"satellites", 8}, {"hdop", 0.9}, {"altitude_m", 545.4}}},
      {"G02", {{"talker", "GN"}, {"lat_deg", 44.069006}, {"lon_deg", -121.314327}, {"geoid_separation_m", -21.3}}},
      {"G03", {{"time_utc", "23:59:59.99"}, {"lat_deg", 0.0}, {"lon_deg", -1.6667e-06}, {"fix_quality", 2},
               {"dgps_age_s", 3.5}, {"dgps_station", "0120"}, {"hdop", nullptr}}},
      {"G04", {{"valid", false}, {"lat_deg", nullptr}, {"lon_deg", nullptr}}},
      {"G05", {{"talker", "IN"}, {"lat_deg", -22.001848}, {"lon_deg", -17.939324}, {"altitude_m", -2.76}}},
      {"Z01", {{"utc", "2002-07-04T20:15:30Z"}, {"zone_offset_min", 0}}},
      // local = UTC + zone: "-05,30" is 5 h 30 min behind UTC.
      {"Z02", {{"utc", "2023-12-31T23:59:59.99Z"}, {"zone_hours", -5}, {"zone_minutes", 30}, {"zone_offset_min", -330}}},
      {"Z03", {{"utc", "2014-08-01T00:00:00.70Z"}, {"zone_offset_min", nullptr}}},
      {"C01", {{"utc", "1994-11-19T22:54:46Z"}, {"lat_deg", 49.274167}, {"lon_deg", -123.185333}, {"sog_kn", 0.5},
               {"cog_true_deg", 54.7}, {"variation_deg", 20.3}}},
      {"C02", {{"utc", "2015-07-20T09:22:11Z"}, {"lat_deg", 57.98495}, {"lon_deg", 11.739057}, {"sog_kn", 5.257},
               {"cog_true_deg", 28.27}, {"mode", "autonomous"}}},
      {"C03", {{"valid", false}, {"lat_deg", nullptr}, {"mode", "not_valid"}, {"nav_status", "not_valid"}}},
      {"C04", {{"utc", "1994-03-23T12:35:19Z"}, {"variation_deg", -3.1}}},  // yy 94 -> 1994; W negative
      {"V01", {{"cog_true_deg", 54.7}, {"cog_magnetic_deg", 34.4}, {"sog_kn", 5.5}, {"sog_kmh", 10.2}}},
      {"V02", {{"cog_true_deg", 54.7}, {"cog_magnetic_deg", 34.4}, {"sog_kn", 5.5}, {"sog_kmh", 10.2}}},
      {"V03", {{"cog_true_deg", nullptr}, {"sog_kn", 0.0}, {"mode", "not_valid"}, {"valid", false}}},
      {"V04", {{"cog_true_deg", 54.7}, {"cog_magnetic_deg", 34.4}, {"sog_kn", 5.5}, {"sog_kmh", 10.2}}},
      {"P01", {{"source", "shaft"}, {"number", 1}, {"speed_rpm", 74.2}, {"pitch_pct", 12.5}}},
      {"P02", {{"source", "engine"}, {"number", 2}, {"speed_rpm", -850.0}, {"pitch_pct", -60.0}}},  // astern
      {"P03", {{"speed_rpm", nullptr}, {"number", 0}}},
      {"B01", {{"stw_long_kn", 12.5}, {"stw_trans_kn", 0.3}, {"sog_long_kn", 12.8}, {"sog_trans_kn", -0.2},
               {"stern_trans_water_kn", 0.1}, {"stern_trans_ground_kn", -0.1}}},
      {"B02", {{"stw_long_kn", 12.5}, {"stw_trans_kn", 0.3}, {"sog_long_kn", 12.8}, {"sog_trans_kn", -0.2}}},
      {"B03", {{"stw_long_kn", 15.0}, {"sog_long_kn", nullptr}, {"sog_trans_kn", nullptr}}},
      {"W01", {{"wind_angle_deg", 45.0}, {"reference", "relative"}, {"wind_speed_kn", 12.3}}},
      {"W02", {{"wind_angle_deg", 270.0}, {"reference", "true"}, {"wind_speed_mps", 6.5}}},
      {"W03", {{"wind_angle_deg", nullptr}, {"wind_speed_kn", nullptr}}},
      {"W04", {{"wind_speed_kmh", 20.0}}},
      {"D01", {{"depth_below_transducer_m", 12.3}, {"offset_m", 0.5}}},   // + : transducer to waterline
      {"D02", {{"depth_below_transducer_m", 12.3}, {"offset_m", -1.8}}},  // - : transducer to keel
      {"D03", {{"depth_below_transducer_m", nullptr}, {"offset_m", nullptr}}},
      {"A01", {{"override", false}, {"commanded_rudder_deg", 5.0}, {"commanded_rudder_direction", "starboard"},
               {"steering_mode", "heading_control"}, {"turn_mode", "none"}, {"rudder_limit_deg", 30.0},
               {"off_heading_limit_deg", 10.0}, {"radius_nm", 0.5}, {"rate_of_turn_deg_per_min", 20.0},
               {"heading_to_steer_deg", 90.0}, {"off_track_limit_nm", 0.1}, {"commanded_track_deg", 90.0},
               {"heading_reference", "true"}}},
      {"A02", {{"override", false}, {"commanded_rudder_deg", 5.0}, {"steering_mode", "heading_control"},
               {"rudder_limit_ok", true}, {"off_heading_limit_ok", true}, {"off_track_limit_ok", false},
               {"vessel_heading_deg", 89.5}}},
      {"A03", {{"override", true}, {"steering_mode", "manual"}, {"commanded_rudder_deg", nullptr},
               {"heading_to_steer_deg", nullptr}, {"rudder_limit_deg", nullptr}}},
      {"E01", {{"sentence", "TTD"}, {"total_sentences", 1}, {"sentence_number", 1}, {"sequence_id", 0}, {"fill_bits", 0}}},
      {"E02", {{"sentence", "TTD"}, {"total_sentences", 2}, {"sequence_id", 3}}, "", "", 2},
      {"N01", {{"lat_deg", 48.1173}, {"lon_deg", 11.516666667}, {"name", "WPT001"}}},
      {"N02", {{"name", "HAKE 1"}}},
      {"N03", {{"route_id", "RT01"}, {"mode", "complete"}, {"total_sentences", 2}}, "", "", 2},
      {"N04", {{"route_id", "RT02"}, {"mode", "working"}, {"waypoints", {"A", "B"}}}},
      {"N05", {{"target_number", 1}, {"distance_nm", 1.5}, {"bearing_true_deg", 45.0}, {"speed_kn", 12.0},
               {"course_true_deg", 180.0}, {"cpa_nm", 0.5}, {"tcpa_min", 10.0}, {"status", "tracking"}}},
      {"X01", {}, "proprietary", "proprietary", 0},  // $PSXN: recognised and skipped
      {"X02", {}, "proprietary", "proprietary", 0},  // $PFEC
      {"X03", {{"heading_true_deg", 123.4}, {"tag_block", {{"checksum_ok", true}, {"source", "VDR1"}, {"unix_time_s", 1577836800}}}}},
      {"X04", {{"talker", "02"}, {"wind_angle_deg", 327.6}, {"reference", "relative"}, {"wind_speed_kn", 1.89}}},
      // "--": the README allows reject or unknown talker; we keep it as the talker text.
      {"X05", {{"talker", "--"}, {"rudder_starboard_deg", 3.0}}},
      {"F01", {}, "bad_checksum", "bad_checksum", 0},
      {"F02", {{"heading_true_deg", 123.4}, {"warning", "missing_checksum"}}, "", "missing_checksum"},
      {"F03", {{"rate_of_turn_deg_per_min", -2.3}}},
      // Over 82 characters: decoded, flagged too_long; the extra fields are ignored.
      {"F04", {{"lat_deg", 48.1173}, {"lon_deg", 11.516666667}, {"satellites", 8}, {"warning", "too_long"}}},
      {"F05", {}, "no_start", "no_start", 0},
      {"F06", {}, "wrong_start", "wrong_start", 0},
      {"F07", {{"heading_true_deg", 123.4}}},  // "$$": resync at the second '$'
      {"F08", {}, "too_few_fields", "too_few_fields", 0},
      {"F09", {}, "bad_field", "bad_field", 0},
      {"F10", {}, "", "", 2},  // two sentences on one line: split, checked below
      {"F11", {}, "too_few_fields", "", 0},  // truncated (strict: also no checksum)
      {"F12", {{"rudder_starboard_deg", 10.5}}},  // trailing blank and tab trimmed
      {"F13", {}, "bad_field", "bad_field", 0},
      {"F14", {}, "bad_field", "bad_field", 0},  // hemisphere 'X'
      {"F15", {}, "bad_field", "bad_field", 0},  // 60 minutes
      {"F16", {}, "bad_field", "bad_field", 0},  // 25 h, day 32, month 13
  };
  return e;
}

// Numbers within 1e-6 (the expectations' precision), everything else exactly.
bool same_value(const json& got, const json& want) {
  if (want.is_number() && got.is_number()) return within(got.get<double>(), want.get<double>(), 1e-6);
  if (want.is_object() && got.is_object()) {
    for (const auto& [k, v] : want.items())
      if (!got.contains(k) || !same_value(got[k], v)) return false;
    return true;
  }
  return got == want;
}

std::set<std::string> hard_reasons(const Decoded& d) {
  std::set<std::string> out;
  for (const auto& r : d.hard_rejects()) out.insert(std::string(voyage::to_string(r.reason)));
  return out;
}

std::set<std::string> all_reasons(const Decoded& d) {
  std::set<std::string> out;
  for (const auto& r : d.rejects) out.insert(std::string(voyage::to_string(r.reason)));
  return out;
}

}  // namespace

TEST_CASE("synthetic_marine: every case means what expect.jsonl says", "[nmea][corpus]") {
  CORPUS_OR_SKIP(dir, "nmea");
  std::map<std::string, const Expect*> table;
  for (const auto& e : synthetic_expectations()) table[e.id] = &e;
  voyage::DecoderOptions strict;
  strict.strict = true;
  std::size_t cases = 0, fields = 0;
  for (const auto& c : read_jsonl(dir / "synthetic_marine.expect.jsonl")) {
    const std::string id = c["case"];
    INFO(id << ": " << c["sentences"].dump() << " expect " << c["expect"].dump());
    REQUIRE(table.count(id) == 1);
    const Expect& e = *table[id];
    const auto input = c["sentences"].get<std::vector<std::string>>();
    const Decoded d = decode_lines(input);
    const Decoded s = decode_lines(input, strict);
    ++cases;
    CHECK(d.records.size() == e.records);
    if (!e.reject.empty()) CHECK(all_reasons(d) == std::set<std::string>{e.reject});
    else CHECK(d.summary.rejected() == 0);
    if (!e.strict_reject.empty()) {
      CHECK(s.records.empty());
      CHECK(all_reasons(s) == std::set<std::string>{e.strict_reject});
    } else if (e.reject.empty()) {
      CHECK(s.records.size() == e.records);  // no strict/lenient difference expected
    }
    for (const auto& r : d.records) {
      for (const auto& [key, want] : e.fields.items()) {
        ++fields;
        INFO("record " << r.dump() << " key " << key);
        CHECK(r.contains(key));
        if (r.contains(key)) CHECK(same_value(r[key], want));
      }
    }
  }
  std::cout << "[synthetic_marine] " << cases << " cases, " << fields << " expected fields checked\n";
  CHECK(cases == synthetic_expectations().size());
}

TEST_CASE("synthetic_marine: multi-record cases", "[nmea][corpus]") {
  CORPUS_OR_SKIP(dir, "nmea");
  SECTION("F10: two sentences on one line give two records of that line") {
    const Decoded d = decode_line("$HEHDT,123.4,T*2B$TIROT,-2.3,A*17");
    REQUIRE(d.records.size() == 2);
    CHECK(d.records[0]["sentence"] == "HDT");
    CHECK(d.records[1]["sentence"] == "ROT");
    CHECK(d.records[1]["rate_of_turn_deg_per_min"] == -2.3);
    CHECK(d.records[0]["lines"] == d.records[1]["lines"]);
  }
  SECTION("N03: a two-part route lists its way-points in order across the parts") {
    const Decoded d = decode_lines({"$INRTE,2,1,c,RT01,WPT001,WPT002,WPT003*6C", "$INRTE,2,2,c,RT01,WPT004*6B"});
    REQUIRE(d.records.size() == 2);
    json all = json::array();
    for (const auto& r : d.records)
      for (const auto& w : r["waypoints"]) all.push_back(w);
    CHECK(all == json::array({"WPT001", "WPT002", "WPT003", "WPT004"}));
    CHECK(d.records[1]["sentence_number"] == 2);
  }
  SECTION("E02: a two-part TTD keeps both parts' framing (no payload decoder)") {
    const Decoded d = decode_lines({"!RATTD,2,1,3,0000000000000000000000000000000,0*4B", "!RATTD,2,2,3,00000000000000,0*78"});
    REQUIRE(d.records.size() == 2);
    CHECK(d.records[0]["sentence_number"] == 1);
    CHECK(d.records[1]["sentence_number"] == 2);
    CHECK(d.records[1]["payload"] == "00000000000000");
  }
}

// ---------------------------------------------------------------------------------------------
// The real logs (and marnav's literals) against pynmea2 and Signal K.

namespace {

using Getter = std::function<std::optional<json>(const json& truth)>;

// A reference's answer: nullopt = it does not read this field; json null = it says "empty".
std::optional<json> present(const json& v) {
  if (v.is_null() || (v.is_string() && v.get<std::string>().empty())) return json(nullptr);
  return v;
}

// pynmea2's named field (as a number when it reads as one).
Getter py(std::string name) {
  return [name](const json& t) -> std::optional<json> {
    const json& f = t["pynmea2"]["fields"];
    if (!f.contains(name)) return std::nullopt;
    if (auto n = number_of(f[name])) return json(*n);
    return present(f[name]);
  };
}

// A pynmea2 text field as text (dgps station "0120", names).
Getter py_text(std::string name) {
  return [name](const json& t) -> std::optional<json> {
    const json& f = t["pynmea2"]["fields"];
    return f.contains(name) ? present(f[name]) : std::nullopt;
  };
}

// A pynmea2 value with its direction letter (W/S/L negative; E/N/R positive).
Getter py_signed(std::string name, std::string dir) {
  return [name, dir](const json& t) -> std::optional<json> {
    const json& f = t["pynmea2"]["fields"];
    if (!f.contains(name) || !f.contains(dir)) return std::nullopt;
    auto n = number_of(f[name]);
    if (!n) return json(nullptr);
    const std::string d = f[dir].is_string() ? f[dir].get<std::string>() : "";
    if (d.empty()) return json(nullptr);
    return json((d == "W" || d == "S" || d == "L") ? -*n : *n);
  };
}

// pynmea2's derived latitude/longitude; it gives 0.0 for an empty position, so an empty raw
// field (`raw`) reads as "empty" here.
Getter py_derived(std::string name, std::string raw) {
  return [name, raw](const json& t) -> std::optional<json> {
    const json& p = t["pynmea2"];
    if (!p.contains("derived") || !p["derived"].is_object() || !p["derived"].contains(name)) return std::nullopt;
    const json& f = p["fields"];
    if (!f.contains(raw) || !present(f[raw])->is_string()) return json(nullptr);
    const json& v = p["derived"][name];
    return v.is_number() ? std::optional<json>(v) : std::nullopt;
  };
}

// "hh:mm:ss[.ffffff]" (pynmea2) as seconds of the day.
std::optional<double> seconds_of_day(const json& v) {
  if (!v.is_string()) return std::nullopt;
  const std::string s = v;
  if (s.size() < 8 || s[2] != ':' || s[5] != ':') return std::nullopt;
  return std::stod(s.substr(0, 2)) * 3600 + std::stod(s.substr(3, 2)) * 60 + std::stod(s.substr(6));
}

Getter py_time(std::string name) {
  return [name](const json& t) -> std::optional<json> {
    const json& f = t["pynmea2"]["fields"];
    if (!f.contains(name)) return std::nullopt;
    if (auto s = seconds_of_day(f[name])) return json(*s);
    return json(nullptr);
  };
}

// ZDA date from pynmea2's day/month/year.
std::optional<json> py_zda_date(const json& t) {
  const json& f = t["pynmea2"]["fields"];
  for (const char* k : {"year", "month", "day"})
    if (!f.contains(k) || !f[k].is_number()) return std::nullopt;
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d-%02d-%02d", f["year"].get<int>(), f["month"].get<int>(), f["day"].get<int>());
  return json(std::string(buf));
}

// A Signal K path's value scaled (SI to our unit); `angle` wraps degrees to [0, 360).
Getter sk(std::string path, double scale = 1.0, double offset = 0.0, bool angle = false) {
  return [=](const json& t) -> std::optional<json> {
    if (!t.contains("signalk") || !t["signalk"].is_array()) return std::nullopt;
    for (const auto& e : t["signalk"]) {
      const std::string p = e["path"];
      const bool match = path.back() == '*' ? p.rfind(path.substr(0, path.size() - 1), 0) == 0 : p == path;
      if (!match) continue;
      if (!e["value"].is_number()) return json(nullptr);
      double v = e["value"].get<double>() * scale + offset;
      if (angle) v = std::fmod(v + 720.0, 360.0);
      return json(v);
    }
    return std::nullopt;
  };
}

Getter sk_position(std::string which) {
  return [which](const json& t) -> std::optional<json> {
    if (!t.contains("signalk") || !t["signalk"].is_array()) return std::nullopt;
    for (const auto& e : t["signalk"])
      if (e["path"] == "navigation.position" && e["value"].is_object() && e["value"][which].is_number())
        return e["value"][which];
    return std::nullopt;
  };
}

// Signal K's rpm: propulsion.<name>.revolutions in Hz.
std::optional<json> sk_rpm(const json& t) {
  if (!t.contains("signalk") || !t["signalk"].is_array()) return std::nullopt;
  for (const auto& e : t["signalk"]) {
    const std::string p = e["path"];
    if (p.rfind("propulsion.", 0) == 0 && p.ends_with(".revolutions") && e["value"].is_number())
      return json(e["value"].get<double>() * 60.0);
  }
  return std::nullopt;
}

// Signal K's navigation.datetime, to the second. It fills in today's date when the sentence has
// none (README), so it is only read when pynmea2 saw a date.
std::optional<json> sk_datetime(const json& t) {
  if (!t.contains("signalk") || !t["signalk"].is_array()) return std::nullopt;
  const json& f = t["pynmea2"]["fields"];
  for (const char* k : {"datestamp", "year"})
    if (f.contains(k) && !present(f[k])->is_string() && !f[k].is_number()) return std::nullopt;
  for (const auto& e : t["signalk"])
    if (e["path"] == "navigation.datetime" && e["value"].is_string()) return json(e["value"].get<std::string>().substr(0, 19));
    return std::nullopt;
}

Getter none() { return [](const json&) { return std::optional<json>(); }; }

struct Check {
  std::string key;           // ours
  Getter pynmea2, signalk;
  bool angle = false;        // compare modulo 360
  bool time = false;         // ours is "hh:mm:ss[.ff]", references seconds of day
  bool datetime19 = false;   // ours "YYYY-MM-DDThh:mm:ss...Z", compared to the second
};

// What is compared, per formatter. Signal K's SI values: rad -> deg, m/s -> kn (or km/h), K -> C,
// rad/s -> deg/min, Hz -> rpm.
const std::map<std::string, std::vector<Check>>& checks() {
  static const std::map<std::string, std::vector<Check>> c = {
      {"GGA",
       {{"lat_deg", py_derived("latitude", "lat"), sk_position("latitude")},
        {"lon_deg", py_derived("longitude", "lon"), sk_position("longitude")},
        {"time_utc", py_time("timestamp"), none(), false, true},
        {"fix_quality", py("gps_qual"), none()},
        {"satellites", py("num_sats"), sk("navigation.gnss.satellites")},
        {"hdop", py("horizontal_dil"), sk("navigation.gnss.horizontalDilution")},
        {"altitude_m", py("altitude"), sk("navigation.gnss.antennaAltitude")},
        // Signal K turns an empty separation / age into 0 (README): those pairs disagree.
        {"geoid_separation_m", py("geo_sep"), sk("navigation.gnss.geoidalSeparation")},
        {"dgps_age_s", py("age_gps_data"), sk("navigation.gnss.differentialAge")}}},
      {"GLL",
       {{"lat_deg", py_derived("latitude", "lat"), sk_position("latitude")},
        {"lon_deg", py_derived("longitude", "lon"), sk_position("longitude")},
        {"time_utc", py_time("timestamp"), none(), false, true}}},
      {"RMC",
       {{"lat_deg", py_derived("latitude", "lat"), sk_position("latitude")},
        {"lon_deg", py_derived("longitude", "lon"), sk_position("longitude")},
        {"time_utc", py_time("timestamp"), none(), false, true},
        {"sog_kn", py("spd_over_grnd"), sk("navigation.speedOverGround", kKnPerMps)},
        {"cog_true_deg", py("true_course"), sk("navigation.courseOverGroundTrue", kDeg, 0, true), true},
        {"date", py_text("datestamp"), none()},
        {"variation_deg", py_signed("mag_variation", "mag_var_dir"), sk("navigation.magneticVariation", kDeg)},
        {"utc", none(), sk_datetime, false, false, true}}},
      {"VTG",
       {{"cog_true_deg", py("true_track"), sk("navigation.courseOverGroundTrue", kDeg, 0, true), true},
        {"cog_magnetic_deg", py("mag_track"), sk("navigation.courseOverGroundMagnetic", kDeg, 0, true), true},
        // Signal K's VTG speedOverGround comes from the km/h field: compared with sog_kmh only.
        {"sog_kn", py("spd_over_grnd_kts"), none()},
        {"sog_kmh", py("spd_over_grnd_kmph"), sk("navigation.speedOverGround", 3.6)}}},
      {"HDT", {{"heading_true_deg", py("heading"), sk("navigation.headingTrue", kDeg, 0, true), true}}},
      {"HDM", {{"heading_magnetic_deg", py("heading"), sk("navigation.headingMagnetic", kDeg, 0, true), true}}},
      {"HDG",
       {{"heading_magnetic_deg", py("heading"), sk("navigation.headingMagnetic", kDeg, 0, true), true},
        {"deviation_deg", py_signed("deviation", "dev_dir"), none()},
        {"variation_deg", py_signed("variation", "var_dir"), sk("navigation.magneticVariation", kDeg)},
        {"heading_true_deg", none(), sk("navigation.headingTrue", kDeg, 0, true), true}}},
      {"ROT", {{"rate_of_turn_deg_per_min", py("rate_of_turn"), sk("navigation.rateOfTurn", kDeg * 60.0)}}},
      {"RSA",
       {{"rudder_starboard_deg", py("rsa_starboard"), sk("steering.rudderAngle", kDeg)},
        {"rudder_port_deg", py("rsa_port"), none()}}},
      {"RPM",
       {{"number", py("engine_no"), none()},
        {"speed_rpm", py("speed"), sk_rpm},
        {"pitch_pct", py("pitch"), none()}}},
      {"MWV",
       {{"wind_angle_deg", py("wind_angle"), sk("environment.wind.angle*", kDeg, 0, true), true},
        {"wind_speed_kn", py("wind_speed"), sk("environment.wind.speed*", kKnPerMps)},
        {"wind_speed_mps", py("wind_speed"), sk("environment.wind.speed*")},
        {"wind_speed_kmh", py("wind_speed"), sk("environment.wind.speed*", 3.6)}}},
      {"DPT",
       {{"depth_below_transducer_m", py("depth"), sk("environment.depth.belowTransducer")},
        {"offset_m", py("offset"), sk("environment.depth.surfaceToTransducer")},
        {"max_range_m", py("range"), none()}}},
      {"DBT",
       {{"depth_below_transducer_ft", py("depth_feet"), none()},
        {"depth_below_transducer_m", py("depth_meters"), sk("environment.depth.belowTransducer")},
        {"depth_below_transducer_fathoms", py("depth_fathoms"), none()}}},
      {"DBS",
       {{"depth_below_surface_ft", py("depth_feet"), none()},
        {"depth_below_surface_m", py("depth_meter"), sk("environment.depth.belowSurface")},
        {"depth_below_surface_fathoms", py("depth_ fathoms"), none()}}},  // sic: pynmea2's name
      {"VHW",
       {{"heading_true_deg", py("heading_true"), sk("navigation.headingTrue", kDeg, 0, true), true},
        {"heading_magnetic_deg", py("heading_magnetic"), sk("navigation.headingMagnetic", kDeg, 0, true), true},
        {"stw_kn", py("water_speed_knots"), sk("navigation.speedThroughWater", kKnPerMps)},
        {"stw_kmh", py("water_speed_km"), none()}}},
      {"MTW", {{"water_temperature_c", py("temperature"), sk("environment.water.temperature", 1.0, -273.15)}}},
      {"ZDA",
       {{"time_utc", py_time("timestamp"), none(), false, true},
        {"date", py_zda_date, none()},
        {"zone_hours", py("local_zone"), none()},
        {"zone_minutes", py("local_zone_minutes"), none()},
        {"utc", none(), sk_datetime, false, false, true}}},
      {"VBW",
       {{"stw_long_kn", py("lon_water_spd"), none()},
        {"stw_trans_kn", py("trans_water_spd"), none()},
        {"sog_long_kn", py("lon_grnd_spd"), none()},
        {"sog_trans_kn", py("trans_grnd_spd"), none()}}},
      {"WPL", {{"name", py_text("waypoint_id"), none()}}},
      {"XDR",
       {{"xdr1_type", py_text("type"), none()},
        {"xdr1_value", py("value"), none()},
        {"xdr1_unit", py_text("units"), none()},
        {"xdr1_name", py_text("id"), none()}}},
      {"TTM",
       {{"target_number", py("target_number"), none()},
        {"distance_nm", py("distance"), none()},
        {"bearing_true_deg", py("bearing"), none()},
        {"speed_kn", py("speed"), none()},
        {"cpa_nm", py("dist_cpa"), none()},
        {"tcpa_min", py("time_cpa"), none()},
        {"name", py_text("name"), none()}}},
      {"RTE",
       {{"total_sentences", py("num_in_seq"), none()},
        {"sentence_number", py("sen_num"), none()},
        {"route_id", py_text("active_route_id"), none()}}},
  };
  return c;
}

// Lines our decoder rejects although pynmea2 parsed them; each is wrong on purpose.
struct ExplainedReject {
  std::string file;
  std::uint64_t line;
  std::string reason;
  std::string why;
};
const std::vector<ExplainedReject>& explained_rejects() {
  static const std::vector<ExplainedReject> e = {
      {"marnav_test_sentences", 83, "bad_field", "RTE sentence 66 of 1 (marnav's invalid-on-purpose literal)"},
      {"synthetic_marine", 30, "bad_field", "H04: HDT 361 out of range"},
      {"synthetic_marine", 138, "too_few_fields", "F08: GGA cut after the latitude"},
      {"synthetic_marine", 144, "too_few_fields", "F11: RMC truncated"},
      {"synthetic_marine", 140, "bad_field", "F09: HDT 'abc'"},
      {"synthetic_marine", 148, "bad_field", "F13: HDT '1.2.3'"},
      {"synthetic_marine", 150, "bad_field", "F14: hemisphere 'X'"},
      {"synthetic_marine", 152, "bad_field", "F15: 60 minutes"},
      {"synthetic_marine", 154, "bad_field", "F16: ZDA 25 h, day 32, month 13"},
  };
  return e;
}

// Lines where pynmea2 misreads the layout, so neither of its values is a reference.
const std::set<std::pair<std::string, std::uint64_t>>& misread_by_pynmea2() {
  static const std::set<std::pair<std::string, std::uint64_t>> m = {
      // V04: pre-2.0 VTG without unit letters; pynmea2 maps it onto the 2.x positions (mag_track
      // = the speed). synthetic_marine.expect.jsonl's V04 checks our values instead.
      {"synthetic_marine", 64},
  };
  return m;
}

const ExplainedReject* explanation(const std::string& file, std::uint64_t line) {
  for (const auto& e : explained_rejects())
    if (e.file == file && e.line == line) return &e;
  return nullptr;
}

// Resolution of one of our real fields: half a unit of its last printed decimal.
double resolution(const Decoded& d, const std::string& key) {
  const auto& dec = d.decimals.at(0);
  const auto it = dec.find(key);
  const int digits = it == dec.end() ? 0 : it->second;
  return 0.5 * std::pow(10.0, -digits);
}

bool agree(const json& a, const json& b, double tol, bool angle) {
  if (a.is_number() && b.is_number()) {
    double diff = std::fabs(a.get<double>() - b.get<double>());
    if (angle) diff = std::fmin(diff, 360.0 - diff);
    return diff <= tol + 1e-9;
  }
  return a == b;
}

// Any "...valid" flag false: values the status qualifies are null in ours by design (pynmea2
// keeps the raw text).
bool has_invalid_status(const json& rec) {
  for (const auto& [k, v] : rec.items())
    if (k.find("valid") != std::string::npos && v.is_boolean() && !v.get<bool>()) return true;
  return false;
}

// What the comparison found (printed by the test): the references disagree only where Signal K
// turns an empty field into a value (GGA hdop / altitude / geoid separation / DGPS age -> 0, ROT
// and RPM -> 0, VTG km/h filled in from the knots field); pynmea2 and we say "empty" (null) there.
// Signal K ignores numeric talkers, VBW, WPL, RTE, TTM and XDR: those are compared with pynmea2
// alone; HDG's true heading is compared with Signal K alone (pynmea2 does not derive it).
struct NmeaStats {
  std::size_t lines = 0, both = 0, py_only = 0, sk_only = 0, disagree = 0, invalid_skipped = 0;
  std::map<std::string, std::size_t> per_formatter;
  std::vector<std::string> disagreements;
};

void compare_line(const std::string& stem, const json& t, NmeaStats& st) {
  const json& fr = t["framing"];
  const std::string formatter = fr.value("formatter", "");
  const auto it = checks().find(formatter);
  if (it == checks().end() || fr.value("checksum", "") != "ok" || fr.value("proprietary", false)) return;
  if (!t.contains("pynmea2") || !t["pynmea2"].is_object() || t["pynmea2"].contains("error")) return;
  if (misread_by_pynmea2().count({stem, t["line"].get<std::uint64_t>()})) return;
  const std::string raw = t["raw"];
  const Decoded d = decode_line(raw);
  INFO(stem << ":" << t["line"] << " " << raw);
  if (d.records.empty()) {
    const ExplainedReject* e = explanation(stem, t["line"].get<std::uint64_t>());
    INFO("rejects: " << (d.rejects.empty() ? "" : std::string(voyage::to_string(d.rejects[0].reason))));
    REQUIRE(e != nullptr);  // an unexplained reject of a sentence pynmea2 parses
    REQUIRE(d.rejects.size() == 1);
    CHECK(voyage::to_string(d.rejects[0].reason) == e->reason);
    return;
  }
  REQUIRE(d.records.size() == 1);
  const json& ours = d.records[0];
  ++st.lines;
  for (const Check& c : it->second) {
    if (!ours.contains(c.key)) continue;  // unit variants (MWV) and absent older-layout fields
    const json& got = ours[c.key];
    const auto p = c.pynmea2(t), s = c.signalk(t);
    if (!p && !s) continue;  // neither reference reads this field
    double tol = got.is_number() ? resolution(d, c.key) : 0.0;
    if (c.time) tol = 0.005;
    // Both references answer: compare only where they agree ("empty" included).
    if (p && s && !agree(*p, *s, tol, c.angle)) {
      ++st.disagree;
      st.disagreements.push_back(stem + ":" + std::to_string(t["line"].get<int>()) + " " + c.key + " pynmea2 " +
                                 p->dump() + " signalk " + s->dump() + " ours " + got.dump());
      continue;
    }
    const json& want = p ? *p : *s;
    if (got.is_null() && !want.is_null() && has_invalid_status(ours)) {
      ++st.invalid_skipped;  // status V: ours is null by design, pynmea2 keeps the text
      continue;
    }
    (p && s ? st.both : p ? st.py_only : st.sk_only)++;
    ++st.per_formatter[formatter];
    INFO(c.key << ": ours " << got.dump() << " reference " << want.dump() << " tol " << tol);
    if (want.is_null()) {
      CHECK(got.is_null());
      continue;
    }
    REQUIRE_FALSE(got.is_null());
    json mine = got;
    if (c.time) {
      const auto secs = seconds_of_day(got);
      REQUIRE(secs);
      mine = *secs;
    }
    if (c.datetime19) mine = got.get<std::string>().substr(0, 19);
    CHECK(agree(mine, want, tol, c.angle));
  }
}

}  // namespace

TEST_CASE("NMEA logs: our values match pynmea2 and Signal K where they agree", "[nmea][corpus]") {
  CORPUS_OR_SKIP(dir, "nmea");
  NmeaStats st;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (!name.ends_with(".truth.jsonl")) continue;
    ++files;
    const std::string stem = name.substr(0, name.find('.'));
    for (const auto& t : read_jsonl(e.path())) compare_line(stem, t, st);
  }
  std::cout << "[nmea conformance] " << files << " truth files, " << st.lines << " sentences, fields compared: " << st.both
            << " with both references agreeing, " << st.py_only << " pynmea2 only, " << st.sk_only << " Signal K only; "
            << st.disagree << " reference disagreements not compared, " << st.invalid_skipped << " status-V nulls\n";
  for (const auto& [f, n] : st.per_formatter) std::cout << "  " << f << ": " << n << "\n";
  for (const auto& s : st.disagreements) std::cout << "  disagree " << s << "\n";
  CHECK(files == 7);
  CHECK(st.both > 300);
  CHECK(st.per_formatter.size() >= 20);
}

TEST_CASE("NMEA logs: every sentence line has one outcome and no unexplained reject", "[nmea][corpus]") {
  CORPUS_OR_SKIP(dir, "nmea");
  for (const char* f : {"gpsd_saab-r4.log", "gpsd_pypilot.log", "gpsd_nmea-fuzzy-cases.log", "gpsd_bundg_zeus_9.head100.log",
                        "signalk_n2kd-183-merrimac.head80.log"}) {
    INFO(f);
    const Decoded d = decode_file(dir / f);
    CHECK(d.summary.rejected() == 0);
    std::uint64_t outcomes = 0;
    for (auto n : d.summary.outcomes) outcomes += n;
    // Lines without a sentence here are the logs' '#' comments and blank lines (skips).
    const std::uint64_t comments = d.outcome(Reject::comment) + d.outcome(Reject::empty_line);
    CHECK(d.summary.sentences + comments == d.summary.lines);
    CHECK(d.summary.decoded_sentences + outcomes == d.summary.sentences + comments);
  }
}
