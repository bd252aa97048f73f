// libFuzzer target for the voyage decoding layers (framing, tag blocks, reassembly, AIS, NMEA,
// JSON writer). The first byte picks what the rest is:
//   even: a raw stream of lines, decoded in lenient or strict mode (second bit);
//   odd:  AIS payload characters, wrapped in a correctly checksummed !AIVDM sentence (split into
//         fragments by the third byte) so random bits reach the message decoders.
// Besides the sanitizers' checks it asserts the accounting invariant: every sentence and every
// sentence-less line has exactly one outcome.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "guidance/voyage/json_lines_writer.hpp"
#include "guidance/voyage/voyage_decoder.hpp"

using namespace guidance::voyage;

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
  std::uint64_t sentence_less_lines = 0;
  std::size_t pos = 0;
  while (pos <= in.size()) {
    std::size_t nl = in.find('\n', pos);
    if (nl == std::string_view::npos) nl = in.size();
    const std::uint64_t before = d.summary().sentences;
    d.feed(in.substr(pos, nl - pos));
    if (d.summary().sentences == before) ++sentence_less_lines;
    pos = nl + 1;
  }
  d.finish();
  const DecodeSummary& s = d.summary();
  std::uint64_t outcomes = 0;
  for (std::uint64_t n : s.outcomes) outcomes += n;
  check(s.sentences + sentence_less_lines == s.decoded_sentences + outcomes, "one outcome per sentence");
  // Every record is one line of JSON.
  std::size_t records = 0;
  for (char c : writer.records()) records += c == '\n';
  check(records == s.ais_messages + s.nmea_records, "one JSON line per record");
}

std::string vdm(std::string_view payload, int count, int number, int fill) {
  std::string body = "AIVDM," + std::to_string(count) + "," + std::to_string(number) + ",3,A,";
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
  std::string stream;
  const std::size_t part = payload.size() / static_cast<std::size_t>(fragments) + 1;
  for (int i = 0; i < fragments; ++i) {
    const std::size_t b = std::min(payload.size(), static_cast<std::size_t>(i) * part);
    const std::size_t e = std::min(payload.size(), b + part);
    stream += vdm(std::string_view(payload).substr(b, e - b), fragments, i + 1, i + 1 == fragments ? fill : 0) + "\n";
  }
  decode_stream(stream, (data[0] & 16) != 0);
  return 0;
}
