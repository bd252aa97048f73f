// JSON-lines output of `voyage decode` (see json_lines_writer.hpp).
#include "voyage/json_lines_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstring>

namespace voyage {

void append_json_string(std::string& out, std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  // Most texts need no escape: append runs of plain characters at once.
  std::size_t run = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x80 && c != '"' && c != '\\') continue;
    out.append(s.data() + run, i - run);
    run = i + 1;
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  out.append(s.data() + run, s.size() - run);
  out += '"';
}

void append_json_number(std::string& out, double v, int decimals) {
  if (std::isnan(v)) {
    out += "\"NaN\"";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "\"Infinity\"" : "\"-Infinity\"";
    return;
  }
  char buf[64];
  // The decimals come from the input (an NMEA field's own digits): at most 12 are printed, and
  // magnitudes that fixed notation cannot hold in the buffer use the shortest exact form.
  decimals = decimals < 0 ? 0 : (decimals > 12 ? 12 : decimals);
  if (!(std::abs(v) < 1e15)) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ec == std::errc() ? static_cast<std::size_t>(r.ptr - buf) : 0);
    return;
  }
  // Fast path for the usual fields (a few decimals, moderate magnitude): scale, round to an
  // integer and print its digits; libstdc++'s exact fixed-precision to_chars costs ~500
  // instructions a call. Rounding can differ from it only on exact decimal ties, far below the
  // field's resolution.
  static constexpr std::int64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000, 1000000000};
  if (decimals <= 9 && std::abs(v) < 1e9) {
    const std::int64_t scale = kPow10[decimals];
    const std::int64_t q = std::llround(v * static_cast<double>(scale));
    std::uint64_t mag = static_cast<std::uint64_t>(q < 0 ? -q : q);
    char* p = buf + sizeof buf;
    int frac_digits = decimals;
    // Fraction digits, dropping trailing zeros.
    bool any = false;
    for (int i = 0; i < frac_digits; ++i) {
      const char d = static_cast<char>('0' + mag % 10);
      mag /= 10;
      if (d != '0' || any) {
        *--p = d;
        any = true;
      }
    }
    if (any) *--p = '.';
    do {
      *--p = static_cast<char>('0' + mag % 10);
      mag /= 10;
    } while (mag);
    if (q < 0) *--p = '-';
    out.append(p, static_cast<std::size_t>(buf + sizeof buf - p));
    return;
  }
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (res.ec != std::errc()) {  // cannot happen below 1e15 with 12 decimals; never write garbage
    out += "\"NaN\"";
    return;
  }
  char* end = res.ptr;
  if (decimals > 0) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  std::string_view t(buf, static_cast<std::size_t>(end - buf));
  if (t == "-0") t = "0";
  out += t;
}

// `,"key":` followed by a short value, built in one buffer and appended once (the keys are the
// decoders' own identifiers, under 48 characters, and need no escaping).
namespace {
struct Piece {
  char buf[112];
  std::size_t n = 0;
  Piece(std::string_view key) {
    buf[n++] = ',';
    buf[n++] = '"';
    const std::size_t k = key.size() < 48 ? key.size() : 48;
    std::memcpy(buf + n, key.data(), k);
    n += k;
    buf[n++] = '"';
    buf[n++] = ':';
  }
  void add(std::string_view v) {
    std::memcpy(buf + n, v.data(), v.size());
    n += v.size();
  }
};
}  // namespace

void JsonLinesWriter::key(std::string_view k) {
  const Piece p(k);
  records_.append(p.buf, p.n);
}

