// The VDR log writer (voyage/synth/vdr_writer.hpp), checked through the decoders it inverts:
// decode(write(run)) gives the run back within each sentence's resolution (a 10 minute turning
// run across midnight, two targets, their statics), known sentences and payloads come out bit for
// bit, and with dropouts and corrupted lines the decoder rejects exactly what the writer says it
// damaged. Resolutions checked per field:
//   GGA lat / lon 1e-6 minute; HDT 0.01 deg; ROT 0.1 deg/min; RSA 0.1 deg; VBW 0.01 kn;
//   VTG COG 0.1 deg, SOG 0.01 kn; ZDA / GGA times exact (whole seconds written as .00);
//   AIS lat / lon 1/600000 deg, SOG 0.1 kn, COG 0.1 deg, heading 1 deg, time the whole second;
//   type 5 name, call sign, ship type and dimensions exact.
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>

#include "test_support.hpp"
#include "voyage/ais_bits.hpp"
#include "voyage/ais_message.hpp"
#include "voyage/analysis/observations.hpp"
#include "voyage/synth/vdr_writer.hpp"

using namespace voyage_test;
namespace va = voyage::analysis;
namespace vs = voyage::synth;

namespace {

constexpr double kKnot = 1852.0 / 3600.0;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMetresPerDeg = 6371008.8 * std::numbers::pi / 180.0;  // as the writer's noise
constexpr std::uint32_t kOwnMmsi = 265599690;

// |a - b| <= tol with slack for the binary representation only (relative 1e-9 of tol, not of the
// value: test_support's within() would allow 6e-8 deg on a latitude of 57 deg, more than GGA's
// resolution).
bool close(double a, double b, double tol) { return std::fabs(a - b) <= tol * (1.0 + 1e-9) + 1e-12; }

// a - b in degrees, wrapped to (-180, 180].
double angle_diff_deg(double a_rad, double b_rad) {
  double d = std::fmod((a_rad - b_rad) / kDeg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

double utc(const char* iso) {
  const auto t = va::parse_iso_utc(iso);
  REQUIRE(t.has_value());
  return *t;
}

struct SimRun {
  std::vector<vs::OwnSample> own;
  std::vector<vs::TargetSample> targets;  // in time order
  std::vector<vs::TargetStatic> statics;
};

// Dead reckoning on the sphere, as the writer's noise model (small steps: exact enough).
void advance(double& lat, double& lon, double speed, double course_rad, double dt) {
  lat += speed * std::cos(course_rad) * dt / kMetresPerDeg;
  lon += speed * std::sin(course_rad) * dt / (kMetresPerDeg * std::cos(lat * kDeg));
}

// 600 s at 1 Hz from t0: rudder 0, +20 deg, -15 deg, 0 in steps drives a first-order (Nomoto)
// yaw rate, so heading, ROT and rudder all vary and the heading crosses north; a small drift angle
// separates COG from heading. Two targets report every 10 s at fractional times (0.3 s and 5.7 s
// into their 10 s), the first without a heading in every seventh report.
SimRun make_run(double lat0, double lon0, double t0) {
  SimRun run;
  double lat = lat0, lon = lon0, psi = 350.0 * kDeg, r = 0.0;
  const double K = 0.06, T = 25.0, U = 6.0;
  for (int k = 0; k < 600; ++k) {
    const double rudder = (k < 60 ? 0.0 : k < 240 ? 20.0 : k < 420 ? -15.0 : 0.0) * kDeg;
    const double cog = psi + 0.03 * std::sin(k / 40.0);
    vs::OwnSample s;
    s.t_utc_s = t0 + k;
    s.lat_deg = lat;
    s.lon_deg = lon;
    s.sog_mps = U * 1.02;
    s.cog_rad = cog;
    s.heading_rad = psi;
    s.rot_radps = r;
    s.rudder_rad = rudder;
    s.stw_mps = U;
    run.own.push_back(s);
    advance(lat, lon, s.sog_mps, cog, 1.0);
    psi += r;
    r += (K * rudder - r) / T;
  }
  struct Target {
    std::uint32_t mmsi;
    double lat, lon, speed, course, offset, rot;
  };
  Target a{265000001, lat0 + 0.01, lon0 + 0.01, 5.0, 200.0 * kDeg, 0.3, vs::kNaN};
  Target b{265000002, lat0 - 0.01, lon0 - 0.02, 7.0, 90.0 * kDeg, 5.7, -0.002};
  for (int k = 0; k < 60; ++k) {
    for (Target* tg : {&a, &b}) {
      vs::TargetSample s;
      s.t_utc_s = t0 + 10.0 * k + tg->offset;
      s.mmsi = tg->mmsi;
      s.lat_deg = tg->lat;
      s.lon_deg = tg->lon;
      s.sog_mps = tg->speed;
      s.cog_rad = tg->course;
      s.heading_rad = tg->mmsi == a.mmsi && k % 7 == 3 ? vs::kNaN : tg->course + 2.0 * kDeg;
      s.rot_radps = tg->rot;
      run.targets.push_back(s);
      if (!std::isnan(tg->rot)) tg->course += tg->rot * 10.0;
      advance(tg->lat, tg->lon, tg->speed, tg->course, 10.0);
    }
  }
  run.statics.push_back({265000001, "NORDIC STAR", "OUAB2", 70, 120, 30, 10, 12});
  run.statics.push_back({265000002, "TUG 7", "SGXY", 52, 20, 8, 4, 5});
  return run;
}

vs::SynthOptions base_options() {
  vs::SynthOptions o;
  o.own_mmsi = kOwnMmsi;
  return o;
}

std::string write(const SimRun& run, const vs::SynthOptions& o, vs::SynthSummary* summary = nullptr) {
  std::string log;
  const vs::SynthSummary s = vs::write_vdr_log(run.own, run.targets, run.statics, o, log);
  if (summary) *summary = s;
  return log;
}

// Split on '\n', the CR kept (the decoder takes lines with it, as read from a file).
std::vector<std::string> split_lines(const std::string& log) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = log.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(log.substr(start, nl - start));
  if (start < log.size()) lines.push_back(log.substr(start));
  return lines;
}

struct Collected {
  va::Observations obs;
  voyage::DecodeSummary summary;
};

Collected collect(const std::string& log) {
  va::ObservationCollector collector;
  voyage::VoyageDecoder decoder(collector);
  for (const auto& l : split_lines(log)) decoder.feed(l);
  decoder.finish();
  return {collector.take(), decoder.summary()};
}

std::uint64_t outcome(const voyage::DecodeSummary& s, voyage::Reject r) {
  return s.outcomes[static_cast<std::size_t>(r)];
}

std::uint64_t warnings_total(const voyage::DecodeSummary& s) {
  std::uint64_t n = 0;
  for (auto w : s.warnings) n += w;
  return n;
}

// The checksum after '*' is the XOR of what lies between the start character and '*'.
bool checksum_holds(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  const std::size_t star = line.rfind('*');
  if (star == std::string_view::npos || star + 3 != line.size()) return false;
  return vs::nmea_checksum_sentence(line.substr(0, star)) == line;
}

// The own sample at time t (1 Hz from t0), or null.
const vs::OwnSample* own_at(const SimRun& run, double t) {
  const double k = t - run.own.front().t_utc_s;
  if (k != std::floor(k) || k < 0 || k >= static_cast<double>(run.own.size())) return nullptr;
  return &run.own[static_cast<std::size_t>(k)];
}

constexpr double kGgaTol = 0.5e-6 / 60.0;  // half of 1e-6 minute, in degrees
constexpr double kAisPosTol = 0.5 / 600000.0;

void check_round_trip(const SimRun& run) {
  vs::SynthSummary written;
  const std::string log = write(run, base_options(), &written);
  const auto lines = split_lines(log);

  // Every line a sentence of at most 82 characters with its CR LF, and nothing else in the log.
  REQUIRE(lines.size() == written.lines);
  CHECK(written.nmea_sentences + written.ais_sentences == written.lines);
  CHECK(written.dropped == 0);
  CHECK(written.corrupted == 0);
  std::size_t longest = 0;
  for (const auto& l : lines) {
    INFO(l);
    REQUIRE(!l.empty());
    CHECK(l.back() == '\r');
    CHECK(checksum_holds(l));
    longest = std::max(longest, l.size() + 1);  // + LF
  }
  CHECK(longest <= 82);
  CHECK(longest >= 70);  // the type 5 first fragments fill their sentence

  const Collected c = collect(log);
  const auto& s = c.summary;
  CHECK(s.sentences == written.lines);
  CHECK(s.rejected() == 0);
  CHECK(s.skipped() == 0);
  CHECK(warnings_total(s) == 0);  // no too_long, no missing checksum
  CHECK(s.time_source == voyage::TimeSource::sentences);
  CHECK(s.own_ship_messages == 60);
  CHECK(s.ais_types[1] == 60 + run.targets.size());
  CHECK(s.ais_types[5] == 4);  // two statics, every 360 s, staggered by 180 s, over 600 s

  const va::Observations& o = c.obs;
  CHECK(o.counts.no_time == 0);
  CHECK(o.counts.no_position == 0);
  CHECK(o.counts.time_backwards == 0);
  REQUIRE(o.counts.unused.size() == 1);
  CHECK(o.counts.unused.at("VTG") == run.own.size());  // VTG has no observation; checked below

  // Own ship: every sample back at its time, each field within its resolution.
  REQUIRE(o.fixes.size() == run.own.size());
  REQUIRE(o.headings.size() == run.own.size());
  REQUIRE(o.rates.size() == run.own.size());
  REQUIRE(o.rudders.size() == run.own.size());
  REQUIRE(o.speeds.size() == run.own.size());
  double lat_err = 0, lon_err = 0, hdg_err = 0, rot_err = 0, rud_err = 0, stw_err = 0;
  bool times_exact = true;
  for (std::size_t i = 0; i < run.own.size(); ++i) {
    const vs::OwnSample& w = run.own[i];
    times_exact = times_exact && o.fixes[i].t == w.t_utc_s && o.headings[i].t == w.t_utc_s &&
                  o.rates[i].t == w.t_utc_s && o.rudders[i].t == w.t_utc_s && o.speeds[i].t == w.t_utc_s;
    lat_err = std::max(lat_err, std::fabs(o.fixes[i].lat_deg - w.lat_deg));
    lon_err = std::max(lon_err, std::fabs(o.fixes[i].lon_deg - w.lon_deg));
    hdg_err = std::max(hdg_err, std::fabs(angle_diff_deg(o.headings[i].heading_rad, w.heading_rad)));
    rot_err = std::max(rot_err, std::fabs(o.rates[i].rot_radps - w.rot_radps) / kDeg * 60.0);
    rud_err = std::max(rud_err, std::fabs(o.rudders[i].rudder_rad - w.rudder_rad) / kDeg);
    stw_err = std::max(stw_err, std::fabs(o.speeds[i].stw_mps - w.stw_mps) / kKnot);
    CHECK(o.fixes[i].source == "GPGGA");
  }
  CHECK(times_exact);
  CHECK(close(lat_err, 0.0, kGgaTol));
  CHECK(close(lon_err, 0.0, kGgaTol));
  CHECK(close(hdg_err, 0.0, 0.005));
  CHECK(close(rot_err, 0.0, 0.05));
  CHECK(close(rud_err, 0.0, 0.05));
  CHECK(close(stw_err, 0.0, 0.005));

  // AIS: the targets in time order, then the VDO every 10 s from the first sample.
  std::vector<va::AisPosition> targets, vdo;
  for (const auto& p : o.ais) (p.own_ship ? vdo : targets).push_back(p);
  REQUIRE(targets.size() == run.targets.size());
  double a_lat = 0, a_lon = 0, a_sog = 0, a_cog = 0, a_hdg = 0;
  bool a_times = true, a_mmsi = true, a_missing_heading = true;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const vs::TargetSample& w = run.targets[i];
    const va::AisPosition& p = targets[i];
    a_times = a_times && p.t == std::floor(w.t_utc_s);
    a_mmsi = a_mmsi && p.mmsi == w.mmsi && p.type == 1;
    a_lat = std::max(a_lat, std::fabs(p.lat_deg - w.lat_deg));
    a_lon = std::max(a_lon, std::fabs(p.lon_deg - w.lon_deg));
    a_sog = std::max(a_sog, std::fabs(p.sog_mps - w.sog_mps) / kKnot);
    a_cog = std::max(a_cog, std::fabs(angle_diff_deg(p.cog_rad, w.cog_rad)));
    if (std::isnan(w.heading_rad)) a_missing_heading = a_missing_heading && std::isnan(p.heading_rad);
    else a_hdg = std::max(a_hdg, std::fabs(angle_diff_deg(p.heading_rad, w.heading_rad)));
  }
  CHECK(a_times);
  CHECK(a_mmsi);
  CHECK(a_missing_heading);
  CHECK(close(a_lat, 0.0, kAisPosTol));
  CHECK(close(a_lon, 0.0, kAisPosTol));
  CHECK(close(a_sog, 0.0, 0.05));
  CHECK(close(a_cog, 0.0, 0.05));
  CHECK(close(a_hdg, 0.0, 0.5));

  REQUIRE(vdo.size() == 60);
  CHECK(o.vdo_mmsi == kOwnMmsi);
  double v_lat = 0, v_lon = 0, v_hdg = 0;
  bool v_times = true;
  for (std::size_t i = 0; i < vdo.size(); ++i) {
    const vs::OwnSample& w = run.own[10 * i];
    v_times = v_times && vdo[i].t == w.t_utc_s && vdo[i].mmsi == kOwnMmsi;
    v_lat = std::max(v_lat, std::fabs(vdo[i].lat_deg - w.lat_deg));
    v_lon = std::max(v_lon, std::fabs(vdo[i].lon_deg - w.lon_deg));
    v_hdg = std::max(v_hdg, std::fabs(angle_diff_deg(vdo[i].heading_rad, w.heading_rad)));
  }
  CHECK(v_times);
  CHECK(close(v_lat, 0.0, kAisPosTol));
  CHECK(close(v_lon, 0.0, kAisPosTol));
  CHECK(close(v_hdg, 0.0, 0.5));

  // Statics: name, type and dimensions exact.
  REQUIRE(o.statics.size() == run.statics.size());
  for (const auto& st : run.statics) {
    INFO(st.mmsi);
    REQUIRE(o.statics.count(st.mmsi) == 1);
    const va::AisStatic& got = o.statics.at(st.mmsi);
    CHECK(got.name == st.name);
    CHECK(got.ship_type == st.ship_type);
    CHECK(got.length_m == st.to_bow + st.to_stern);
    CHECK(got.beam_m == st.to_port + st.to_starboard);
  }
}

}  // namespace

