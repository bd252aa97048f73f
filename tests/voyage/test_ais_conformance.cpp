// AIS conformance against ../shared/corpus/ais (see its README): every field on which gpsd 3.22 and
// libais 0.17 agree ("consensus") matches ours within the field's resolution, sentinels are null,
// the documented disagreements follow the README's right answer, and every hand-made malformed
// case (malformed.expect.jsonl) gets its expected outcome, alone and as one stream.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>

#include "voyage/ais_bits.hpp"
#include "test_support.hpp"

using namespace voyage_test;
using voyage::Reject;

namespace {

// Resolution of a position field: 1/10000 min for most types, 1/10 min for types 17 and 27.
double position_resolution(int type) { return type == 17 || type == 27 ? 1.0 / 600.0 : 1.0 / 600000.0; }

// The consensus keeps "not available" values as numbers; ours must be null for them.
bool is_sentinel(const std::string& key, int type, const json& v) {
  if (!v.is_number()) return false;
  const double x = v.get<double>();
  if (key == "lat") return x == 91.0;
  if (key == "lon") return x == 181.0;
  if (key == "heading") return x == 511.0;
  if (key == "second") return x >= 60.0 && x <= 63.0;
  if (key == "course") return type == 27 ? x == 511.0 : x == 360.0;
  if (key == "speed") {
    if (type == 27) return x == 63.0;
    if (type == 9) return x == 1023.0;  // whole knots, raw 1023 = n/a
    return x == 102.3;                  // types 1-3 (gpsd "nan" is already null), 18, 19
  }
  if (key == "alt") return x == 4095.0;  // type 9 altitude
  return false;
}

// Numeric tolerance of a consensus field; < 0 means "compare exactly".
double tolerance(const std::string& key, int type) {
  if (key == "lat" || key == "lon") return position_resolution(type);
  if (key == "speed" || key == "course" || key == "draught") return 0.1;
  return -1.0;
}

struct Stats {
  std::size_t cases = 0, fields = 0, sentinels = 0, turns = 0, texts = 0, disagreements = 0;
};

// Compares one consensus field with ours; returns an empty string or what is wrong.
std::string compare_field(const std::string& key, const json& want, const json& ours, int type, Stats& st) {
  const std::string our_key = key == "rot_deg_per_min" ? "turn" : key;
  if (!ours.contains(our_key)) return "missing field " + our_key;
  const json& got = ours[our_key];
  ++st.fields;
  if (is_sentinel(key, type, want)) {
    ++st.sentinels;
    return got.is_null() ? "" : key + ": sentinel " + want.dump() + " must be null, got " + got.dump();
  }
  if (key == "rot_deg_per_min") {
    ++st.turns;
    if (want.is_null() || want.is_string()) return got == want ? "" : "turn " + got.dump() + " != " + want.dump();
    if (!got.is_number() || !within(got.get<double>(), want.get<double>(), 0.01))
      return "turn " + got.dump() + " != " + want.dump();
    return "";
  }
  if (want.is_string()) ++st.texts;
  const double tol = tolerance(key, type);
  if (tol >= 0 && want.is_number()) {
    if (!got.is_number() || !within(got.get<double>(), want.get<double>(), tol))
      return key + ": " + got.dump() + " != " + want.dump();
    return "";
  }
  // Booleans and codes: gpsd and libais print dte as 0/1, we as the same integer.
  if (want.is_boolean() && got.is_boolean()) return got == want ? "" : key + ": " + got.dump() + " != " + want.dump();
  if (want.is_number() && got.is_number())
    return got.get<double>() == want.get<double>() ? "" : key + ": " + got.dump() + " != " + want.dump();
  return got == want ? "" : key + ": " + got.dump() + " != " + want.dump();
}

// The README's rule for the disagreements in these files: six-bit text follows ITU-R M.1371 as
// gpsd does ('_' and "'", '@' padding removed), so the gpsd value is the right one.
std::string compare_disagreement(const json& d, const json& ours, Stats& st) {
  const std::string key = d["field"];
  if (key != "shipname" && key != "callsign" && key != "destination") return "";  // none other occur
  ++st.disagreements;
  if (!ours.contains(key) || ours[key] != d["gpsd"]) return key + ": " + ours.value(key, json()).dump() + " != gpsd " + d["gpsd"].dump();
  return "";
}

std::vector<std::string> sentences_of(const json& truth) { return truth["sentences"].get<std::vector<std::string>>(); }

std::vector<json> ais_records(const Decoded& d) {
  std::vector<json> out;
  for (const auto& r : d.records)
    if (r["class"] == "AIS") out.push_back(r);
  return out;
}

// One case of a truth file, decoded alone as the truth was made.
void check_case(const std::string& file, const json& truth, Stats& st) {
  const Decoded d = decode_lines(sentences_of(truth));
  const auto recs = ais_records(d);
  INFO(file << " case " << truth["case"] << ": " << truth["sentences"].dump());
  REQUIRE(recs.size() == 1);
  const json& ours = recs[0];
  const json& want = truth["consensus"];
  const int type = want["type"];
  ++st.cases;
  std::vector<std::string> problems;
  for (const auto& [key, value] : want.items())
    if (auto p = compare_field(key, value, ours, type, st); !p.empty()) problems.push_back(p);
  if (truth.contains("disagree"))
    for (const auto& dis : truth["disagree"])
      if (auto p = compare_disagreement(dis, ours, st); !p.empty()) problems.push_back(p);
  INFO("ours: " << ours.dump());
  for (const auto& p : problems) FAIL_CHECK(p);
}

std::vector<std::filesystem::path> truth_files(const std::filesystem::path& dir) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.size() > 12 && name.ends_with(".truth.jsonl")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

json find_case(const std::vector<json>& truth, int case_no) {
  for (const auto& t : truth)
    if (t["case"] == case_no) return t;
  FAIL("no case " << case_no);
  return {};
}

// The one AIS record of a single line.
json decode_one(const std::string& line, voyage::DecoderOptions o = {}) {
  const auto recs = ais_records(decode_line(line, o));
  REQUIRE(recs.size() == 1);
  return recs[0];
}

}  // namespace

