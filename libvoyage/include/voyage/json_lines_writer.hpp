// The `voyage decode` output: one JSON object per record (gpsd's AIVDM names for AIS, named
// unit-suffixed fields for NMEA), and one per rejected sentence for the rejects file. Written
// straight into string buffers (no DOM) because decoding runs at millions of sentences/s.
//
// A reject object: {"file" (several inputs only), "line", "reason", "detail", "text"}, plus
// "text_truncated": true and "text_length": N (the full length in bytes) when the offending text
// was longer than kMaxRejectText (200) bytes and "text" holds only its first 200 (see
// RejectEvent). Skips (blank, comment, proprietary, no decoder) are counted, never written.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "voyage/voyage_decoder.hpp"

namespace voyage {

struct JsonLinesOptions {
  std::string file;            // input name written as "file" in every object (empty: not written)
  bool rejects = true;         // collect reject objects (skips are never written, only counted)
};

class JsonLinesWriter final : public RecordSink {
public:
  explicit JsonLinesWriter(JsonLinesOptions options = {}) : options_(std::move(options)) {}

  // Complete lines written so far; the caller writes them out and clears them.
  std::string& records() { return records_; }
  std::string& rejects() { return rejects_; }

  void begin_record(const RecordHeader& h) override;
  void end_record() override { records_ += "}\n"; }
  void cancel_record() override { records_.resize(mark_); }
  void rejected(const RejectEvent& e) override;

  void integer(std::string_view key, std::int64_t value) override;
  void real(std::string_view key, double value, int decimals) override;
  void text(std::string_view key, std::string_view value) override;
  void boolean(std::string_view key, bool value) override;
  void null(std::string_view key) override;
  void text_list(std::string_view key, std::span<const std::string_view> values) override;

private:
  void key(std::string_view k);
  JsonLinesOptions options_;
  std::string records_, rejects_;
  std::size_t mark_ = 0;
  // The last record's header fields and their JSON (see begin_record).
  RecordKind header_kind_ = RecordKind::nmea;
  std::string header_talker_ = "\x01", header_sentence_, header_channel_, header_json_;
};

// Appends `s` as a JSON string (quotes, escapes, control characters as \u00XX; bytes >= 0x80 as
// \u00XX of their Latin-1 reading, so binary noise always gives valid JSON).
void append_json_string(std::string& out, std::string_view s);
// Appends a number with at most `decimals` digits after the point, trailing zeros removed;
// NaN and infinities as the strings "NaN", "Infinity", "-Infinity".
void append_json_number(std::string& out, double v, int decimals);

}  // namespace voyage
