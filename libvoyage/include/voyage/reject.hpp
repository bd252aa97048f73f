// Why a line, a sentence or a message was not decoded. Two reasons are about whole lines that
// hold no sentence (empty_line, comment: see is_line_outcome); every other reason is the outcome
// of one sentence. The decoder counts them (DecodeSummary::outcomes) and `voyage decode` reports
// the counts. Every reject and skip comes with a non-empty detail saying what was wrong (the
// value found and what was expected), e.g. "checksum given 3A, computed 3B".
#pragma once

#include <cstdint>
#include <string_view>

namespace voyage {

enum class Reject : std::uint8_t {
  none = 0,
  // skipped, not rejected (counted, never an error in strict mode)
  empty_line,          // a line of nothing but blanks (a line outcome, not a sentence)
  comment,             // a line starting with '#' (test files, annotated logs; a line outcome)
  proprietary,         // $P... : recognised and skipped
  // framing
  no_start,            // a non-blank line with no '$', '!' or tag block in it (noise, or a sentence
                       // that lost its start character): counted as one sentence, rejected
  truncated,           // sentence ends before its checksum / required fields
  bad_checksum,        // '*hh' does not match the XOR of the sentence
  missing_checksum,    // no '*hh' (accepted with a warning in lenient mode)
  bad_tag_block,       // tag block not closed or malformed
  bad_address,         // not talker + formatter (2 + 3 characters: talker [A-Z0-9]{2} or "--",
                       // formatter [A-Z0-9]{3}) nor 'P' + a 3-letter maker [A-Z]{3} + [A-Z0-9]*
  wrong_start,         // '!' on a non-encapsulation sentence, '$' on VDM/VDO (strict mode)
  too_long,            // more than max_sentence_length characters (default 1024); as a warning: over
                       // the standard's 82 (with <CR><LF>), decoded and flagged
  // sentence contents
  unknown_sentence,    // a formatter we do not decode
  too_few_fields,      // fewer fields than the formatter needs
  bad_field,           // a field that is not a number, out of range, bad hemisphere, bad time
  // AIS encapsulation
  bad_fragment_field,  // fragment count / number / sequence id / fill bits not valid
  bad_fill_bits,       // fill bits outside 0..5, or empty
  illegal_character,   // payload character outside the six-bit armouring set
  empty_payload,
  orphan_fragment,     // a later fragment without its first, or not matching the one pending
  incomplete_message,  // a multi-fragment message whose remaining fragments never came
  payload_too_long,    // more bits than any AIS message (over our buffer)
  too_short,           // fewer bits than the message type needs
  unknown_type,        // message type 0 or above 27
  // warnings only (a sentence accepted as it is, the count reported)
  lowercase_checksum,  // '*hh' in lower-case hex (the standard says upper case; devices vary)
  count_                // number of reasons (keep last)
};

// Skipped lines are accounted for but are not errors.
// A sentence with a valid frame but a formatter we have no decoder for (GSV, VLW, ...) is skipped
// and counted by type, not rejected: the input is fine, we just do not read it.
constexpr bool is_skip(Reject r) {
  return r == Reject::empty_line || r == Reject::comment || r == Reject::proprietary || r == Reject::unknown_sentence;
}

// Outcomes of a whole line that holds no sentence (blank, comment). They are skips, counted in
// DecodeSummary::outcomes like the others, but they count lines, not sentences: they are not
// part of DecodeSummary::sentences, skipped() or rejected(). (A noise-only line is different:
// it counts as one sentence, rejected no_start.)
constexpr bool is_line_outcome(Reject r) { return r == Reject::empty_line || r == Reject::comment; }

constexpr std::string_view to_string(Reject r) {
  switch (r) {
    case Reject::none: return "none";
    case Reject::empty_line: return "empty_line";
    case Reject::comment: return "comment";
    case Reject::no_start: return "no_start";
    case Reject::truncated: return "truncated";
    case Reject::bad_checksum: return "bad_checksum";
    case Reject::missing_checksum: return "missing_checksum";
    case Reject::bad_tag_block: return "bad_tag_block";
    case Reject::bad_address: return "bad_address";
    case Reject::wrong_start: return "wrong_start";
    case Reject::too_long: return "too_long";
    case Reject::unknown_sentence: return "unknown_sentence";
    case Reject::proprietary: return "proprietary";
    case Reject::too_few_fields: return "too_few_fields";
    case Reject::bad_field: return "bad_field";
    case Reject::bad_fragment_field: return "bad_fragment_field";
    case Reject::bad_fill_bits: return "bad_fill_bits";
    case Reject::illegal_character: return "illegal_character";
    case Reject::empty_payload: return "empty_payload";
    case Reject::orphan_fragment: return "orphan_fragment";
    case Reject::incomplete_message: return "incomplete_message";
    case Reject::payload_too_long: return "payload_too_long";
    case Reject::too_short: return "too_short";
    case Reject::unknown_type: return "unknown_type";
    case Reject::lowercase_checksum: return "lowercase_checksum";
    case Reject::count_: break;
  }
  return "unknown";
}

}  // namespace voyage