TEST_CASE("vdr writer: checksums of known sentences; six-bit armouring both ways", "[voyage][synth]") {
  // The classic examples (NMEA 0183 GGA of the gpsd and Wikipedia pages; the AIVDM page's type 1).
  CHECK(vs::nmea_checksum_sentence("$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,") ==
        "$GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,*47");
  CHECK(vs::nmea_checksum_sentence("!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0") ==
        "!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C");

  SECTION("the 64 values map to '0'..'W' and '`'..'w', and dearmour() inverts them") {
    std::vector<bool> bits;
    for (unsigned v = 0; v < 64; ++v)
      for (int i = 5; i >= 0; --i) bits.push_back(((v >> i) & 1u) != 0);
    int fill = -1;
    const std::string a = vs::armour(bits, fill);
    CHECK(a == "0123456789:;<=>?@ABCDEFGHIJKLMNOPQRSTUVW`abcdefghijklmnopqrstuvw");
    CHECK(fill == 0);
    for (unsigned v = 0; v < 64; ++v) CHECK(voyage::dearmour(a[v]) == static_cast<int>(v));
  }
  SECTION("a length that is not a multiple of six is padded with zero bits, counted as fill bits") {
    int fill = -1;
    CHECK(vs::armour({true, false, true, false, true, false, true, false}, fill) == "bP");  // 101010 10(0000)
    CHECK(fill == 4);
    CHECK(vs::armour({}, fill).empty());
    CHECK(fill == 0);
  }
  SECTION("armour then the decoder's de-armouring gives the bits back, for every length 1..60") {
    std::uint64_t x = 0x9E3779B97F4A7C15ull;
    for (std::size_t n = 1; n <= 60; ++n) {
      std::vector<bool> bits;
      for (std::size_t i = 0; i < n; ++i) bits.push_back(((x >> (i % 64)) & 1u) != 0);
      x = x * 6364136223846793005ull + 1442695040888963407ull;
      int fill = 0;
      voyage::AisBits back;
      REQUIRE(back.append(vs::armour(bits, fill)) == voyage::Reject::none);
      back.drop_fill(static_cast<unsigned>(fill));
      INFO("n = " << n);
      REQUIRE(back.size() == n);
      bool same = true;
      for (std::size_t i = 0; i < n; ++i) same = same && back.flag(i) == bits[i];
      CHECK(same);
    }
  }
}

