// The decoding pipeline (see voyage_decoder.hpp).
#include "guidance/voyage/voyage_decoder.hpp"

#include <algorithm>
#include <charconv>
#include <ctime>

#include "guidance/voyage/ais_bits.hpp"

namespace guidance::voyage {

namespace {

constexpr std::size_t idx(Reject r) { return static_cast<std::size_t>(r); }

// A multi-fragment AIS message waiting for its next fragment. The key is what the standard
// says identifies it: sentence (VDM/VDO), fragment count, sequence id and channel.
struct Pending {
  std::string formatter, seq, channel, talker, log_time;
  unsigned count = 0, next = 0;
  std::string payload;
  std::vector<std::uint64_t> lines;
  std::vector<std::string> texts;  // the fragments' lines, for the rejects report if it never completes
  std::uint64_t last_line = 0;  // line of the latest fragment (the time-out counts from it)
  bool has_tag = false;
  std::string tag_text;  // the first fragment's tag block, parsed again when the message is emitted
  Reject warning = Reject::none;
};

bool digits_only(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// A time stamp a logger wrote in front of the sentence ("2014-08-01T00:00:00.285000Z ...").
bool looks_like_time(std::string_view p) {
  return p.size() >= 19 && digits_only(p.substr(0, 4)) && p[4] == '-' && p[7] == '-' && (p[10] == 'T' || p[10] == ' ');
}

std::string iso_from_unix(std::int64_t t) {
  const std::time_t tt = static_cast<std::time_t>(t);
  std::tm tm{};
  if (!gmtime_r(&tt, &tm)) return {};
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// Watches the fields of an NMEA record for its UTC time, forwarding everything.
class TimeWatch final : public FieldSink {
public:
  TimeWatch(FieldSink& next, std::string* utc) : next_(next), utc_(utc) {}
  void integer(std::string_view k, std::int64_t v) override { next_.integer(k, v); }
  void real(std::string_view k, double v, int d) override { next_.real(k, v, d); }
  void text(std::string_view k, std::string_view v) override {
    if (k == "utc") utc_->assign(v);
    next_.text(k, v);
  }
  void boolean(std::string_view k, bool v) override { next_.boolean(k, v); }
  void null(std::string_view k) override { next_.null(k); }
  void text_list(std::string_view k, std::span<const std::string_view> v) override { next_.text_list(k, v); }

private:
  FieldSink& next_;
  std::string* utc_;
};

}  // namespace

std::uint64_t DecodeSummary::rejected() const {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < outcomes.size(); ++i)
    if (!is_skip(static_cast<Reject>(i))) n += outcomes[i];
  return n;
}

std::uint64_t DecodeSummary::skipped() const {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < outcomes.size(); ++i)
    if (is_skip(static_cast<Reject>(i))) n += outcomes[i];
  return n;
}

// Bounds that keep memory and time linear on adversarial input.
constexpr std::size_t kMaxPending = 1000;   // multi-fragment messages waiting at once
constexpr std::size_t kMaxKeptText = 2048;  // characters of a pending fragment's line kept for the rejects report
constexpr std::size_t kMaxTypes = 256;      // distinct sentence addresses tallied; the rest count as "(other)"

struct VoyageDecoder::Impl {
  RecordSink& sink;
  DecoderOptions options;
  DecodeSummary& summary;
  FrameOptions frame;
  AisDecodeOptions ais;
  NmeaDecodeOptions nmea;
  std::vector<Pending> pending;
  std::uint64_t line_no = 0;
  std::string_view line_text;
  AisBits bits;
  Sentence scratch;
  std::string detail, utc;
  std::size_t last_type = 0;  // cache for the sentence-type tally

  Impl(RecordSink& s, DecoderOptions o, DecodeSummary& sum) : sink(s), options(o), summary(sum) {
    frame.strict = o.strict;
    frame.max_length = o.max_sentence_length;
    ais.strict = o.strict;
    nmea.strict = o.strict;
  }

  // A tag block's time counts for the time span only when its checksum holds and it lies in
  // 1980-2100 (an unchecked c: field once gave a span to the year 3170843).
  void note_tag(const TagBlock& tag) {
    if (!tag.present) return;
    if (!tag.checksum_ok) ++summary.tag_block_checksum_bad;
    else if (tag.unix_time_s && *tag.unix_time_s >= 315532800 && *tag.unix_time_s < 4102444800)
      note_time(iso_from_unix(*tag.unix_time_s));
  }