void JsonLinesWriter::begin_record(const RecordHeader& h) {
  mark_ = records_.size();
  records_ += h.kind == RecordKind::ais ? "{\"class\":\"AIS\"" : "{\"class\":\"NMEA\"";
  if (!options_.file.empty()) {
    records_ += ",\"file\":";
    append_json_string(records_, options_.file);
  }
  records_ += ",\"lines\":[";
  char buf[24];
  for (std::size_t i = 0; i < h.lines.size(); ++i) {
    if (i) records_ += ',';
    records_.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, h.lines[i]).ptr - buf));
  }
  records_ += ']';
  // talker, sentence, channel and own_ship repeat from record to record: the last combination's
  // JSON is kept and reused (a third of the formatting time of a position report otherwise).
  if (h.kind != header_kind_ || h.talker != header_talker_ || h.sentence != header_sentence_ ||
      h.channel != header_channel_) {
    header_kind_ = h.kind;
    header_talker_.assign(h.talker);
    header_sentence_.assign(h.sentence);
    header_channel_.assign(h.channel);
    std::swap(records_, header_json_);
    records_.clear();
    text("talker", h.talker);
    text("sentence", h.sentence);
    if (h.kind == RecordKind::ais) {
      text("channel", h.channel);
      boolean("own_ship", h.sentence == "VDO");
    }
    std::swap(records_, header_json_);
  }
  records_ += header_json_;
  if (h.tag) {
    records_ += ",\"tag_block\":{\"checksum_ok\":";
    records_ += h.tag->checksum_ok ? "true" : "false";
    if (!h.tag->source.empty()) {
      records_ += ",\"source\":";
      append_json_string(records_, h.tag->source);
    }
    if (h.tag->unix_time_s) {
      records_ += ",\"unix_time_s\":";
      records_.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, *h.tag->unix_time_s).ptr - buf));
    }
    if (!h.tag->group.empty()) {
      records_ += ",\"group\":";
      append_json_string(records_, h.tag->group);
    }
    records_ += '}';
  }
  if (!h.log_time.empty()) text("log_time", h.log_time);
  if (h.warning != Reject::none) text("warning", to_string(h.warning));
}

void JsonLinesWriter::rejected(const RejectEvent& e) {
  if (!options_.rejects || is_skip(e.reason)) return;
  rejects_ += "{";
  if (!options_.file.empty()) {
    rejects_ += "\"file\":";
    append_json_string(rejects_, options_.file);
    rejects_ += ',';
  }
  char buf[24];
  rejects_ += "\"line\":";
  rejects_.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, e.line).ptr - buf));
  rejects_ += ",\"reason\":\"";
  rejects_ += to_string(e.reason);
  rejects_ += "\",\"detail\":";
  append_json_string(rejects_, e.detail);
  rejects_ += ",\"text\":";
  append_json_string(rejects_, e.text);
  if (e.text_truncated()) {  // the text is the first kMaxRejectText bytes: say so, and how long it was
    rejects_ += ",\"text_truncated\":true,\"text_length\":";
    rejects_.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, e.text_length).ptr - buf));
  }
  rejects_ += "}\n";
}

void JsonLinesWriter::integer(std::string_view k, std::int64_t v) {
  Piece p(k);
  p.n = static_cast<std::size_t>(std::to_chars(p.buf + p.n, p.buf + sizeof p.buf, v).ptr - p.buf);
  records_.append(p.buf, p.n);
}

void JsonLinesWriter::real(std::string_view k, double v, int decimals) {
  key(k);
  append_json_number(records_, v, decimals);
}

void JsonLinesWriter::text(std::string_view k, std::string_view v) {
  key(k);
  append_json_string(records_, v);
}

void JsonLinesWriter::boolean(std::string_view k, bool v) {
  Piece p(k);
  p.add(v ? "true" : "false");
  records_.append(p.buf, p.n);
}

void JsonLinesWriter::null(std::string_view k) {
  Piece p(k);
  p.add("null");
  records_.append(p.buf, p.n);
}

void JsonLinesWriter::text_list(std::string_view k, std::span<const std::string_view> values) {
  key(k);
  records_ += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) records_ += ',';
    append_json_string(records_, values[i]);
  }
  records_ += ']';
}

}  // namespace voyage