TEST_CASE("AIS truth files: every consensus field matches within resolution, sentinels null", "[ais][corpus]") {
  CORPUS_OR_SKIP(dir, "ais");
  Stats st;
  const auto files = truth_files(dir);
  REQUIRE(files.size() >= 10);
  for (const auto& f : files) {
    for (const auto& truth : read_jsonl(f)) {
      const std::string frame = truth.value("frame", "");
      if ((frame != "single" && frame != "multi") || truth.value("consensus", json()).is_null()) continue;
      check_case(f.filename().string(), truth, st);
    }
  }
  std::cout << "[ais conformance] " << st.cases << " messages, " << st.fields << " consensus fields compared ("
            << st.sentinels << " sentinels null, " << st.turns << " turns, " << st.texts << " texts), "
            << st.disagreements << " README-resolved disagreements\n";
  // The README counts 270 messages with a consensus; a loader that silently skipped files would
  // compare far fewer.
  CHECK(st.cases == 270);
  CHECK(st.fields > 3000);
  CHECK(st.sentinels > 50);
  CHECK(st.disagreements == 2);
}

TEST_CASE("AIS disagreements follow the README", "[ais][corpus]") {
  CORPUS_OR_SKIP(dir, "ais");

  SECTION("six-bit table: 39 is an apostrophe (libais: '`'), per ITU-R M.1371") {
    // gpsd_sample case: type 5 destination "R'DAM/LWARDEN"; libais says "R`DAM/LWARDEN       ".
    const json rec = ais_records(decode_lines({"!AIVDM,2,1,7,B,53aDpaT000010;CKKB0h4Q8TpLDr222222222216<P:656rd07Tai0CKk5hD,0*74",
                                               "!AIVDM,2,2,7,B,Q1C`8888880,2*63"}))
                         .at(0);
    CHECK(rec["destination"] == "R'DAM/LWARDEN");
    CHECK(rec["shipname"] == "LAHRINGEN");
  }
  SECTION("six-bit table: 31 is an underscore (libais: '-')") {
    const json rec = decode_one("!AIVDM,1,1,,A,H7lca<@P5<qE9w3F22222222220,2*2F");
    CHECK(rec["type"] == 24);
    CHECK(rec["shipname"] == "HASNUR_05");
    CHECK(voyage::sixbit_char(31) == '_');
    CHECK(voyage::sixbit_char(39) == '\'');
    CHECK(voyage::sixbit_char(0) == '@');
    CHECK(voyage::sixbit_char(32) == ' ');
  }
  SECTION("'@' padding: the text ends at the first '@', trailing blanks dropped (gpsd; libais keeps it)") {
    // Armour six-bit values into payload characters (0..39 -> '0'..'W', 40..63 -> '`'..'w').
    auto armour = [](std::initializer_list<int> vals) {
      std::string s;
      for (int v : vals) s += static_cast<char>(v < 40 ? v + 48 : v + 56);
      return s;
    };
    voyage::AisBits b;
    // "@@J130B": the README's example; a leading '@' means "not available" -> "".
    REQUIRE(b.append(armour({0, 0, 10, 49, 51, 48, 2})) == Reject::none);
    CHECK(b.text(0, 7).empty());
    b.clear();
    REQUIRE(b.append(armour({1, 2, 3, 0, 0, 0, 0})) == Reject::none);  // "ABC@@@@"
    CHECK(b.text(0, 7) == "ABC");
    b.clear();
    REQUIRE(b.append(armour({1, 32, 2, 32, 32, 0, 3})) == Reject::none);  // "A B  @C": cut at '@', then trimmed
    CHECK(b.text(0, 7) == "A B");
  }
  SECTION("type 27 gnss is the raw bit 94, as gpsd reports it (libais reports its inverse)") {
    const auto truth = read_jsonl(dir / "gpsd_sample.truth.jsonl");
    const json t = find_case(truth, 65);
    REQUIRE(t["consensus"]["type"] == 27);
    const json rec = decode_one(sentences_of(t).at(0));
    CHECK(rec["gnss"] == t["gpsd"]["gnss"]);
    CHECK(rec["gnss"] == t["consensus"]["gnss"]);
    // The position is in 1/10 minute: gpsd prints one decimal, the consensus uses raw/600.
    CHECK(within(rec["lat"].get<double>(), t["consensus"]["lat"].get<double>(), 1.0 / 600.0));
  }
  SECTION("turn keeps its sign (gpsd 3.22 prints raw -13 as +8); -128 null; +-127 fast") {
    const auto truth = read_jsonl(dir / "malformed.truth.jsonl");
    const json t = find_case(truth, 50);  // S06, raw -13
    REQUIRE(t["consensus"]["turn_raw"] == -13);
    const json rec = decode_one(sentences_of(t).at(0));
    CHECK(rec["turn_raw"] == -13);
    REQUIRE(rec["turn"].is_number());
    CHECK(within(rec["turn"].get<double>(), -7.54, 0.01));  // -(13/4.733)^2
    CHECK(rec["turn"] != t["gpsd"]["turn"]);                 // gpsd's scaled value is the bug
    // libais' -731.4 for raw -128 is "not available"; +-127 is fastright/fastleft.
    CHECK(decode_one(sentences_of(find_case(truth, 45)).at(0))["turn"].is_null());
    CHECK(decode_one(sentences_of(find_case(truth, 46)).at(0))["turn"] == "fastright");
    CHECK(decode_one(sentences_of(find_case(truth, 47)).at(0))["turn"] == "fastleft");
  }
  SECTION("speed 1023 (gpsd 'nan') and 1022 (gpsd 'fast') of type 1: null and 102.2") {
    const auto truth = read_jsonl(dir / "malformed.truth.jsonl");
    CHECK(decode_one(sentences_of(find_case(truth, 45)).at(0))["speed"].is_null());
    const json fast = decode_one(sentences_of(find_case(truth, 54)).at(0));
    REQUIRE(fast["speed"].is_number());
    CHECK(within(fast["speed"].get<double>(), 102.2, 0.05));
  }
}

