// Bit access helpers for verilated signals wider than 64 bits (VlWide: an
// array of 32-bit words, least significant first) and for plain integers.
#pragma once

#include <cstdint>

namespace elas::verif {

template <class W>
inline void set_bits(W& w, int lsb, int width, std::uint64_t value) {
  for (int i = 0; i < width; ++i) {
    const int b = lsb + i;
    const std::uint32_t m = 1u << (b & 31);
    if ((value >> i) & 1)
      w[b >> 5] |= m;
    else
      w[b >> 5] &= ~m;
  }
}

template <class W>
inline std::uint64_t get_bits(const W& w, int lsb, int width) {
  std::uint64_t v = 0;
  for (int i = 0; i < width; ++i) {
    const int b = lsb + i;
    v |= static_cast<std::uint64_t>((w[b >> 5] >> (b & 31)) & 1u) << i;
  }
  return v;
}

}  // namespace elas::verif
