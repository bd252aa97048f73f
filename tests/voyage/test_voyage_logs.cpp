// The real voyage recordings of ../shared/corpus/voyages decode with zero rejects, and the summary
// lists what each contains (sentence types, MMSIs, AIS types, time span) as its README says.
#include <algorithm>
#include <set>

#include "test_support.hpp"

using namespace voyage_test;
using voyage::Reject;

namespace {

std::uint64_t count_of(const voyage::DecodeSummary& s, const std::string& address) {
  for (const auto& [a, n] : s.sentence_types)
    if (a == address) return n;
  return 0;
}

std::set<std::string> addresses(const voyage::DecodeSummary& s) {
  std::set<std::string> out;
  for (const auto& [a, n] : s.sentence_types) out.insert(a);
  return out;
}

// Every line is one sentence here: decoded, skipped (proprietary / no decoder) or rejected.
void check_accounting(const Decoded& d) {
  std::uint64_t outcomes = 0;
  for (auto n : d.summary.outcomes) outcomes += n;
  CHECK(d.summary.sentences == d.summary.lines);
  CHECK(d.summary.sentence_lines == d.summary.lines);
  CHECK(d.summary.decoded_sentences + outcomes == d.summary.sentences);
  check_identities(d);
}

}  // namespace

TEST_CASE("Hakefjord (VDRplayer): zero rejects; sentence types, AIS, MMSIs and time span as documented", "[voyage][corpus]") {
  CORPUS_OR_SKIP(dir, "voyages");
  const Decoded d = decode_file(dir / "vdrplayer_Hakefjord.txt");
  const auto& s = d.summary;
  CHECK(s.lines == 25721);
  CHECK(s.rejected() == 0);
  // Skips are only proprietary Garmin sentences and formatters without a decoder (GSV, VLW, ...).
  CHECK(s.skipped() == d.outcome(Reject::proprietary) + d.outcome(Reject::unknown_sentence));
  check_accounting(d);

  // Counts the README gives.
  CHECK(count_of(s, "IIHDG") == 1882);
  CHECK(count_of(s, "GPRMC") == 990);
  CHECK(count_of(s, "AIVDM") == 2669);
  CHECK(count_of(s, "AIVDO") == 1309);
  for (const char* a : {"IIVHW", "IIRMC", "IIRMA", "IIVLW", "IIMTW", "IIDPT", "GPGGA", "GPGLL", "GPGSA", "GPGSV", "GPGBS",
                        "GPRMB", "GPBOD", "GPRTE", "PGRME", "PGRMZ", "PGRMM"}) {
    INFO(a);
    CHECK(count_of(s, a) > 0);
  }
  // "No RSA, no ROT, no true heading."
  for (const char* a : {"IIRSA", "IIROT", "IIHDT", "HEHDT", "HEROT"}) CHECK(count_of(s, a) == 0);

  // AIS types 1, 3, 4, 5, 8, 18, 20, 24 and no other.
  const std::set<std::size_t> documented = {1, 3, 4, 5, 8, 18, 20, 24};
  for (std::size_t t = 0; t < s.ais_types.size(); ++t) {
    INFO("type " << t);
    CHECK((s.ais_types[t] > 0) == (documented.count(t) == 1));
  }
  // Own ship: every VDO record is Class B 265599690 (types 18/24), 1309 of them.
  CHECK(s.own_ship_messages == 1309);
  std::set<std::uint32_t> vdm, vdo;
  for (const auto& r : d.records) {
    if (r["class"] != "AIS") continue;
    (r["own_ship"] == true ? vdo : vdm).insert(r["mmsi"].get<std::uint32_t>());
  }
  CHECK(vdo == std::set<std::uint32_t>{265599690});
  // The README's "41 MMSIs" counts the own ship: the VDM sentences carry 40 (checked independently
  // by reading bits 8-37 of every first fragment), the VDO one more.
  CHECK(vdm.size() == 40);
  CHECK(s.mmsis.size() == 41);
  CHECK(s.mmsis.count(265599690) == 1);
  // The closest targets the README names are in the summary.
  for (std::uint32_t m : {219010183u, 259196000u, 636015736u, 219000446u}) CHECK(s.mmsis.count(m) == 1);

  // Time span: 2015-07-20 09:22:11 to 09:44:08 UTC (from RMC; no other stamps in the file).
  CHECK(s.time_source == voyage::TimeSource::sentences);
  CHECK(s.first_time == "2015-07-20T09:22:11Z");
  CHECK(s.last_time == "2015-07-20T09:44:08Z");
  CHECK(s.first_log_time.empty());
  CHECK(s.last_log_time.empty());

  // Magnetic heading 7-34 deg, as the README says.
  double lo = 360, hi = -1;
  for (const auto& r : d.records)
    if (r["sentence"] == "HDG" && r["heading_magnetic_deg"].is_number()) {
      lo = std::min(lo, r["heading_magnetic_deg"].get<double>());
      hi = std::max(hi, r["heading_magnetic_deg"].get<double>());
    }
  CHECK(lo >= 7.0);
  CHECK(hi <= 34.5);
}