// ---------------------------------------------------------------------------------------------
// malformed.nmea, case by case

namespace {

struct Case {
  std::string id;
  std::vector<std::uint64_t> lines;  // 1-based lines of malformed.nmea
  std::string expect;
};

std::vector<Case> malformed_cases(const std::filesystem::path& dir) {
  std::vector<Case> out;
  for (const auto& j : read_jsonl(dir / "malformed.expect.jsonl"))
    out.push_back({j["case"], j["lines"].get<std::vector<std::uint64_t>>(), j["expect"]});
  return out;
}

std::vector<std::string> lines_of(const std::vector<std::string>& file, const std::vector<std::uint64_t>& nos) {
  std::vector<std::string> out;
  for (auto n : nos) out.push_back(file.at(n - 1));
  return out;
}

// Every fed line (here: one sentence a line) ends decoded or with exactly one outcome.
void check_accounting(const Decoded& d) {
  std::uint64_t outcomes = 0;
  for (auto n : d.summary.outcomes) outcomes += n;
  CHECK(d.summary.decoded_sentences + outcomes == d.summary.lines);
}

std::set<std::string> reasons(const Decoded& d) {
  std::set<std::string> out;
  for (const auto& r : d.hard_rejects()) out.insert(std::string(voyage::to_string(r.reason)));
  return out;
}

}  // namespace