TEST_CASE("vdr writer: the classic type 1 report is written back bit for bit", "[voyage][synth][ais]") {
  const std::string payload = "15M67FC000G?ufbE`FepT@3n00Sa";
  voyage::AisBits bits;
  REQUIRE(bits.append(payload) == voyage::Reject::none);
  const auto r = voyage::position_report(bits);
  REQUIRE(r.has_value());
  REQUIRE(r->mmsi == 366053209u);
  // Every field from the decoded message, in the writer's units.
  vs::ClassAReport w;
  w.type = r->type;
  w.mmsi = r->mmsi;
  w.nav_status = *r->nav_status;
  w.rot_raw = *r->turn_raw;
  w.sog_kn = r->sog_kn.value_or(vs::kNaN);
  w.accuracy = r->accuracy;
  w.lon_deg = *r->lon_deg;
  w.lat_deg = *r->lat_deg;
  w.cog_deg = r->cog_deg.value_or(vs::kNaN);
  w.heading_deg = r->heading_deg ? *r->heading_deg : vs::kNaN;
  w.second = r->second_raw;
  w.maneuver = r->maneuver;
  w.raim = r->raim;
  w.radio = *r->radio;
  const std::vector<bool> encoded = vs::encode_class_a(w);
  CHECK(encoded.size() == 168);
  int fill = -1;
  CHECK(vs::armour(encoded, fill) == payload);
  CHECK(fill == 0);
  CHECK(vs::ais_sentences("AI", "VDM", encoded, "B", 0) ==
        std::vector<std::string>{"!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C"});

  SECTION("sentinels: NaN fields are written as not available and decode as null") {
    vs::ClassAReport na;
    na.mmsi = 1;
    const auto d = decode_line(vs::ais_sentences("AI", "VDM", vs::encode_class_a(na), "A", 0).front());
    REQUIRE(d.records.size() == 1);
    const json& m = d.records[0];
    CHECK(m["turn_raw"] == -128);
    for (const char* k : {"turn", "speed", "lon", "lat", "course", "heading", "second"}) {
      INFO(k);
      CHECK(m[k].is_null());
    }
  }
}

