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
  parallel_rows(img.height, threads, [&](int y0, int y1) {
    for (int y = std::max(y0, r); y < std::min(y1, img.height - r); ++y) {
      for (int x = r; x < img.width - r; ++x) {
        const std::uint8_t c = img.at(x, y);
        std::uint64_t* desc = out.at(x, y);
        int k = 0;
        for (int i = -r; i <= r; ++i) {
          const std::uint8_t* row = img.row(y + i);
          for (int j = -r; j <= r; ++j) {
            if (i == 0 && j == 0) continue;
            if (row[x + j] > c) desc[k >> 6] |= std::uint64_t{1} << (k & 63);
            ++k;
          }
        }
      }
    }
  });
  return out;
}

}  // namespace elas