TEST_CASE("malformed.nmea: every case gets its expected outcome, lenient and strict", "[ais][corpus][malformed]") {
  CORPUS_OR_SKIP(dir, "ais");
  const auto file = read_lines(dir / "malformed.nmea");
  const auto cases = malformed_cases(dir);
  REQUIRE(cases.size() == 51);
  voyage::DecoderOptions strict;
  strict.strict = true;
  std::size_t checked = 0;
  for (const auto& c : cases) {
    const auto input = lines_of(file, c.lines);
    const Decoded len = decode_lines(input);
    const Decoded str = decode_lines(input, strict);
    const auto recs = ais_records(len);
    INFO(c.id << " (" << c.expect << ")");
    check_accounting(len);
    check_accounting(str);
    const std::string& id = c.id;
    auto only_reject = [&](const Decoded& d, const std::string& reason) {
      CHECK(ais_records(d).empty());
      CHECK(reasons(d) == std::set<std::string>{reason});
    };
    ++checked;
    if (id == "M01") {
      only_reject(len, "bad_checksum");
      only_reject(str, "bad_checksum");
    } else if (id == "M02") {  // lenient: accepted with a warning; strict: reject
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["warning"] == "missing_checksum");
      CHECK(len.warning(Reject::missing_checksum) == 1);
      only_reject(str, "missing_checksum");
    } else if (id == "M03") {  // lower-case hex: accepted in both modes, counted as a warning
      REQUIRE(recs.size() == 1);
      CHECK(len.warning(Reject::lowercase_checksum) == 1);
      CHECK(ais_records(str).size() == 1);
    } else if (id == "M04") {  // truncated: no checksum and too few fields
      only_reject(len, "too_few_fields");
      CHECK(ais_records(str).empty());
      CHECK(str.summary.rejected() == 1);
    } else if (id == "M05") {
      only_reject(len, "too_short");
      only_reject(str, "too_short");
    } else if (id == "M06") {  // 163 bits: decoded, the missing radio state is null, not padding
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["radio"].is_null());
      CHECK(recs[0]["mmsi"] == 371798000);
      CHECK(recs[0]["second"] == 33);
      CHECK(recs[0]["warning"] == "too_short");  // "decode with warning"
      CHECK(len.warning(Reject::too_short) == 1);
    } else if (id == "M07" || id == "M08") {  // fill 6 / empty fill: rejected (not taken as 0)
      only_reject(len, "bad_fill_bits");
      only_reject(str, "bad_fill_bits");
    } else if (id == "M09" || id == "M10") {
      only_reject(len, "illegal_character");
      only_reject(str, "illegal_character");
    } else if (id == "M11") {  // the lost part 2 ends the type 5 as incomplete; the type 1 decodes
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["type"] == 1);
      CHECK(reasons(len) == std::set<std::string>{"incomplete_message"});
    } else if (id == "M12") {
      only_reject(len, "orphan_fragment");
    } else if (id == "M13") {  // 2/2 first is an orphan; 1/2 then never completes
      CHECK(recs.empty());
      CHECK(reasons(len) == std::set<std::string>{"orphan_fragment", "incomplete_message"});
    } else if (id == "M14") {  // interleaved on sequence ids 1 and 7: both decode
      REQUIRE(recs.size() == 2);
      CHECK(recs[0]["type"] == 5);
      CHECK(recs[1]["type"] == 5);
      CHECK(recs[0]["lines"] == json::array({1, 3}));
      CHECK(recs[1]["lines"] == json::array({2, 4}));
      CHECK(len.summary.rejected() == 0);
    } else if (id == "M15") {
      CHECK(recs.empty());
      CHECK(reasons(len) == std::set<std::string>{"bad_checksum", "incomplete_message"});
    } else if (id == "M16" || id == "M17") {  // other sequence id / other count: not the same message
      CHECK(recs.empty());
      CHECK(reasons(len) == std::set<std::string>{"orphan_fragment", "incomplete_message"});
    } else if (id == "M18") {  // '$AIVDM': lenient accepts with a warning, strict rejects
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["warning"] == "wrong_start");
      only_reject(str, "wrong_start");
    } else if (id.rfind("M19", 0) == 0) {  // any talker
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["talker"] == input[0].substr(1, 2));
      CHECK(ais_records(str).size() == 1);
    } else if (id == "M20") {
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["own_ship"] == true);
      CHECK(recs[0]["sentence"] == "VDO");
      CHECK(len.summary.own_ship_messages == 1);
    } else if (id.rfind("M21", 0) == 0) {  // channel as sent: "1", "2", ""
      REQUIRE(recs.size() == 1);
      const std::string expected = id == "M21a" ? "1" : id == "M21b" ? "2" : "";
      CHECK(recs[0]["channel"] == expected);
      CHECK(ais_records(str).size() == 1);
    } else if (id == "M22" || id == "M23") {  // trailer ignored / blanks and CR trimmed
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["mmsi"] == 371798000);
      CHECK(ais_records(str).size() == 1);
    } else if (id == "M24" || id == "M25") {  // tag block: decoded either way, flagged when bad
      REQUIRE(recs.size() == 1);
      const json& tb = recs[0]["tag_block"];
      CHECK(tb["checksum_ok"] == (id == "M25"));
      CHECK(tb["source"] == "rORBCOMM000");
      CHECK(tb["unix_time_s"] == 1241544035);
      CHECK(len.summary.tag_block_checksum_bad == (id == "M24" ? 1u : 0u));
      CHECK(ais_records(str).size() == 1);
    } else if (id == "M26") {  // 12 extra bits: lenient ignores them, strict rejects
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["radio"] == 34017);
      only_reject(str, "payload_too_long");
    } else if (id == "M27") {
      only_reject(len, "empty_payload");
    } else if (id == "M28") {
      only_reject(len, "bad_fragment_field");
    } else if (id == "M29") {
      only_reject(len, "unknown_type");
      only_reject(str, "unknown_type");
    } else if (id == "M30") {
      // "skip": nothing decoded and each noise line accounted for once. Our taxonomy reports
      // noise as a framing reject (no_start, or bad_checksum for the "!!!***" debris), not as a
      // skip: the expectation's point is no record and no crash; the count keeps noise visible.
      CHECK(len.records.empty());
      CHECK(len.summary.rejected() == 2);
    } else if (id == "M31") {
      CHECK(recs.size() == 2);
    } else if (id == "M32") {  // 24B without its 24A decodes on its own
      REQUIRE(recs.size() == 1);
      CHECK(recs[0]["part"] == "B");
      CHECK(recs[0]["callsign"] == "TC6163");
    } else if (id[0] == 'S') {  // synthetic payloads: decode (values: the consensus test)
      CHECK(recs.size() == c.lines.size());
      CHECK(ais_records(str).size() == c.lines.size());
      CHECK(len.summary.rejected() == 0);
    } else {
      --checked;
      FAIL_CHECK("case without an expectation in this test: " << id);
    }
  }
  CHECK(checked == cases.size());
}

