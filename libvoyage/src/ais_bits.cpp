// AisBits: six-bit de-armouring and big-endian bit-field reads (ITU-R M.1371, IEC 61162-1 VDM).
#include "voyage/ais_bits.hpp"

#include <algorithm>

namespace voyage {

namespace {
// dearmour() as a table: -1 for characters outside the armouring set.
constexpr std::array<std::int8_t, 256> make_table() {
  std::array<std::int8_t, 256> t{};
  for (int c = 0; c < 256; ++c) t[static_cast<std::size_t>(c)] = static_cast<std::int8_t>(dearmour(static_cast<char>(c)));
  return t;
}
constexpr std::array<std::int8_t, 256> kSixbit = make_table();
}  // namespace

Reject AisBits::append(std::string_view armoured) {
  // All-or-nothing for the length check; after an illegal character the bits are unusable anyway.
  if (size_ + armoured.size() * 6 > kMaxBits) return Reject::payload_too_long;
  // Accumulate six bits per character and store whole bytes; a partly filled last byte of an
  // earlier fragment is taken back into the accumulator first.
  std::size_t idx = size_ >> 3;
  unsigned nbits = static_cast<unsigned>(size_ & 7);
  std::uint32_t acc = nbits ? static_cast<std::uint32_t>(bytes_[idx] >> (8 - nbits)) : 0u;
  for (const char c : armoured) {
    const int v = kSixbit[static_cast<unsigned char>(c)];
    if (v < 0) return Reject::illegal_character;
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    nbits += 6;
    if (nbits >= 8) {
      nbits -= 8;
      bytes_[idx++] = static_cast<std::uint8_t>(acc >> nbits);
    }
  }
  if (nbits) bytes_[idx] = static_cast<std::uint8_t>(acc << (8 - nbits));  // left-aligned, zero-filled
  size_ += armoured.size() * 6;
  return Reject::none;
}

std::string AisBits::text(std::size_t start, std::size_t nchars) const {
  std::string out;
  out.reserve(nchars);
  for (std::size_t i = 0; i < nchars; ++i) {
    const auto v = static_cast<unsigned>(u(start + 6 * i, 6));
    // gpsd's convention: '@' (0) is padding and ends the text, also when more characters follow.
    if (v == 0) break;
    out.push_back(sixbit_char(v));
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string AisBits::hex(std::size_t start, std::size_t len) const {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out((len + 3) / 4, '0');
  std::size_t i = 0, done = 0;
  for (; done + 8 <= len; done += 8) {  // two digits per byte-sized read
    const auto b = static_cast<unsigned>(u(start + done, 8));
    out[i++] = kDigits[b >> 4];
    out[i++] = kDigits[b & 15];
  }
  if (done < len) {  // a short last nibble is read left-aligned, i.e. zero-padded on the right
    const std::size_t n = std::min<std::size_t>(4, len - done);
    out[i++] = kDigits[(u(start + done, n) << (4 - n)) & 15];
    done += n;
    if (done < len) out[i++] = kDigits[(u(start + done, len - done) << (4 - (len - done))) & 15];
  }
  return out;
}

}  // namespace voyage