TEST_CASE("vdr writer: ROT_AIS is 4.733 sqrt(rate), signed, capped at 126, -128 when unknown", "[voyage][synth][ais]") {
  CHECK(vs::rot_ais(0.0) == 0);
  CHECK(vs::rot_ais(vs::kNaN) == -128);
  CHECK(vs::rot_ais(1000.0) == 126);
  CHECK(vs::rot_ais(-1000.0) == -126);
  // The decoder's turn (sign * (raw / 4.733)^2) brackets the rate within half a step either side.
  for (double rate : {0.3, 1.0, -2.5, 10.0, -37.0, 120.0, 700.0}) {
    const int raw = vs::rot_ais(rate);
    INFO("rate " << rate << " deg/min, raw " << raw);
    CHECK((raw > 0) == (rate > 0));
    const double lo = (std::abs(raw) - 0.5) / 4.733, hi = (std::abs(raw) + 0.5) / 4.733;
    CHECK(std::fabs(rate) >= lo * lo);
    CHECK(std::fabs(rate) <= hi * hi);
  }
}

TEST_CASE("vdr writer: a type 5 report spans two fragments with the right counts and fill bits", "[voyage][synth][ais]") {
  const vs::TargetStatic st{244123456, "Stena Danica and a long tail", "pdbq", 60, 160, 25, 14, 14};
  const std::vector<bool> bits = vs::encode_static_voyage(st);
  CHECK(bits.size() == 424);
  const auto sentences = vs::ais_sentences("AI", "VDM", bits, "A", 7);
  REQUIRE(sentences.size() == 2);
  CHECK(sentences[0].rfind("!AIVDM,2,1,7,A,", 0) == 0);
  CHECK(sentences[1].rfind("!AIVDM,2,2,7,A,", 0) == 0);
  // 424 bits are 71 characters (2 fill bits): 60 in the first sentence, 11 in the second.
  CHECK(sentences[0].size() == 80);
  CHECK(sentences[0].substr(75, 2) == ",0");
  CHECK(sentences[1].size() == 15 + 11 + 5);
  CHECK(sentences[1].substr(26, 2) == ",2");

  const auto d = decode_lines({sentences[0], sentences[1]});
  CHECK(d.summary.rejected() == 0);
  REQUIRE(d.records.size() == 1);
  const json& m = d.records[0];
  CHECK(m["type"] == 5);
  CHECK(m["mmsi"] == 244123456);
  CHECK(m["shipname"] == "STENA DANICA AND A L");  // upper-cased, cut at 20
  CHECK(m["callsign"] == "PDBQ");
  CHECK(m["shiptype"] == 60);
  CHECK(m["to_bow"] == 160);
  CHECK(m["to_stern"] == 25);
  CHECK(m["to_port"] == 14);
  CHECK(m["to_starboard"] == 14);
  CHECK(m["eta"] == "00-00T24:60Z");
  CHECK(m["destination"] == "");

  CHECK_THROWS_AS(vs::ais_sentences("AI", "VDM", bits, "A", 10), std::invalid_argument);
  CHECK_THROWS_AS(vs::ais_sentences("AI", "VDM", std::vector<bool>(9 * 60 * 6 + 1), "A", 0), std::invalid_argument);
}