  void note_time(std::string_view iso) {
    if (iso.empty()) return;
    if (summary.first_time.empty() || iso < summary.first_time) summary.first_time.assign(iso);
    if (summary.last_time.empty() || iso > summary.last_time) summary.last_time.assign(iso);
  }

  void outcome(std::uint64_t line, Reject r, std::string_view why = {}) { outcome(line, r, why, line_text); }
  void outcome(std::uint64_t line, Reject r, std::string_view why, std::string_view text) {
    ++summary.outcomes[idx(r)];
    sink.rejected({line, r, why, text});
  }
  void outcome_all(const Pending& p, Reject r, std::string_view why) {
    for (std::size_t i = 0; i < p.lines.size(); ++i) outcome(p.lines[i], r, why, p.texts[i]);
  }

  void tally(std::string_view address) {
    auto& t = summary.sentence_types;
    if (last_type < t.size() && t[last_type].first == address) {
      ++t[last_type].second;
      return;
    }
    for (std::size_t i = 0; i < t.size(); ++i)
      if (t[i].first == address) {
        ++t[i].second;
        last_type = i;
        return;
      }
    if (t.size() >= kMaxTypes) address = "(other)";  // a flood of distinct addresses stays linear
    if (!t.empty() && t.back().first == address) {
      ++t.back().second;
      last_type = t.size() - 1;
      return;
    }
    t.emplace_back(std::string(address), 1);
    last_type = t.size() - 1;
  }

  void expire(bool all) {
    for (std::size_t i = 0; i < pending.size();) {
      if (all || line_no - pending[i].last_line > options.fragment_timeout_lines) {
        outcome_all(pending[i], Reject::incomplete_message, "fragments missing");
        pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
      } else {
        ++i;
      }
    }
  }

  void feed(std::string_view raw) {
    ++line_no;
    ++summary.lines;
    line_text = trim(raw);
    if (!pending.empty()) expire(false);
    if (line_text.empty()) return outcome(line_no, Reject::empty_line);
    if (line_text[0] == '#') return outcome(line_no, Reject::comment);
    LinePiece pieces[16];
    std::string_view rest = line_text;
    bool any = false;
    while (!rest.empty()) {  // more than 16 sentences on a line: split the rest again
      const std::size_t n = split_line(rest, pieces, 16, &rest);
      any = any || n > 0;
      for (std::size_t i = 0; i < n; ++i) sentence(pieces[i]);
    }
    if (!any) return outcome(line_no, Reject::no_start, "no '$' or '!' in the line");
  }

  void sentence(const LinePiece& piece) {
    ++summary.sentences;
    Sentence& s = scratch;  // reused: frame_sentence resets it without clearing its 128 field views
    Reject warning = Reject::none;
    detail.clear();
    const Reject fr = frame_sentence(piece, frame, s, &warning, &detail);
    if (fr != Reject::none) return outcome(line_no, fr, detail);
    tally(s.address);
    if (s.proprietary) return outcome(line_no, Reject::proprietary);
    const std::string_view log_time = looks_like_time(piece.prefix) ? piece.prefix : std::string_view{};
    if (s.formatter == "VDM" || s.formatter == "VDO") return ais_fragment(s, warning, log_time);
    if (s.start == '!') {
      if (s.formatter == "TTD") return encapsulated_framing_only(s, warning, log_time);
      return outcome(line_no, Reject::unknown_sentence, "encapsulation sentence without a decoder");
    }
    if (!is_known_formatter(s.formatter)) return outcome(line_no, Reject::unknown_sentence);
    const std::uint64_t lines[1] = {line_no};
    sink.begin_record(nmea_header(s, lines, log_time, warning));
    utc.clear();
    TimeWatch watch(sink, &utc);
    detail.clear();
    const Reject r = decode_nmea_sentence(s.formatter, {s.fields.data(), s.field_count}, watch, &detail, nmea);
    if (r != Reject::none) {
      sink.cancel_record();
      return outcome(line_no, r, detail);
    }
    sink.end_record();
    accepted(s, warning, log_time);
    note_time(utc);
    ++summary.nmea_records;
  }