TEST_CASE("openrvdas s330 (Seapath): zero rejects; INS sentences, PSXN skipped, sentence and logger time spans", "[voyage][corpus]") {
  CORPUS_OR_SKIP(dir, "voyages");
  const Decoded d = decode_file(dir / "openrvdas_NBP1406_s330-2014-08-01.log");
  const auto& s = d.summary;
  CHECK(s.lines == 5000);
  CHECK(s.rejected() == 0);
  check_accounting(d);
  for (const char* a : {"INGGA", "INHDT", "INVTG", "INRMC", "INZDA"}) {
    INFO(a);
    CHECK(count_of(s, a) == 625);
  }
  CHECK(count_of(s, "PSXN") == 1875);
  CHECK(d.outcome(Reject::proprietary) == 1875);  // proprietary layouts: skipped, not rejected
  CHECK(addresses(s).size() == 6);
  CHECK(s.ais_messages == 0);
  CHECK(s.mmsis.empty());
  // Every record carries the logger's stamp. The span comes from one source: the sentences' own
  // UTC (RMC/ZDA: first RMC 00:00:00.16, last ZDA 00:10:24.17), not a sentence time first and a
  // logger stamp last as it once did; the logger's stamps have their own span (first line to
  // last line, the PSXN skips included).
  for (const auto& r : d.records) CHECK(r.contains("log_time"));
  CHECK(s.time_source == voyage::TimeSource::sentences);
  CHECK(s.first_time == "2014-08-01T00:00:00.16Z");
  CHECK(s.last_time == "2014-08-01T00:10:24.17Z");
  CHECK(s.first_log_time == "2014-08-01T00:00:00.285000Z");
  CHECK(s.last_log_time == "2014-08-01T00:10:24.525000Z");
  // 22.00 S 17.94 W, ~9 kn on ~216-220 deg.
  for (const auto& r : d.records)
    if (r["sentence"] == "GGA" && r["lat_deg"].is_number()) {
      CHECK(within(r["lat_deg"].get<double>(), -22.0, 0.1));
      CHECK(within(r["lon_deg"].get<double>(), -17.94, 0.1));
    }
}

TEST_CASE("openrvdas gyr1 (gyro): zero rejects; HEHDT only, 216.45-220.07 deg, 00:00:00-00:16:40", "[voyage][corpus]") {
  CORPUS_OR_SKIP(dir, "voyages");
  const Decoded d = decode_file(dir / "openrvdas_NBP1406_gyr1-2014-08-01.log");
  const auto& s = d.summary;
  CHECK(s.lines == 5000);
  CHECK(s.rejected() == 0);
  check_accounting(d);
  CHECK(addresses(s) == std::set<std::string>{"HEHDT"});
  CHECK(count_of(s, "HEHDT") == 5000);
  CHECK(s.nmea_records == 5000);
  // No time in the sentences (HDT only): the span is the logger's, and says so.
  CHECK(s.time_source == voyage::TimeSource::logger);
  CHECK(s.first_time == "2014-08-01T00:00:00.183000Z");
  CHECK(s.last_time == "2014-08-01T00:16:40.076000Z");
  CHECK(s.first_log_time == s.first_time);
  CHECK(s.last_log_time == s.last_time);
  double lo = 360, hi = -1;
  for (const auto& r : d.records) {
    REQUIRE(r["heading_true_deg"].is_number());
    lo = std::min(lo, r["heading_true_deg"].get<double>());
    hi = std::max(hi, r["heading_true_deg"].get<double>());
  }
  CHECK(within(lo, 216.45, 0.005));
  CHECK(within(hi, 220.07, 0.005));
}