TEST_CASE("vdr writer: decode(write(run)) gives the run back within the sentences' resolution", "[voyage][synth]") {
  SECTION("north-east, across midnight (ZDA dates, GGA time of day rolling over)") {
    check_round_trip(make_run(57.70, 11.90, utc("2015-07-20T23:55:00Z")));
  }
  SECTION("south-west (S and W hemispheres), across a year's end") {
    check_round_trip(make_run(-33.02, -71.63, utc("2019-12-31T23:58:30Z")));
  }
}

TEST_CASE("vdr writer: VTG, the VDO's rate of turn, call signs, missing fields and the type 5 sequence", "[voyage][synth]") {
  SimRun run = make_run(57.70, 11.90, utc("2015-07-20T10:00:00Z"));
  for (std::size_t i = 1; i < run.own.size(); i += 2) run.own[i].rudder_rad = vs::kNaN;  // no RSA for odd samples
  const std::string log = write(run, base_options());
  const auto d = decode_lines(split_lines(log));
  REQUIRE(d.summary.rejected() == 0);

  std::vector<json> vtg, vdo, type5;
  std::size_t rsa = 0;
  for (const auto& r : d.records) {
    if (r["sentence"] == "VTG") vtg.push_back(r);
    if (r["sentence"] == "RSA") ++rsa;
    if (r["sentence"] == "VDO") vdo.push_back(r);
    if (r["class"] == "AIS" && r["type"] == 5) type5.push_back(r);
  }
  CHECK(rsa == run.own.size() / 2);

  REQUIRE(vtg.size() == run.own.size());
  double cog_err = 0, sog_err = 0, kmh_err = 0;
  for (std::size_t i = 0; i < vtg.size(); ++i) {
    const double cog = vtg[i]["cog_true_deg"].get<double>() * kDeg;
    cog_err = std::max(cog_err, std::fabs(angle_diff_deg(cog, run.own[i].cog_rad)));
    sog_err = std::max(sog_err, std::fabs(vtg[i]["sog_kn"].get<double>() - run.own[i].sog_mps / kKnot));
    kmh_err = std::max(kmh_err, std::fabs(vtg[i]["sog_kmh"].get<double>() - run.own[i].sog_mps * 3.6));
  }
  CHECK(close(cog_err, 0.0, 0.05));
  CHECK(close(sog_err, 0.0, 0.005));
  CHECK(close(kmh_err, 0.0, 0.005));

  // The VDO's ROT_AIS brackets the own ship's rate (see the ROT_AIS test), and it is turning.
  REQUIRE(vdo.size() == 60);
  bool bracketed = true;
  int turning = 0;
  for (std::size_t i = 0; i < vdo.size(); ++i) {
    const double rate = run.own[10 * i].rot_radps / kDeg * 60.0;
    const int raw = vdo[i]["turn_raw"].get<int>();
    const double lo = (std::abs(raw) - 0.5) / 4.733, hi = (std::abs(raw) + 0.5) / 4.733;
    bracketed = bracketed && std::fabs(rate) <= hi * hi &&
                (raw == 0 || (std::fabs(rate) >= lo * lo && (raw > 0) == (rate > 0)));
    turning += raw != 0;
  }
  CHECK(bracketed);
  CHECK(turning > 30);

  // Two statics every 360 s over 600 s, staggered: 0 s, 180 s, 360 s, 540 s; sequence ids 0-3,
  // channels alternating with the other AIS messages, the two fragments of each together.
  REQUIRE(type5.size() == 4);
  std::map<std::uint32_t, std::string> callsigns;
  for (const auto& st : run.statics) callsigns[st.mmsi] = st.callsign;
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(type5[i]["mmsi"] == run.statics[i % 2].mmsi);
    CHECK(type5[i]["callsign"] == callsigns[type5[i]["mmsi"].get<std::uint32_t>()]);
    const auto& l = type5[i]["lines"];
    REQUIRE(l.size() == 2);
    CHECK(l[1].get<std::uint64_t>() == l[0].get<std::uint64_t>() + 1);
  }
  std::vector<std::string> first_fragments;
  for (const auto& l : split_lines(log))
    if (l.rfind("!AIVDM,2,1,", 0) == 0) first_fragments.push_back(l.substr(11, 1));
  CHECK(first_fragments == std::vector<std::string>{"0", "1", "2", "3"});
}

