#include "elas/census.hpp"

#include <stdexcept>
#include <string>

#include "elas/parallel.hpp"

namespace elas {

CensusImage::CensusImage(int width, int height, int window)
    : width_(width), height_(height), window_(window), words_((window * window - 1 + 63) / 64) {
  if (window < 3 || window % 2 == 0 || words_ > kMaxWords)
    throw std::invalid_argument("census window " + std::to_string(window) + " must be odd, 3..13");
  data_.assign(static_cast<std::size_t>(width) * height * words_, 0);
}

namespace {
template <int Words>
void hamming_costs_n(const std::uint64_t* a, const std::uint64_t* b, int count, int* cost) {
  std::uint64_t av[Words];
  for (int i = 0; i < Words; ++i) av[i] = a[i];
  for (int d = 0; d < count; ++d) {
    const std::uint64_t* bd = b - static_cast<std::ptrdiff_t>(d) * Words;
    int n = 0;
    for (int i = 0; i < Words; ++i) n += __builtin_popcountll(av[i] ^ bd[i]);
    cost[d] = n;
  }
}
}  // namespace

void hamming_costs(const std::uint64_t* a, const std::uint64_t* b, int words, int count, int* cost) {
  switch (words) {
    case 1: return hamming_costs_n<1>(a, b, count, cost);
    case 2: return hamming_costs_n<2>(a, b, count, cost);
    default: return hamming_costs_n<3>(a, b, count, cost);
  }
}

CensusImage census_transform(const ImageU8& img, int window, int threads) {
  CensusImage out(img.width, img.height, window);
  const int r = out.radius();
  const int n = img.width - 2 * r;  // interior pixels per row
  if (n <= 0 || img.height <= 2 * r) return out;
  parallel_rows(img.height, threads, [&](int y0, int y1) {
    // One offset at a time over a whole row, so the comparison loop runs
    // over contiguous bytes and vectorizes; then the words are scattered.
    std::vector<std::uint64_t> acc(static_cast<std::size_t>(n));
    for (int y = std::max(y0, r); y < std::min(y1, img.height - r); ++y) {
      const std::uint8_t* centre = img.row(y) + r;
      for (int w = 0; w < out.words(); ++w) {
        std::fill(acc.begin(), acc.end(), 0);
        for (int k = 64 * w; k < std::min(64 * (w + 1), out.bits()); ++k) {
          int idx = k < (window * window) / 2 ? k : k + 1;  // skip the centre
          const int i = idx / window - r, j = idx % window - r;
          const std::uint8_t* nb = img.row(y + i) + r + j;
          const int bit = k & 63;
          for (int x = 0; x < n; ++x) acc[x] |= static_cast<std::uint64_t>(nb[x] > centre[x]) << bit;
        }
        for (int x = 0; x < n; ++x) out.at(x + r, y)[w] = acc[x];
      }
    }
  });
  return out;
}

}  // namespace elas
