// Where decoders put what they decode: one call per field, in order. The JSON-lines writer, the
// test collectors and the decode-only counter implement it, so a decoder is written once.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace voyage {

class FieldSink {
public:
  virtual ~FieldSink() = default;
  // An integer field (codes, counts, MMSI, raw values).
  virtual void integer(std::string_view key, std::int64_t value) = 0;
  // A scaled number; `decimals` is the field's resolution in digits after the point (how it prints).
  virtual void real(std::string_view key, double value, int decimals) = 0;
  // A text field, already cleaned (six-bit padding removed, NMEA text as sent).
  virtual void text(std::string_view key, std::string_view value) = 0;
  virtual void boolean(std::string_view key, bool value) = 0;
  // The field exists in the message but says "not available" (sentinel or empty NMEA field).
  virtual void null(std::string_view key) = 0;
  // A list of texts (RTE way-point names).
  virtual void text_list(std::string_view key, std::span<const std::string_view> values) = 0;
};

// Counts fields and does nothing else: for measuring decoding alone. `Base` is FieldSink or an
// interface derived from it (the decoder's RecordSink), so one counter serves both.
template <class Base = FieldSink>
class FieldCounter : public Base {
public:
  std::uint64_t fields = 0;  // fields received
  void integer(std::string_view, std::int64_t) override { ++fields; }
  void real(std::string_view, double, int) override { ++fields; }
  void text(std::string_view, std::string_view) override { ++fields; }
  void boolean(std::string_view, bool) override { ++fields; }
  void null(std::string_view) override { ++fields; }
  void text_list(std::string_view, std::span<const std::string_view>) override { ++fields; }
};
using CountingSink = FieldCounter<>;

}  // namespace voyage