  static RecordHeader nmea_header(const Sentence& s, std::span<const std::uint64_t> lines, std::string_view log_time,
                                  Reject warning) {
    RecordHeader h;
    h.kind = RecordKind::nmea;
    h.lines = lines;
    h.talker = s.talker;
    h.sentence = s.formatter;
    h.tag = s.tag.present ? &s.tag : nullptr;
    h.log_time = log_time;
    h.warning = warning;
    return h;
  }

  void accepted(const Sentence& s, Reject warning, std::string_view log_time) {
    ++summary.decoded_sentences;
    if (warning != Reject::none) ++summary.warnings[idx(warning)];
    if (s.checksum == Checksum::ok_lowercase) ++summary.warnings[idx(Reject::lowercase_checksum)];
    note_tag(s.tag);
    if (!log_time.empty()) note_time(log_time);
  }

  // TTD (tracked target data): framing only; its payload has no decoder here.
  void encapsulated_framing_only(const Sentence& s, Reject warning, std::string_view log_time) {
    if (s.field_count < 5) return outcome(line_no, Reject::too_few_fields);
    const std::uint64_t lines[1] = {line_no};
    sink.begin_record(nmea_header(s, lines, log_time, warning));
    auto num = [&](std::string_view key, std::string_view v) {
      int x = 0;
      const auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
      if (ec == std::errc() && p == v.data() + v.size()) sink.integer(key, x);
      else sink.null(key);
    };
    num("total_sentences", s.fields[0]);
    num("sentence_number", s.fields[1]);
    num("sequence_id", s.fields[2]);
    sink.text("payload", s.fields[3]);
    num("fill_bits", s.fields[4]);
    sink.end_record();
    accepted(s, warning, log_time);
    ++summary.nmea_records;
  }

  void ais_fragment(const Sentence& s, Reject warning, std::string_view log_time) {
    if (s.field_count < 6) return outcome(line_no, Reject::too_few_fields, "VDM/VDO needs 6 fields");
    const std::string_view count_f = s.fields[0], number_f = s.fields[1], seq = s.fields[2], channel = s.fields[3],
                           payload = s.fields[4], fill_f = s.fields[5];
    if (count_f.size() != 1 || number_f.size() != 1 || !digits_only(count_f) || !digits_only(number_f))
      return outcome(line_no, Reject::bad_fragment_field, "fragment count/number not a digit 1-9");
    const unsigned count = static_cast<unsigned>(count_f[0] - '0'), number = static_cast<unsigned>(number_f[0] - '0');
    if (count == 0 || number == 0 || number > count)
      return outcome(line_no, Reject::bad_fragment_field, "fragment number outside 1..count");
    if (!seq.empty() && !digits_only(seq)) return outcome(line_no, Reject::bad_fragment_field, "sequence id not a number");
    if (fill_f.size() != 1 || fill_f[0] < '0' || fill_f[0] > '5')
      return outcome(line_no, Reject::bad_fill_bits, "fill bits not a digit 0-5");
    const unsigned fill = static_cast<unsigned>(fill_f[0] - '0');
    if (payload.empty()) return outcome(line_no, Reject::empty_payload);
    for (char c : payload)
      if (dearmour(c) < 0) return outcome(line_no, Reject::illegal_character, "payload character outside the six-bit set");

    if (count == 1) {
      bits.clear();
      if (const Reject r = bits.append(payload); r != Reject::none) return outcome(line_no, r);
      bits.drop_fill(fill);
      const std::uint64_t lines[1] = {line_no};
      const Reject r = emit_ais(s.talker, s.formatter, channel, lines, s.tag.present ? &s.tag : nullptr, log_time, warning);
      if (r != Reject::none) return outcome(line_no, r, detail);
      accepted(s, warning, log_time);
      return;
    }
    auto same_key = [&](const Pending& p) {
      return p.formatter == s.formatter && p.count == count && p.seq == seq && p.channel == channel;
    };
    auto it = std::find_if(pending.begin(), pending.end(), same_key);
    // Only the last fragment may end inside a character (checked after the key, so that a
    // fragment of another message is reported as an orphan first).
    const char* inner_fill = "fill bits on a fragment that is not the last";
    if (number == 1) {
      if (fill != 0) return outcome(line_no, Reject::bad_fill_bits, inner_fill);
      if (it != pending.end()) {  // the key is reused before the old message completed: that one is lost
        outcome_all(*it, Reject::incomplete_message, "sequence id reused before completion");
        pending.erase(it);
      }
      if (pending.size() >= kMaxPending) {  // a stream of first fragments only: drop the oldest
        outcome_all(pending.front(), Reject::incomplete_message, "too many messages pending");
        pending.erase(pending.begin());
      }
      Pending p;
      p.formatter = s.formatter;
      p.seq = seq;
      p.channel = channel;
      p.talker = s.talker;
      p.log_time = log_time;
      p.count = count;
      p.next = 2;
      p.payload = payload;
      p.lines = {line_no};
      p.texts = {std::string(line_text.substr(0, kMaxKeptText))};
      p.last_line = line_no;
      p.warning = warning;
      p.has_tag = s.tag.present;
      if (s.tag.present) p.tag_text = s.tag.text;
      pending.push_back(std::move(p));
      accepted_fragment_pending(s, warning);
      return;
    }
    if (it == pending.end() || it->next != number)
      return outcome(line_no, Reject::orphan_fragment, "no pending first fragment with this count, sequence id and channel");
    if (number < count && fill != 0) return outcome(line_no, Reject::bad_fill_bits, inner_fill);
    it->payload.append(payload);
    it->lines.push_back(line_no);
    it->texts.emplace_back(line_text.substr(0, kMaxKeptText));
    it->last_line = line_no;
    ++it->next;
    accepted_fragment_pending(s, warning);
    if (number < count) return;
    Pending done = std::move(*it);
    pending.erase(it);
    bits.clear();
    if (const Reject r = bits.append(done.payload); r != Reject::none) return outcome_all(done, r, "");
    bits.drop_fill(fill);
    // The tag block is parsed from the message's own copy: views into a moved string would dangle.
    const TagBlock tag = done.has_tag ? parse_tag_block(done.tag_text) : TagBlock{};
    const Reject r = emit_ais(done.talker, done.formatter, done.channel, done.lines, done.has_tag ? &tag : nullptr,
                              done.log_time, done.warning);
    if (r != Reject::none) return outcome_all(done, r, detail);
    summary.decoded_sentences += done.lines.size();
    note_tag(tag);
    if (!done.log_time.empty()) note_time(done.log_time);
  }

