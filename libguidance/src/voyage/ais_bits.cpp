// AisBits: six-bit de-armouring and big-endian bit-field reads (ITU-R M.1371, IEC 61162-1 VDM).
#include "guidance/voyage/ais_bits.hpp"

#include <algorithm>

namespace guidance::voyage {

namespace {

constexpr std::size_t kBytes = AisBits::kMaxBits / 8;

}  // namespace

Reject AisBits::append(std::string_view armoured) {
  // Check the whole fragment before touching the buffer, so a rejected fragment is all-or-nothing
  // for the length check (the bits are unusable after an illegal character anyway).
  if (size_ + armoured.size() * 6 > kMaxBits) return Reject::payload_too_long;
  for (const char c : armoured) {
    const int v = dearmour(c);
    if (v < 0) return Reject::illegal_character;
    // Place the 6 bits at bit offset `off` of a 16-bit window starting at byte `idx`. The second
    // byte is written whole so stale bits from an earlier message (or dropped fill bits) never
    // survive past the end; the first byte is cleared when the window starts on a byte boundary.
    const std::size_t idx = size_ >> 3;
    const unsigned off = static_cast<unsigned>(size_ & 7);
    const unsigned w = static_cast<unsigned>(v) << (10 - off);
    const auto hi = static_cast<std::uint8_t>(w >> 8);
    bytes_[idx] = off == 0 ? hi : static_cast<std::uint8_t>(bytes_[idx] | hi);
    if (idx + 1 < kBytes) bytes_[idx + 1] = static_cast<std::uint8_t>(w & 0xFF);
    size_ += 6;
  }
  return Reject::none;
}

std::uint64_t AisBits::u(std::size_t start, std::size_t len) const {
  if (len == 0 || start >= size_) return 0;
  if (len > 64) len = 64;
  // Bits past the end read as 0: read only the bits that exist, then shift them into place.
  const std::size_t have = std::min(len, size_ - start);
  const std::size_t idx = start >> 3;
  const unsigned off = static_cast<unsigned>(start & 7);
  // Big-endian load of the 8 bytes from idx (compilers turn this into one load + bswap).
  std::uint64_t w = 0;
  if (idx + 8 <= kBytes) {
    for (std::size_t i = 0; i < 8; ++i) w = (w << 8) | bytes_[idx + i];
  } else {
    for (std::size_t i = 0; i < 8; ++i) w = (w << 8) | (idx + i < kBytes ? bytes_[idx + i] : 0u);
  }
  w <<= off;
  // A field of up to 64 bits at a bit offset may reach into a 9th byte.
  if (off + have > 64 && idx + 8 < kBytes) w |= static_cast<std::uint64_t>(bytes_[idx + 8]) >> (8 - off);
  const std::uint64_t v = w >> (64 - have);
  return have == len ? v : v << (len - have);
}

std::int64_t AisBits::s(std::size_t start, std::size_t len) const {
  if (len == 0) return 0;
  if (len > 64) len = 64;
  const std::uint64_t v = u(start, len);
  const unsigned shift = static_cast<unsigned>(64 - len);
  // Two's complement sign extension: move the field's top bit to bit 63, shift back arithmetically.
  return static_cast<std::int64_t>(v << shift) >> shift;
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
  std::string out;
  out.reserve((len + 3) / 4);
  for (std::size_t done = 0; done < len; done += 4) {
    const std::size_t n = std::min<std::size_t>(4, len - done);
    // A short last nibble is read left-aligned, i.e. zero-padded on the right.
    const auto nib = static_cast<unsigned>(u(start + done, n) << (4 - n));
    out.push_back(kDigits[nib & 0xF]);
  }
  return out;
}

}  // namespace guidance::voyage
