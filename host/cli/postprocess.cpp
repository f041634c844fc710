#include "postprocess.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <stdexcept>

#include "elas/dense.hpp"
#include "evaluate.hpp"

namespace elas {
namespace {

constexpr int kDisconSixteenths = 3 * 16;  // libelas's discontinuity threshold, 3 px

// One pass over `count` lines of `len` pixels, pixel i of line l at
// base(l) + i * step.
template <class Index>
void fill_lines(std::vector<std::uint16_t>& disp, int count, int len, int max_gap, Index at) {
  for (int l = 0; l < count; ++l) {
    int last = -1;  // last valid position in the line
    for (int i = 0; i < len; ++i) {
      const std::uint16_t v = disp[at(l, i)];
      if (v == kDispInvalid) continue;
      const int gap = i - last - 1;
      if (last >= 0 && gap >= 1 && gap <= max_gap) {
        const int a = disp[at(l, last)], b = v;
        const int fill = std::abs(a - b) < kDisconSixteenths ? (a + b) / 2 : std::min(a, b);
        for (int k = last + 1; k < i; ++k) disp[at(l, k)] = static_cast<std::uint16_t>(fill);
      }
      last = i;
    }
  }
}

}  // namespace

void remove_speckles(std::vector<std::uint16_t>& disp, int w, int h, int max_size, double max_diff_px) {
  if (max_size <= 0) return;
  if (disp.size() != static_cast<std::size_t>(w) * h) throw std::invalid_argument("remove_speckles: size mismatch");
  // DISP16 values are at most 16 * 255 + 7: they fit CV_16S, with -1 as the
  // invalid value OpenCV leaves alone.
  cv::Mat m(h, w, CV_16S);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint16_t v = disp[static_cast<std::size_t>(y) * w + x];
      m.at<std::int16_t>(y, x) = v == kDispInvalid ? std::int16_t{-1} : static_cast<std::int16_t>(v);
    }
  cv::filterSpeckles(m, -1, max_size, max_diff_px * 16.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::int16_t v = m.at<std::int16_t>(y, x);
      disp[static_cast<std::size_t>(y) * w + x] = v < 0 ? kDispInvalid : static_cast<std::uint16_t>(v);
    }
}

void interpolate_gaps(std::vector<std::uint16_t>& disp, int w, int h, int max_gap) {
  if (max_gap <= 0) return;
  if (disp.size() != static_cast<std::size_t>(w) * h) throw std::invalid_argument("interpolate_gaps: size mismatch");
  const auto sw = static_cast<std::size_t>(w);
  fill_lines(disp, h, w, max_gap, [sw](int y, int x) { return static_cast<std::size_t>(y) * sw + x; });
  fill_lines(disp, w, h, max_gap, [sw](int x, int y) { return static_cast<std::size_t>(y) * sw + x; });
}

void fill_background(std::vector<std::uint16_t>& disp, int w, int h) {
  if (disp.size() != static_cast<std::size_t>(w) * h) throw std::invalid_argument("fill_background: size mismatch");
  Image<float> d(w, h, -1.f);
  for (std::size_t i = 0; i < disp.size(); ++i)
    if (disp[i] != kDispInvalid) d.px[i] = disp[i];
  const Image<float> f = interpolate_background(d);
  for (std::size_t i = 0; i < disp.size(); ++i)
    if (f.px[i] >= 0) disp[i] = static_cast<std::uint16_t>(f.px[i]);
}

}  // namespace elas
