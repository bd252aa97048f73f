// The decoding pipeline for one input stream: lines -> framed sentences -> AIS fragment
// reassembly -> AIS messages and typed NMEA sentences, written to a RecordSink in input order.
// Every sentence ends decoded, skipped (blank, comment, proprietary, no decoder for its
// formatter) or rejected with a reason, and the summary counts each outcome.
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

#include "guidance/voyage/ais_message.hpp"
#include "guidance/voyage/field_sink.hpp"
#include "guidance/voyage/nmea_frame.hpp"
#include "guidance/voyage/nmea_sentences.hpp"
#include "guidance/voyage/reject.hpp"

namespace guidance::voyage {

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

struct RejectEvent {
  std::uint64_t line = 0;                   // 1-based input line
  Reject reason = Reject::none;             // also the skip reasons (empty_line, comment, proprietary)
  std::string_view detail;                  // e.g. the field and value that failed
  std::string_view text;                    // the input line (trimmed)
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

struct DecodeSummary {
  std::uint64_t lines = 0;                   // input lines read
  std::uint64_t sentences = 0;               // sentences found (a line may hold several, or none)
  std::uint64_t decoded_sentences = 0;       // sentences that ended in a record (AIS fragments included)
  std::uint64_t ais_messages = 0;            // AIS records (after reassembly)
  std::uint64_t nmea_records = 0;            // NMEA records
  std::array<std::uint64_t, static_cast<std::size_t>(Reject::count_)> outcomes{};  // per reject / skip reason
  std::array<std::uint64_t, static_cast<std::size_t>(Reject::count_)> warnings{};  // accepted with a warning
  std::uint64_t tag_block_checksum_bad = 0;  // sentences decoded whose tag block failed its checksum
  std::vector<std::pair<std::string, std::uint64_t>> sentence_types;  // address ("GPRMC", "AIVDM") -> sentences
  std::array<std::uint64_t, 28> ais_types{};  // AIS records per message type
  std::unordered_set<std::uint32_t> mmsis;   // MMSIs seen in AIS records
  std::uint64_t own_ship_messages = 0;       // AIS records from VDO
  std::string first_time, last_time;         // ISO 8601 UTC from RMC/ZDA, tag blocks and logger stamps

  std::uint64_t rejected() const;            // outcomes that are not skips
  std::uint64_t skipped() const;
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

}  // namespace guidance::voyage