TEST_CASE("malformed.nmea: the synthetic sentinels are null, turn as raw and signed deg/min", "[ais][corpus][malformed]") {
  CORPUS_OR_SKIP(dir, "ais");
  const auto file = read_lines(dir / "malformed.nmea");
  auto at = [&](std::uint64_t line) { return decode_one(file.at(line - 1)); };
  const json s01 = at(88);  // type 1, everything "not available"
  for (const char* k : {"lat", "lon", "speed", "course", "heading", "second", "turn"}) CHECK(s01[k].is_null());
  CHECK(s01["turn_raw"] == -128);
  const json s13 = at(113);  // type 18, everything "not available"
  for (const char* k : {"lat", "lon", "speed", "course", "heading", "second"}) CHECK(s13[k].is_null());
  const json s10 = at(107);  // lon -180 / lat -90 are values; second 63 is not
  CHECK(s10["lon"] == -180.0);
  CHECK(s10["lat"] == -90.0);
  CHECK(s10["second"].is_null());
  const json s08 = at(103);  // sign extension of -1 in 1/10000 min
  CHECK(within(s08["lon"].get<double>(), -1.0 / 600000.0, 1e-9));
  CHECK(within(s08["lat"].get<double>(), -1.0 / 600000.0, 1e-9));
  const json s04 = at(94), s05 = at(96);  // +-126 -> +-(126/4.733)^2
  CHECK(within(s04["turn"].get<double>(), 708.71, 0.01));
  CHECK(within(s05["turn"].get<double>(), -708.71, 0.01));
  CHECK(at(100)["turn_raw"] == 1);
  CHECK(at(101)["turn_raw"] == -1);
  CHECK(within(at(101)["turn"].get<double>(), -0.04, 0.01));
}

