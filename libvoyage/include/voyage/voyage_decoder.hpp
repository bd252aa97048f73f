// The decoding pipeline for one input stream: lines -> framed sentences -> AIS fragment
// reassembly -> AIS messages and typed NMEA sentences, written to a RecordSink in input order.
// Every line is blank, a comment, or holds sentences; every sentence ends decoded, skipped
// (proprietary, no decoder for its formatter) or rejected with a reason (see DecodeSummary for
// the exact accounting).
//
// Order: a record is written when its last sentence is read, so records are in the input order
// of their last line (a multi-fragment AIS message comes after the single sentences between its
// fragments). Rejects are reported when they are known: a fragment's `incomplete_message` only
// when its message expires or the input ends, so the rejects stream is sorted by `line` only
// within each kind of outcome.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>

#include "voyage/ais_message.hpp"
#include "voyage/field_sink.hpp"
#include "voyage/nmea_frame.hpp"
#include "voyage/nmea_sentences.hpp"
#include "voyage/reject.hpp"

namespace voyage {

struct DecoderOptions {
  bool strict = false;                      // missing checksum, '$AIVDM', extra AIS bits, odd labels: rejects
  std::uint64_t fragment_timeout_lines = 50;  // a multi-fragment message not complete within this many lines is dropped
  std::size_t max_sentence_length = 1024;   // longer sentences are rejected (too_long)
};

enum class RecordKind : std::uint8_t { ais, nmea };

// What a record carries besides its decoded fields.
struct RecordHeader {
  RecordKind kind = RecordKind::nmea;
  std::span<const std::uint64_t> lines;     // 1-based input lines it came from, in order
  std::string_view talker;                  // "AI", "GP", "02", "--"
  std::string_view sentence;                // formatter: "VDM", "VDO", "GGA"
  std::string_view channel;                 // AIS radio channel as sent ("A", "B", "1", "")
  const TagBlock* tag = nullptr;            // tag block of the (first) sentence, if any
  std::string_view log_time;                // a logger's time stamp in front of the sentence, if any
  Reject warning = Reject::none;            // accepted in lenient mode only: missing_checksum, wrong_start
};

// Longest `RejectEvent::text`: the offending text is cut to its first kMaxRejectText bytes (a
// real sentence, even an AIS one with a tag block, fits), so that the rejects written for any
// input, random bytes included, stay in proportion to it: every input byte is echoed at most
// once (the pieces of a line do not overlap), and a long piece only up to the cap.
inline constexpr std::size_t kMaxRejectText = 200;

struct RejectEvent {
  std::uint64_t line = 0;                   // 1-based input line
  Reject reason = Reject::none;             // also the skip reasons (empty_line, comment, proprietary)
  std::string_view detail;                  // what was wrong, never empty: e.g. "checksum given 3A,
                                            // computed 3B", the field and value that failed
  std::string_view text;                    // the offending text, at most kMaxRejectText bytes: the
                                            // sentence as it stands in the line (tag block, sentence,
                                            // trailer; not the noise or log stamp in front of it), or
                                            // the whole trimmed line for a line without a sentence
  std::size_t text_length = 0;              // the offending text's full length in bytes; larger than
                                            // text.size() when the text was cut
  bool text_truncated() const { return text.size() < text_length; }
};

// Receives the records; FieldSink calls come between begin_record and end_record (or
// cancel_record, after which the record must vanish).
class RecordSink : public FieldSink {
public:
  virtual void begin_record(const RecordHeader& header) = 0;
  virtual void end_record() = 0;
  virtual void cancel_record() = 0;
  virtual void rejected(const RejectEvent&) {}  // rejects and skips, in input order
};

// Where DecodeSummary::first_time / last_time come from.
enum class TimeSource : std::uint8_t {
  none,       // no time in the input
  sentences,  // UTC date-times carried by the data: RMC (unless void) / ZDA `utc`, tag block c:
  logger,     // the file has none of those: the logger's stamps in front of the sentences
};

constexpr std::string_view to_string(TimeSource t) {
  switch (t) {
    case TimeSource::sentences: return "sentences";
    case TimeSource::logger: return "logger";
    case TimeSource::none: break;
  }
  return "none";
}

// Counts of one decoded stream. The accounting is exact, by two identities (the tests check them
// on every corpus file they read and on synthetic input; the fuzz target on random input):
//
//   lines     == blank_lines() + comment_lines() + sentence_lines
//   sentences == decoded_sentences + skipped() + rejected()
//
// A line is blank, a comment ('#' first), or holds sentences. A sentence is one candidate found
// in a line: from a '$' or '!' start character or a tag block to the next one, so a line may hold
// several ("$HEHDT...*2B$TIROT...*17" is two); a non-blank line with no start character at all
// (noise, or a sentence that lost its '$') counts as one sentence, rejected no_start. A lone '$'
// in front of another ("$$HEHDT") is not a sentence. Each sentence has exactly one outcome:
// decoded (it ended in a record; every fragment of a reassembled AIS message counts), skipped
// (outcomes[proprietary], outcomes[unknown_sentence]) or rejected (every other reason, each
// fragment of an incomplete message included). outcomes[empty_line] and outcomes[comment] count
// lines, not sentences.
//
// Time span: first_time / last_time are the earliest and latest time of ONE source (time_source):
// the UTC date-times the data carries (`utc` of decoded RMC and ZDA records, tag block `c:` of
// decoded sentences with a good checksum, within 1980-2100) when the input has any, otherwise
// the logger's stamps (an ISO time in front of a well-framed sentence, whatever its outcome). A
// void RMC (status V) does not count: receivers without a fix send their clock's guess
// (1980-01-01). The logger's span is always given on its own too (first_log_time /
// last_log_time), so a file with both shows both, never one mixed span (the s330 log once gave
// an RMC time as first and a logger stamp as last). Times compare by value ("00Z" before
// "00.16Z" before "00.285000Z"), and are kept as written.
struct DecodeSummary {
  std::uint64_t lines = 0;                   // input lines read
  std::uint64_t sentence_lines = 0;          // lines holding at least one sentence (a noise-only line
                                             // holds one: its no_start)
  std::uint64_t sentences = 0;               // sentences found (see above; a line may hold several)
  std::uint64_t decoded_sentences = 0;       // sentences that ended in a record (AIS fragments included)
  std::uint64_t ais_messages = 0;            // AIS records (after reassembly)
  std::uint64_t nmea_records = 0;            // NMEA records
  std::array<std::uint64_t, static_cast<std::size_t>(Reject::count_)> outcomes{};  // per reject / skip reason
  std::array<std::uint64_t, static_cast<std::size_t>(Reject::count_)> warnings{};  // accepted with a warning
  std::uint64_t tag_block_checksum_bad = 0;  // sentences decoded whose tag block failed its checksum
  // Address ("GPRMC", "AIVDM", "PSXN") -> sentences, for well-framed sentences only: the checksum
  // holds (or, lenient, is missing) and the address field is valid (see Reject::bad_address).
  std::vector<std::pair<std::string, std::uint64_t>> sentence_types;
  std::array<std::uint64_t, 28> ais_types{};  // AIS records per message type
  std::unordered_set<std::uint32_t> mmsis;   // MMSIs seen in AIS records
  std::uint64_t own_ship_messages = 0;       // AIS records from VDO
  std::string first_time, last_time;         // ISO 8601 UTC, from time_source only (see above)
  TimeSource time_source = TimeSource::none;
  std::string first_log_time, last_log_time;  // the logger's stamps' span (empty: no stamps)

  std::uint64_t rejected() const;            // sentences rejected
  std::uint64_t skipped() const;             // sentences skipped (proprietary, no decoder)
  std::uint64_t blank_lines() const { return outcomes[static_cast<std::size_t>(Reject::empty_line)]; }
  std::uint64_t comment_lines() const { return outcomes[static_cast<std::size_t>(Reject::comment)]; }
};

class VoyageDecoder {
public:
  explicit VoyageDecoder(RecordSink& sink, DecoderOptions options = {});
  ~VoyageDecoder();
  VoyageDecoder(const VoyageDecoder&) = delete;
  VoyageDecoder& operator=(const VoyageDecoder&) = delete;

  // One input line (with or without its CR/LF). Line numbers count from 1 per decoder.
  void feed(std::string_view line);
  // End of input: multi-fragment messages still pending are rejected as incomplete.
  void finish();
  const DecodeSummary& summary() const { return summary_; }

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  DecodeSummary summary_;
};

// Feeds a whole text (a log in memory) line by line, then finish(): what every reader of a file does.
inline void feed_text(VoyageDecoder& decoder, std::string_view text) {
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos) nl = text.size();
    decoder.feed(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  decoder.finish();
}

}  // namespace voyage
