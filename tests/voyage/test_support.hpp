// Shared helpers of the voyage (NMEA 0183 / AIS) conformance tests: a RecordSink that turns every
// record into an nlohmann::json object shaped like the `voyage decode` JSON lines, decode helpers
// for a list of lines or a corpus file, truth-file readers and a within-resolution comparison.
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "voyage/json_lines_writer.hpp"
#include "voyage/reject.hpp"
#include "voyage/voyage_decoder.hpp"

namespace voyage_test {

using nlohmann::json;
namespace gv = ::voyage;

// One reject or skip event as the decoder reported it (copied: the views die with the call).
struct RejectRecord {
  std::uint64_t line = 0;
  gv::Reject reason = gv::Reject::none;
  std::string detail;
  std::string text;
  std::size_t text_length = 0;  // the offending text's full length (text holds at most kMaxRejectText)
  bool skip() const { return gv::is_skip(reason); }
};

// Builds one json object per record with the header keys of JsonLinesWriter (class, lines,
// talker, sentence, channel, own_ship, tag_block, log_time, warning) followed by the fields.
// `decimals` keeps, per record, each real field's resolution in digits (what the decoder said).
class CollectingSink final : public gv::RecordSink {
public:
  std::vector<json> records;
  std::vector<std::map<std::string, int>> decimals;
  std::vector<RejectRecord> rejects;

  void begin_record(const gv::RecordHeader& h) override {
    current_ = json::object();
    current_decimals_.clear();
    current_["class"] = h.kind == gv::RecordKind::ais ? "AIS" : "NMEA";
    current_["lines"] = std::vector<std::uint64_t>(h.lines.begin(), h.lines.end());
    current_["talker"] = std::string(h.talker);
    current_["sentence"] = std::string(h.sentence);
    if (h.kind == gv::RecordKind::ais) {
      current_["channel"] = std::string(h.channel);
      current_["own_ship"] = h.sentence == "VDO";
    }
    if (h.tag) {
      json t = {{"checksum_ok", h.tag->checksum_ok}};
      if (!h.tag->source.empty()) t["source"] = std::string(h.tag->source);
      if (h.tag->unix_time_s) t["unix_time_s"] = *h.tag->unix_time_s;
      if (!h.tag->group.empty()) t["group"] = std::string(h.tag->group);
      current_["tag_block"] = t;
    }
    if (!h.log_time.empty()) current_["log_time"] = std::string(h.log_time);
    if (h.warning != gv::Reject::none) current_["warning"] = std::string(gv::to_string(h.warning));
    open_ = true;
  }
  void end_record() override {
    REQUIRE(open_);
    records.push_back(std::move(current_));
    decimals.push_back(std::move(current_decimals_));
    open_ = false;
  }
  void cancel_record() override { open_ = false; }
  void rejected(const gv::RejectEvent& e) override {
    rejects.push_back({e.line, e.reason, std::string(e.detail), std::string(e.text), e.text_length});
  }

  void integer(std::string_view k, std::int64_t v) override { field(k) = v; }
  void real(std::string_view k, double v, int d) override {
    field(k) = v;
    current_decimals_[std::string(k)] = d;
  }
  void text(std::string_view k, std::string_view v) override { field(k) = std::string(v); }
  void boolean(std::string_view k, bool v) override { field(k) = v; }
  void null(std::string_view k) override { field(k) = nullptr; }
  void text_list(std::string_view k, std::span<const std::string_view> v) override {
    json a = json::array();
    for (auto s : v) a.push_back(std::string(s));
    field(k) = a;
  }

private:
  json& field(std::string_view k) {
    // A field arriving outside a record, or twice in one record, is a decoder bug.
    REQUIRE(open_);
    CHECK_FALSE(current_.contains(std::string(k)));
    return current_[std::string(k)];
  }
  json current_;
  std::map<std::string, int> current_decimals_;
  bool open_ = false;
};

// What one decoder run produced.
struct Decoded {
  std::vector<json> records;
  std::vector<std::map<std::string, int>> decimals;
  std::vector<RejectRecord> rejects;  // rejects and skips, in the order reported
  gv::DecodeSummary summary;