TEST_CASE("vdr writer: the decoder rejects exactly the corrupted lines and the fragments they orphan", "[voyage][synth][faults]") {
  const SimRun run = make_run(57.70, 11.90, utc("2015-07-20T23:55:00Z"));
  vs::SynthOptions o = base_options();
  o.static_interval_s = 20.0;  // 60 type 5 messages, so that some lose a fragment
  o.seed = 42;
  const std::string clean = write(run, o);
  o.dropout_probability = 0.08;
  o.corrupt_probability = 0.05;
  vs::SynthSummary w;
  const std::string faulty = write(run, o, &w);

  CHECK(w.dropped > 100);
  CHECK(w.corrupted > 100);
  CHECK(w.orphaned > 0);
  const Collected c = collect(faulty);
  const auto& s = c.summary;
  CHECK(s.sentences == w.lines);
  CHECK(s.rejected() == w.corrupted + w.orphaned);
  CHECK(outcome(s, voyage::Reject::bad_checksum) == w.corrupted);
  CHECK(outcome(s, voyage::Reject::orphan_fragment) + outcome(s, voyage::Reject::incomplete_message) == w.orphaned);

  // The faults take lines away or damage them, nothing else: the lines whose checksum holds are
  // the clean log's in order (the noise does not move when faults are switched on), and the
  // lines missing are the dropped and the corrupted ones.
  const auto clean_lines = split_lines(clean);
  std::size_t j = 0, intact = 0, bad = 0;
  bool subsequence = true;
  for (const auto& l : split_lines(faulty)) {
    if (!checksum_holds(l)) {
      ++bad;
      continue;
    }
    ++intact;
    while (j < clean_lines.size() && clean_lines[j] != l) ++j;
    if (j == clean_lines.size()) subsequence = false;
    else ++j;
  }
  CHECK(subsequence);
  CHECK(bad == w.corrupted);
  CHECK(intact + w.dropped + w.corrupted == clean_lines.size());

  // What survives still decodes to the run: every fix at a sample's time and position.
  CHECK(c.obs.fixes.size() > 400);
  bool fixes_match = true;
  for (const auto& f : c.obs.fixes) {
    const vs::OwnSample* sample = own_at(run, f.t);
    fixes_match = fixes_match && sample && close(f.lat_deg, sample->lat_deg, kGgaTol) &&
                  close(f.lon_deg, sample->lon_deg, kGgaTol);
  }
  CHECK(fixes_match);
}

