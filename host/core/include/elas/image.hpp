// A minimal owning image: row-major, value type T. The core library stays free
// of OpenCV so that it cross-compiles for the Zynq's Cortex-A9.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace elas {

template <class T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> px;

  Image() = default;
  Image(int w, int h, T fill = T{}) : width(w), height(h), px(static_cast<std::size_t>(w) * h, fill) {}

  T& at(int x, int y) { return px[static_cast<std::size_t>(y) * width + x]; }
  const T& at(int x, int y) const { return px[static_cast<std::size_t>(y) * width + x]; }
  T* row(int y) { return px.data() + static_cast<std::size_t>(y) * width; }
  const T* row(int y) const { return px.data() + static_cast<std::size_t>(y) * width; }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
  std::size_t size() const { return px.size(); }
  bool operator==(const Image& o) const { return width == o.width && height == o.height && px == o.px; }
  bool operator!=(const Image& o) const { return !(*this == o); }
};

using ImageU8 = Image<std::uint8_t>;

// A disparity per pixel or nothing: kNone marks "no value". Used for the
// support map (F2), the consistent and kept maps (F3), the prior (H4) and the
// dense left result (F5).
using SparseMap = Image<std::int16_t>;
constexpr std::int16_t kNone = -1;

}  // namespace elas
