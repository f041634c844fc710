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