TEST_CASE("malformed.nmea as one stream: reassembly survives loss, reuse and interleaving", "[ais][corpus][malformed]") {
  CORPUS_OR_SKIP(dir, "ais");
  const Decoded d = decode_file(dir / "malformed.nmea");
  std::map<std::string, Case> by_id;
  for (const auto& c : malformed_cases(dir)) by_id[c.id] = c;
  auto type5_touching = [&](const std::vector<std::uint64_t>& lines) {
    std::size_t n = 0;
    for (const auto& r : ais_records(d)) {
      if (r["type"] != 5) continue;
      for (auto l : r["lines"])
        if (std::find(lines.begin(), lines.end(), l.get<std::uint64_t>()) != lines.end()) {
          ++n;
          break;
        }
    }
    return n;
  };
  // M14: both interleaved messages, each from its own two lines.
  CHECK(type5_touching(by_id["M14"].lines) == 2);
  CHECK_FALSE(d.records_at(32).empty());
  CHECK_FALSE(d.records_at(33).empty());
  if (!d.records_at(32).empty()) CHECK(d.records_at(32)[0]["lines"] == json::array({32, 34}));
  if (!d.records_at(33).empty()) CHECK(d.records_at(33)[0]["lines"] == json::array({33, 35}));
  for (const char* id : {"M11", "M13", "M15", "M16", "M17"}) {
    INFO(id);
    CHECK(type5_touching(by_id[id].lines) == 0);
  }
  // M32: 24B alone decodes in the stream too.
  const auto m32 = d.records_at(by_id["M32"].lines[0]);
  REQUIRE(m32.size() == 1);
  CHECK(m32[0]["part"] == "B");
  // Only M14's two type 5 messages exist in the whole file.
  CHECK(d.summary.ais_types[5] == 2);
  // ... and they are exactly M14's pair. (gpsd's stream, malformed.gpsd-stream.jsonl, also has two
  // type 5 records, but per the README only one of M14's: it reassembles per channel, so its
  // second one is a part 1 joined with a part 2 of another message; we key on the sequence id.)
  std::set<std::vector<std::uint64_t>> type5_lines;
  for (const auto& r : ais_records(d))
    if (r["type"] == 5) type5_lines.insert(r["lines"].get<std::vector<std::uint64_t>>());
  CHECK(type5_lines == std::set<std::vector<std::uint64_t>>{{32, 34}, {33, 35}});
  // The stream outcome of every sentence: one each (comments are skips).
  std::uint64_t outcomes = 0;
  for (auto n : d.summary.outcomes) outcomes += n;
  CHECK(d.summary.decoded_sentences + outcomes == d.summary.lines);
}