TEST_CASE("vdr writer: GGA position and HDT heading noise have the standard deviations asked for", "[voyage][synth][noise]") {
  const SimRun run = make_run(57.70, 11.90, utc("2015-07-20T12:00:00Z"));
  vs::SynthOptions o = base_options();
  o.position_noise_m = 5.0;
  o.heading_noise_deg = 0.5;
  const Collected c = collect(write(run, o));
  REQUIRE(c.obs.fixes.size() == run.own.size());
  REQUIRE(c.obs.headings.size() == run.own.size());
  double sn = 0, se = 0, mn = 0, me = 0, sh = 0;
  for (std::size_t i = 0; i < run.own.size(); ++i) {
    const double north = (c.obs.fixes[i].lat_deg - run.own[i].lat_deg) * kMetresPerDeg;
    const double east =
        (c.obs.fixes[i].lon_deg - run.own[i].lon_deg) * kMetresPerDeg * std::cos(run.own[i].lat_deg * kDeg);
    sn += north * north;
    se += east * east;
    mn += north;
    me += east;
    const double h = angle_diff_deg(c.obs.headings[i].heading_rad, run.own[i].heading_rad);
    sh += h * h;
  }
  const double n = static_cast<double>(run.own.size());
  // 600 samples: the RMS is within 3.5 standard errors (sigma / sqrt(2n)) of sigma, the mean
  // within 3.5 sigma / sqrt(n).
  CHECK(std::sqrt(sn / n) == Approx(5.0).margin(0.5));
  CHECK(std::sqrt(se / n) == Approx(5.0).margin(0.5));
  CHECK(std::fabs(mn / n) < 0.75);
  CHECK(std::fabs(me / n) < 0.75);
  CHECK(std::sqrt(sh / n) == Approx(0.5).margin(0.05));

  // The AIS reports are sent as given: the VDO still carries the true position.
  double v_err = 0;
  std::size_t k = 0;
  for (const auto& p : c.obs.ais)
    if (p.own_ship) v_err = std::max(v_err, std::fabs(p.lat_deg - run.own[10 * k++].lat_deg));
  CHECK(k == 60);
  CHECK(close(v_err, 0.0, kAisPosTol));
}

