// F1 — census transform (SPEC §3). Bit k of the descriptor is the k-th offset
// (row offset outer, column offset inner, centre skipped): 1 iff the
// neighbour is brighter than the centre. Bit k lives in word k / 64, bit k % 64.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/image.hpp"

namespace elas {

class CensusImage {
 public:
  static constexpr int kMaxWords = 3;  // windows up to 13x13: 168 bits

  CensusImage() = default;
  CensusImage(int width, int height, int window);

  int width() const { return width_; }
  int height() const { return height_; }
  int window() const { return window_; }
  int radius() const { return (window_ - 1) / 2; }
  int bits() const { return window_ * window_ - 1; }
  int words() const { return words_; }
  bool interior(int x, int y) const {
    const int r = radius();
    return x >= r && x < width_ - r && y >= r && y < height_ - r;
  }
  // Descriptor words of pixel (x, y); all zero for non-interior pixels
  // (which have no descriptor: callers check interior()).
  const std::uint64_t* at(int x, int y) const { return &data_[index(x, y)]; }
  std::uint64_t* at(int x, int y) { return &data_[index(x, y)]; }

 private:
  std::size_t index(int x, int y) const { return (static_cast<std::size_t>(y) * width_ + x) * words_; }
  int width_ = 0, height_ = 0, window_ = 0, words_ = 0;
  std::vector<std::uint64_t> data_;
};

// threads: 0 = all hardware threads.
CensusImage census_transform(const ImageU8& img, int window, int threads = 1);

inline int hamming(const std::uint64_t* a, const std::uint64_t* b, int words) {
  int n = 0;
  for (int i = 0; i < words; ++i) n += __builtin_popcountll(a[i] ^ b[i]);
  return n;
}

// cost[d] = hamming(a, b - d * words) for d = 0 .. count-1, where b is the
// right descriptor at the same column as a: the costs of one left pixel
// over the disparities, with the word count fixed at compile time.
void hamming_costs(const std::uint64_t* a, const std::uint64_t* b, int words, int count, int* cost);

}  // namespace elas