  // Warnings are counted per sentence when the sentence is read; the outcome when the message ends.
  void accepted_fragment_pending(const Sentence& s, Reject warning) {
    if (warning != Reject::none) ++summary.warnings[idx(warning)];
    if (s.checksum == Checksum::ok_lowercase) ++summary.warnings[idx(Reject::lowercase_checksum)];
  }

  Reject emit_ais(std::string_view talker, std::string_view formatter, std::string_view channel,
                  std::span<const std::uint64_t> lines, const TagBlock* tag, std::string_view log_time, Reject warning) {
    RecordHeader h;
    h.kind = RecordKind::ais;
    h.lines = lines;
    h.talker = talker;
    h.sentence = formatter;
    h.channel = channel;
    h.tag = tag;
    h.log_time = log_time;
    h.warning = warning;
    // A class A report cut short (163 of 168 bits, seen in the wild) decodes with its radio state
    // null; the record says so (malformed.nmea M06: "decode with warning").
    const std::uint64_t msg_type = bits.u(0, 6);
    const bool short_class_a = msg_type >= 1 && msg_type <= 3 && bits.size() < 168;
    if (short_class_a && h.warning == Reject::none) h.warning = Reject::too_short;
    sink.begin_record(h);
    const Reject r = decode_ais(bits, sink, ais);
    if (r != Reject::none) {
      sink.cancel_record();
      detail = "type " + std::to_string(bits.u(0, 6)) + ", " + std::to_string(bits.size()) + " bits";
      return r;
    }
    sink.end_record();
    if (short_class_a) ++summary.warnings[idx(Reject::too_short)];
    ++summary.ais_messages;
    const std::uint64_t type = bits.u(0, 6);
    if (type < summary.ais_types.size()) ++summary.ais_types[type];
    summary.mmsis.insert(static_cast<std::uint32_t>(bits.u(8, 30)));
    if (formatter == "VDO") ++summary.own_ship_messages;
    return Reject::none;
  }
};

VoyageDecoder::VoyageDecoder(RecordSink& sink, DecoderOptions options)
    : impl_(std::make_unique<Impl>(sink, options, summary_)) {}
VoyageDecoder::~VoyageDecoder() = default;

void VoyageDecoder::feed(std::string_view line) { impl_->feed(line); }

void VoyageDecoder::finish() { impl_->expire(true); }

}  // namespace guidance::voyage