TEST_CASE("vdr writer: the same seed gives the same log byte for byte, another seed another log", "[voyage][synth]") {
  const SimRun run = make_run(57.70, 11.90, utc("2015-07-20T12:00:00Z"));
  vs::SynthOptions o = base_options();
  CHECK(write(run, o) == write(run, [&] { auto p = o; p.seed = 99; return p; }()));  // nothing random asked for
  o.position_noise_m = 3.0;
  o.heading_noise_deg = 0.2;
  o.dropout_probability = 0.01;
  o.corrupt_probability = 0.01;
  o.seed = 7;
  const std::string a = write(run, o);
  CHECK(a == write(run, o));
  o.seed = 8;
  const std::string b = write(run, o);
  CHECK(a != b);
}

TEST_CASE("vdr writer: a short run still names every target; bad options are refused", "[voyage][synth]") {
  SimRun run = make_run(57.70, 11.90, utc("2015-07-20T12:00:00Z"));
  run.own.resize(30);
  run.targets.resize(4);
  const Collected c = collect(write(run, base_options()));
  CHECK(c.summary.ais_types[5] == 2);
  CHECK(c.obs.statics.size() == 2);

  vs::SynthOptions o = base_options();
  o.heading_talker = "H";
  std::string log;
  CHECK_THROWS_AS(vs::write_vdr_log(run.own, run.targets, run.statics, o, log), std::invalid_argument);
  o = base_options();
  o.dropout_probability = 1.5;
  CHECK_THROWS_AS(vs::write_vdr_log(run.own, run.targets, run.statics, o, log), std::invalid_argument);
  o = base_options();
  o.position_noise_m = -1.0;
  CHECK_THROWS_AS(vs::write_vdr_log(run.own, run.targets, run.statics, o, log), std::invalid_argument);
  CHECK(log.empty());
}
