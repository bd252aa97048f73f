// JSON-lines output of `voyage decode` (see json_lines_writer.hpp).
#include "guidance/voyage/json_lines_writer.hpp"

#include <charconv>
#include <cmath>

namespace guidance::voyage {

void append_json_string(std::string& out, std::string_view s) {
  static constexpr char hex[] = "0123456789abcdef";
  out += '"';
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20 || c >= 0x80) {
      out += "\\u00";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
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
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals < 0 ? 0 : decimals);
  char* end = res.ptr;
  if (decimals > 0) {
    while (end[-1] == '0') --end;
    if (end[-1] == '.') --end;
  }
  std::string_view t(buf, static_cast<std::size_t>(end - buf));
  if (t == "-0") t = "0";
  out += t;
}

void JsonLinesWriter::key(std::string_view k) {
  records_ += ",\"";
  records_ += k;  // keys are the decoders' own identifiers: no escaping needed
  records_ += "\":";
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
  text("talker", h.talker);
  text("sentence", h.sentence);
  if (h.kind == RecordKind::ais) {
    text("channel", h.channel);
    boolean("own_ship", h.sentence == "VDO");
  }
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
  rejects_ += "}\n";
}

void JsonLinesWriter::integer(std::string_view k, std::int64_t v) {
  key(k);
  char buf[24];
  records_.append(buf, static_cast<std::size_t>(std::to_chars(buf, buf + sizeof buf, v).ptr - buf));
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
  key(k);
  records_ += v ? "true" : "false";
}

void JsonLinesWriter::null(std::string_view k) {
  key(k);
  records_ += "null";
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

}  // namespace guidance::voyage
