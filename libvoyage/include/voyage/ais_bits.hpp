// An AIS payload as bits: de-armoured from the six-bit characters of one or more VDM/VDO
// fragments, read as unsigned or two's-complement fields and as six-bit text (ITU-R M.1371).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "voyage/reject.hpp"

namespace voyage {

class AisBits {
public:
  // Longest payload kept: 5 slots are 1 008 bits; over-long real payloads are a few characters more.
  static constexpr std::size_t kMaxBits = 2048;

  // Appends the six-bit characters of one fragment ('0'..'W', '`'..'w'). Returns
  // illegal_character or payload_too_long (the bits are then unusable), else none.
  Reject append(std::string_view armoured);
  // Drops `fill` bits from the end (the last fragment's fill bits, 0..5).
  void drop_fill(unsigned fill) { size_ = fill > size_ ? 0 : size_ - fill; }
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  // Unsigned field of `len` <= 64 bits at `start`; bits past the end read as 0. Inline: the
  // decoders call it with constant offsets some fifty times per message.
  std::uint64_t u(std::size_t start, std::size_t len) const {
    if (len == 0 || start >= size_) return 0;
    if (len > 64) len = 64;
    const std::size_t have = len < size_ - start ? len : size_ - start;  // bits that exist
    const std::size_t idx = start >> 3;
    const unsigned off = static_cast<unsigned>(start & 7);
    std::uint64_t w = 0;  // big-endian load of 8 bytes (the buffer has 8 spare bytes at its end)
    for (std::size_t i = 0; i < 8; ++i) w = (w << 8) | bytes_[idx + i];
    w <<= off;
    if (off + have > 64) w |= static_cast<std::uint64_t>(bytes_[idx + 8]) >> (8 - off);  // a 9th byte
    const std::uint64_t v = w >> (64 - have);
    return have == len ? v : v << (len - have);
  }
  // Signed (two's complement) field.
  std::int64_t s(std::size_t start, std::size_t len) const {
    if (len == 0) return 0;
    if (len > 64) len = 64;
    const unsigned shift = static_cast<unsigned>(64 - len);
    return static_cast<std::int64_t>(u(start, len) << shift) >> shift;
  }
  bool flag(std::size_t start) const { return u(start, 1) != 0; }
  // `nchars` six-bit characters from `start`; padding removed as gpsd does: the text ends at the
  // first '@', then trailing blanks are dropped.
  std::string text(std::size_t start, std::size_t nchars) const;
  // `len` bits from `start` as lower-case hex (gpsd's unscaled form of binary payloads), whole
  // nibbles, the last one zero-padded.
  std::string hex(std::size_t start, std::size_t len) const;

private:
  std::array<std::uint8_t, kMaxBits / 8 + 9> bytes_{};  // + 9: u() may load past the last bit
  std::size_t size_ = 0;
};

// The six-bit value of an armouring character, or -1 when it is not one.
constexpr int dearmour(char c) {
  const int v = static_cast<unsigned char>(c);
  if (v < 48 || v > 119 || (v > 87 && v < 96)) return -1;
  int x = v - 48;
  if (x > 40) x -= 8;
  return x;
}

// ITU-R M.1371 six-bit ASCII: 0..31 -> '@'..'_', 32..63 -> ' '..'?'.
constexpr char sixbit_char(unsigned v) {
  return v < 32 ? static_cast<char>(v + 64) : static_cast<char>(v);
}

}  // namespace voyage