  // Rejects that are not skips.
  std::vector<RejectRecord> hard_rejects() const {
    std::vector<RejectRecord> out;
    for (const auto& r : rejects)
      if (!r.skip()) out.push_back(r);
    return out;
  }
  std::uint64_t outcome(gv::Reject r) const { return summary.outcomes[static_cast<std::size_t>(r)]; }
  std::uint64_t warning(gv::Reject r) const { return summary.warnings[static_cast<std::size_t>(r)]; }
  // Records whose first line is `line` (1-based, as fed).
  std::vector<json> records_at(std::uint64_t line) const {
    std::vector<json> out;
    for (const auto& r : records)
      if (!r["lines"].empty() && r["lines"][0].get<std::uint64_t>() == line) out.push_back(r);
    return out;
  }
  std::vector<RejectRecord> rejects_at(std::uint64_t line) const {
    std::vector<RejectRecord> out;
    for (const auto& r : rejects)
      if (r.line == line) out.push_back(r);
    return out;
  }
};

// The summary's accounting identities (see DecodeSummary):
//   lines == blank_lines() + comment_lines() + sentence_lines
//   sentences == decoded_sentences + skipped() + rejected()
// and that every outcome reached the sink once, with a detail and a text within the cap, and
// every decoded sentence is in exactly one record.
inline void check_identities(const Decoded& d) {
  const auto& s = d.summary;
  INFO("lines " << s.lines << ", sentence lines " << s.sentence_lines << ", blank " << s.blank_lines() << ", comments "
                << s.comment_lines() << "; sentences " << s.sentences << ", decoded " << s.decoded_sentences
                << ", skipped " << s.skipped() << ", rejected " << s.rejected());
  CHECK(s.decoded_sentences + s.skipped() + s.rejected() == s.sentences);
  CHECK(s.blank_lines() + s.comment_lines() + s.sentence_lines == s.lines);
  CHECK(s.sentence_lines <= s.sentences);
  std::uint64_t outcomes = 0;
  for (auto n : s.outcomes) outcomes += n;
  CHECK(outcomes == s.skipped() + s.rejected() + s.blank_lines() + s.comment_lines());
  CHECK(d.rejects.size() == outcomes);
  std::uint64_t record_lines = 0;
  for (const auto& r : d.records) record_lines += r["lines"].size();
  CHECK(record_lines == s.decoded_sentences);
  CHECK(d.records.size() == s.ais_messages + s.nmea_records);
  for (const auto& r : d.rejects) {
    INFO("line " << r.line << " " << gv::to_string(r.reason) << ": " << r.text);
    CHECK_FALSE(r.detail.empty());
    CHECK(r.text.size() <= gv::kMaxRejectText);
    CHECK(r.text_length >= r.text.size());
  }
}

inline Decoded decode_lines(const std::vector<std::string>& lines, gv::DecoderOptions options = {}) {
  CollectingSink sink;
  gv::VoyageDecoder decoder(sink, options);
  for (const auto& l : lines) decoder.feed(l);
  decoder.finish();
  return {std::move(sink.records), std::move(sink.decimals), std::move(sink.rejects), decoder.summary()};
}

inline Decoded decode_line(const std::string& line, gv::DecoderOptions options = {}) {
  return decode_lines({line}, options);
}

// The corpus root, or nothing when it is not on this machine (tests then WARN and return).
// The environment variable GUIDANCE_CORPUS_DIR overrides the path compiled in; with
// GUIDANCE_REQUIRE_CORPUS=1 (set by scripts/test.sh when the corpus is there) a missing corpus
// fails instead of skipping, so CI cannot pass by skipping.
inline std::optional<std::filesystem::path> corpus_dir(const std::string& sub = {}) {
  std::filesystem::path root;
  if (const char* env = std::getenv("GUIDANCE_CORPUS_DIR"); env && *env) root = env;
#ifdef GUIDANCE_CORPUS_DIR
  else root = GUIDANCE_CORPUS_DIR;
#endif
  if (!root.empty() && std::filesystem::is_directory(root / sub)) return root / sub;
  if (const char* req = std::getenv("GUIDANCE_REQUIRE_CORPUS"); req && std::string(req) == "1")
    FAIL("corpus directory " << (root / sub) << " not found and GUIDANCE_REQUIRE_CORPUS=1");
  return std::nullopt;
}

// Use at the top of a corpus test: `CORPUS_OR_SKIP(dir, "ais");` declares `dir`.
#define CORPUS_OR_SKIP(var, sub)                                                    \
  const auto var##_opt = ::voyage_test::corpus_dir(sub);                            \
  if (!var##_opt) {                                                                 \
    WARN("corpus directory " << (sub) << " not found: test skipped");               \
    return;                                                                         \
  }                                                                                 \
  const std::filesystem::path var = *var##_opt

// The file's lines as bytes, split on '\n' (CR kept: the decoder must cope with it).
inline std::vector<std::string> read_lines(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  REQUIRE(in.good());
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) lines.push_back(l);
  return lines;
}

inline std::vector<json> read_jsonl(const std::filesystem::path& p) {
  std::vector<json> out;
  for (const auto& l : read_lines(p))
    if (!l.empty()) out.push_back(json::parse(l));
  return out;
}

inline Decoded decode_file(const std::filesystem::path& p, gv::DecoderOptions options = {}) {
  return decode_lines(read_lines(p), options);
}

// |a - b| <= tol, with a little slack for the binary representation of decimal values.
inline bool within(double a, double b, double tol) { return std::fabs(a - b) <= tol + 1e-9 * std::fmax(1.0, std::fabs(b)); }

// The number in a json value (numbers only; strings such as "0.013" are parsed, as pynmea2
// keeps some fields as text); empty when it is null, empty text or not a number.
inline std::optional<double> number_of(const json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.empty()) return std::nullopt;
    std::size_t used = 0;
    try {
      const double d = std::stod(s, &used);
      if (used == s.size()) return d;
    } catch (...) {
    }
  }
  return std::nullopt;
}

inline std::string dump(const json& j) { return j.dump(); }

}  // namespace voyage_test