TEST_CASE("gpsd sample.aivdm as one stream: only the line without '!' is rejected", "[ais][corpus]") {
  CORPUS_OR_SKIP(dir, "ais");
  const Decoded d = decode_file(dir / "gpsd_sample.aivdm");
  const auto rejects = d.hard_rejects();
  REQUIRE(rejects.size() == 1);
  CHECK(rejects[0].line == 978);  // "AIVDM,2,2,1,B,..." (no start character; truth: not_nmea)
  CHECK(rejects[0].reason == Reject::no_start);
  // Lines 1080-1081 end with a literal "\x0d\x0a" after the checksum: a trailer, not a tag block
  // (gpsd decodes the type 21 "IBC G BUOY"; this was a decoder bug, fixed in nmea_frame.cpp).
  const auto buoy = d.records_at(1080);
  REQUIRE(buoy.size() == 1);
  CHECK(buoy[0]["type"] == 21);
  CHECK(buoy[0]["name"] == "IBC G BUOY");
  CHECK(buoy[0]["lines"] == json::array({1080, 1081}));
}

namespace {

// Met/hydro (8/1/11, 8/1/31): is a raw value (gpsd's -u form) "not available" or reserved, i.e.
// null on our side? gpsd prints these as numbers (or "N/A"). Per IMO SN/Circ.236 (FID 11) and
// SN.1/Circ.289 (FID 31).
bool met_hydro_sentinel(int fid, const std::string& key, double raw) {
  static const std::set<std::string> speeds = {"cspeed", "cspeed2", "cspeed3", "waveheight", "swellheight"};
  static const std::set<std::string> dirs = {"wdir", "wgustdir", "cdir", "cdir2", "cdir3", "wavedir", "swelldir"};
  if (speeds.count(key)) return raw > 251;
  if (dirs.count(key)) return raw > 359;
  if (key == "cdepth2" || key == "cdepth3") return raw > 30;
  if (key == "waveperiod" || key == "swellperiod") return raw > 60;
  if (key == "wspeed" || key == "wgust") return raw > 126;
  if (key == "humidity") return raw > 100;
  if (key == "pressure") return raw > 402;
  if (key == "pressuretend" || key == "leveltrend" || key == "ice") return raw == 3;
  if (key == "preciptype") return raw == 7;
  if (key == "seastate") return raw > 12;
  if (key == "salinity") return raw > 500;
  if (fid == 31) {
    if (key == "airtemp") return raw < -600 || raw > 600;
    if (key == "dewpoint") return raw < -200 || raw > 500;
    if (key == "visibility") return raw > 126;
    if (key == "waterlevel") return raw > 4000;
    if (key == "watertemp") return raw < -100 || raw > 500;
  } else {
    if (key == "airtemp") return raw > 1200;
    if (key == "dewpoint") return raw > 700;
    if (key == "visibility") return raw > 250;
    if (key == "waterlevel") return raw > 500;
    if (key == "watertemp") return raw > 600;
  }
  return false;
}

}  // namespace

