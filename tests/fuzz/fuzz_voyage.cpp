// libFuzzer target for the voyage decoding layers (framing, tag blocks, reassembly, AIS, NMEA,
// JSON writer). The first byte picks what the rest is:
//   even: a raw stream of lines, decoded in lenient or strict mode (second bit);
//   odd:  AIS payload characters, wrapped in a correctly checksummed !AIVDM sentence (split into
//         fragments by the third byte) so random bits reach the message decoders.
// Besides the sanitizers' checks it asserts the accounting of DecodeSummary after every input:
//   lines     == blank_lines() + comment_lines() + sentence_lines
//   sentences == decoded_sentences + skipped() + rejected()
// and that lines counts every line fed, sentence_lines exactly the lines that added sentences.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "voyage/ais_bits.hpp"
#include "voyage/ais_message.hpp"
#include "voyage/json_lines_writer.hpp"
#include "voyage/voyage_decoder.hpp"

using namespace voyage;

namespace {

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "invariant violated: %s\n", what);
    std::abort();
  }
}

void decode_stream(std::string_view in, bool strict) {
  JsonLinesWriter writer;
  DecoderOptions o;
  o.strict = strict;
  o.fragment_timeout_lines = 8;
  VoyageDecoder d(writer, o);
  std::uint64_t fed = 0, sentence_less_lines = 0;
  std::size_t pos = 0;
  while (pos <= in.size()) {
    std::size_t nl = in.find('\n', pos);
    if (nl == std::string_view::npos) nl = in.size();
    const std::uint64_t before = d.summary().sentences;
    d.feed(in.substr(pos, nl - pos));
    ++fed;
    if (d.summary().sentences == before) ++sentence_less_lines;
    pos = nl + 1;
  }
  d.finish();
  const DecodeSummary& s = d.summary();
  std::uint64_t outcomes = 0;
  for (std::uint64_t n : s.outcomes) outcomes += n;
  check(s.sentences + sentence_less_lines == s.decoded_sentences + outcomes, "one outcome per sentence");
  // The two identities of DecodeSummary's header comment.
  check(s.lines == s.blank_lines() + s.comment_lines() + s.sentence_lines,
        "lines == blank_lines() + comment_lines() + sentence_lines");
  check(s.sentences == s.decoded_sentences + s.skipped() + s.rejected(),
        "sentences == decoded_sentences + skipped() + rejected()");
  // ... and what they count: every line fed, and as sentence lines exactly those that added sentences.
  check(s.lines == fed, "lines == lines fed");
  check(s.sentence_lines == fed - sentence_less_lines, "sentence_lines == lines that added sentences");
  // Every record and every reject is one line of valid JSON.
  auto lines_valid = [](const std::string& text) {
    std::size_t n = 0, pos = 0;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      check(nl != std::string::npos, "JSON lines end with a newline");
      check(nlohmann::json::accept(std::string_view(text).substr(pos, nl - pos)), "every output line is valid JSON");
      pos = nl + 1;
      ++n;
    }
    return n;
  };
  check(lines_valid(writer.records()) == s.ais_messages + s.nmea_records, "one JSON line per record");
  lines_valid(writer.rejects());
}

// The typed accessors the encounter analysis will use, on the same bits.
void typed_access(std::string_view armoured, unsigned fill) {
  AisBits bits;
  if (bits.append(armoured) != Reject::none) return;
  bits.drop_fill(fill);
  CountingSink sink;
  (void)decode_ais(bits, sink, {});
  if (const auto p = position_report(bits)) check(p->mmsi == bits.u(8, 30), "position report MMSI");
  if (const auto st = static_data(bits)) check(st->mmsi == bits.u(8, 30), "static data MMSI");
}

std::string vdm(std::string_view payload, int count, int number, int fill, int seq, char channel) {
  std::string body = "AIVDM," + std::to_string(count) + "," + std::to_string(number) + "," + std::to_string(seq) + "," +
                     channel + ",";
  body.append(payload);
  body += "," + std::to_string(fill);
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char hex[4];
  std::snprintf(hex, sizeof hex, "%02X", x & 0xFF);
  return "!" + body + "*" + hex;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  if ((data[0] & 1) == 0) {
    decode_stream(rest, (data[0] & 2) != 0);
    return 0;
  }
  // Map bytes onto the 64 armouring characters so that the payload always de-armours.
  std::string payload;
  for (char c : rest) {
    const unsigned v = static_cast<unsigned char>(c) & 63;
    payload += static_cast<char>(v < 40 ? v + 48 : v + 56);
  }
  const int fragments = 1 + (data[0] >> 5) % 3;
  const int fill = (data[0] >> 1) % 6;
  typed_access(payload, static_cast<unsigned>(fill));
  // Two copies of the message, on two sequence ids, their fragments interleaved (the second's
  // channel and a short tag block on its first fragment vary with the input).
  const int seq2 = 1 + (size > 1 ? data[1] % 9 : 0);
  const char ch2 = size > 2 && (data[2] & 1) ? 'B' : 'A';
  std::string stream;
  const std::size_t part = payload.size() / static_cast<std::size_t>(fragments) + 1;
  for (int i = 0; i < fragments; ++i) {
    const std::size_t b = std::min(payload.size(), static_cast<std::size_t>(i) * part);
    const std::size_t e = std::min(payload.size(), b + part);
    const std::string_view piece = std::string_view(payload).substr(b, e - b);
    const int f = i + 1 == fragments ? fill : 0;
    stream += vdm(piece, fragments, i + 1, f, 0, 'A') + "\n";
    stream += std::string(i == 0 ? "\\s:X*00\\" : "") + vdm(piece, fragments, i + 1, f, seq2, ch2) + "\n";
  }
  decode_stream(stream, (data[0] & 16) != 0);
  return 0;
}
