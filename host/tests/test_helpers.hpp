// Small helpers shared by the reference-model tests: deterministic random
// textures, shifted stereo pairs, and crafted census descriptors whose
// Hamming distances are chosen by the test.
#pragma once

#include <cstdint>
#include <random>

#include "elas/census.hpp"
#include "elas/image.hpp"

namespace elas_test {

// Uniform 8-bit noise, fixed seed.
inline elas::ImageU8 random_image(int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> u(0, 255);
  elas::ImageU8 img(w, h);
  for (auto& v : img.px) v = static_cast<std::uint8_t>(u(rng));
  return img;
}

// A pair with left(x, y) = right(x - k, y) for every x >= k: both are cut
// from one random texture of width w + k (left = texture, right = texture
// shifted left by k).
struct Pair {
  elas::ImageU8 left, right;
};
inline Pair shifted_pair(int w, int h, int k, unsigned seed) {
  const elas::ImageU8 tex = random_image(w + k, h, seed);
  Pair p{elas::ImageU8(w, h), elas::ImageU8(w, h)};
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      p.left.at(x, y) = tex.at(x, y);
      p.right.at(x, y) = tex.at(x + k, y);
    }
  return p;
}

// Writes a descriptor whose bits first..first+n-1 are 1 and all others 0, so
// the Hamming distance between two such descriptors is easy to hand-compute
// (e.g. bits(0, n) against the zero descriptor costs n).
inline void set_bits(elas::CensusImage& c, int x, int y, int first, int n) {
  std::uint64_t* w = c.at(x, y);
  for (int i = 0; i < c.words(); ++i) w[i] = 0;
  for (int b = first; b < first + n; ++b) w[b >> 6] |= std::uint64_t{1} << (b & 63);
}

}  // namespace elas_test