TEST_CASE("met-hydro 8/1/11 and 8/1/31 fields match gpsd's decode, sentinels null", "[ais][corpus][met-hydro]") {
  CORPUS_OR_SKIP(dir, "ais");
  std::size_t fid11 = 0, fid31 = 0, fields = 0, nulls = 0;
  for (const auto& f : truth_files(dir)) {
    for (const auto& truth : read_jsonl(f)) {
      const json g = truth.value("gpsd", json());
      if (!g.is_object() || g.value("type", 0) != 8 || g.value("dac", 0) != 1) continue;
      const int fid = g.value("fid", 0);
      if (fid != 11 && fid != 31) continue;
      (fid == 11 ? fid11 : fid31)++;
      const json gu = truth.value("gpsd_u", json::object());
      const auto recs = ais_records(decode_lines(sentences_of(truth)));
      INFO(f.filename().string() << " case " << truth["case"] << ": " << truth["sentences"].dump());
      REQUIRE(recs.size() == 1);
      const json& ours = recs[0];
      INFO("ours: " << ours.dump());
      CHECK(ours["dac"] == 1);
      CHECK(ours["fid"] == fid);
      CHECK_FALSE(ours.contains("data"));
      for (const auto& [key, want] : g.items()) {
        if (key == "class" || key == "scaled" || key.ends_with("_text")) continue;
        INFO("field " << key << ": gpsd " << want.dump() << ", raw " << gu.value(key, want).dump());
        REQUIRE(ours.contains(key));
        const json& got = ours[key];
        ++fields;
        const json raw = gu.value(key, want);  // gpsd_u holds the fields whose raw value differs
        if ((want.is_string() && want == "N/A") || (raw.is_number() && met_hydro_sentinel(fid, key, raw.get<double>()))) {
          ++nulls;
          CHECK(got.is_null());
        } else if (key == "pressuretend" || key == "leveltrend") {
          CHECK(got == raw);  // our codes are gpsd's raw ones (its text labels are not used)
        } else if (want.is_string() || want.is_boolean()) {
          CHECK(got == want);  // timestamp "DDTHH:MMZ", accuracy, visgreater
        } else if (key == "lat" || key == "lon") {
          REQUIRE(got.is_number());  // 1/1000 minute; gpsd prints 4 decimals
          CHECK(within(got.get<double>(), want.get<double>(), 1.0 / 60000.0 + 0.00005));
        } else if (want.is_number_float()) {
          REQUIRE(got.is_number());  // 0.1 resolution (water level 0.01 in FID 31, printed by gpsd to 0.1)
          CHECK(within(got.get<double>(), want.get<double>(), 0.05));
        } else {
          REQUIRE(got.is_number());
          CHECK(got.get<double>() == want.get<double>());
        }
      }
    }
  }
  std::cout << "[ais met-hydro] " << fid11 << " FID 11 + " << fid31 << " FID 31 messages, " << fields
            << " gpsd fields compared, " << nulls << " sentinels null\n";
  CHECK(fid11 == 9);
  CHECK(fid31 == 2);
  CHECK(fields > 400);
  CHECK(nulls > 200);

  {  // the all-sentinel FID 31 test vector: every measurement null, day/hour/minute as integers
    const json rec = decode_one("!AIVDO,1,1,5,A,8>jR06@0Gwli:QQUP3en?wvlFR06EuOwgwl?wnSwe7wvlOwwsAwwnSGmwvh0,0*51");
    CHECK(rec["airtemp"].is_null());   // raw -1024
    CHECK(rec["pressure"].is_null());  // raw 511
    CHECK(rec["waterlevel"].is_null());  // raw 4001
    CHECK(rec["visibility"].is_null());  // raw 127
    CHECK(rec["wspeed"].is_null());      // raw 127
    CHECK(rec["day"] == 29);
    CHECK(rec["hour"] == 23);
    CHECK(rec["minute"] == 24);
  }
  {  // a met/hydro payload too short for its layout stays data
    // The FID 31 vector cut to 50 characters (300 bits, 244 after the FID; the layout needs 294).
    std::string body = "AIVDO,1,1,5,A,8>jR06@0Gwli:QQUP3en?wvlFR06EuOwgwl?wnSwe7wvlOwwsA,0";
    unsigned cs = 0;
    for (char c : body) cs ^= static_cast<unsigned char>(c);
    char tail[8];
    std::snprintf(tail, sizeof tail, "*%02X", cs);
    const json rec = decode_one("!" + body + tail);
    CHECK(rec["type"] == 8);
    CHECK(rec["fid"] == 31);
    CHECK(rec.contains("data"));
    CHECK_FALSE(rec.contains("wspeed"));
  }
}
