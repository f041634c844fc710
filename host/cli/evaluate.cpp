#include "evaluate.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "elas/dense.hpp"

namespace elas {

Image<float> interpolate_background(const Image<float>& disp, const EvalOptions& opt) {
  Image<float> out = disp;
  const int w = disp.width, h = disp.height;
  std::vector<char> row_has(static_cast<std::size_t>(h), 0);
  for (int y = 0; y < h; ++y) {
    float* r = out.row(y);
    int last = -1;  // last valid column
    for (int x = 0; x < w; ++x) {
      if (r[x] < 0) continue;
      if (last < 0) {
        for (int k = 0; k < x; ++k) r[k] = r[x];  // left row end
      } else if (x - last > 1) {
        const float fill = std::min(r[last], r[x]);
        for (int k = last + 1; k < x; ++k) r[k] = fill;
      }
      last = x;
    }
    if (last >= 0) {
      for (int k = last + 1; k < w; ++k) r[k] = r[last];  // right row end
      row_has[y] = 1;
    }
  }
  if (!opt.column_fill) return out;
  // Rows without any estimate: nearest row with one (ties: the upper row).
  std::vector<int> src(static_cast<std::size_t>(h), -1);
  int prev = -1;
  for (int y = 0; y < h; ++y) {
    if (row_has[y]) prev = y;
    src[y] = prev;
  }
  int next = -1;
  for (int y = h - 1; y >= 0; --y) {
    if (row_has[y]) next = y;
    if (row_has[y]) continue;
    if (next >= 0 && (src[y] < 0 || next - y < y - src[y])) src[y] = next;
  }
  for (int y = 0; y < h; ++y)
    if (!row_has[y] && src[y] >= 0)
      for (int x = 0; x < w; ++x) out.at(x, y) = out.at(x, src[y]);
  return out;
}

EvalResult evaluate(const Image<float>& disp, const Image<float>& gt, const EvalOptions& opt) {
  if (disp.width != gt.width || disp.height != gt.height)
    throw std::invalid_argument("disparity is " + std::to_string(disp.width) + "x" + std::to_string(disp.height) +
                                " but ground truth is " + std::to_string(gt.width) + "x" + std::to_string(gt.height));
  EvalResult r;
  r.pixels = static_cast<long long>(disp.size());
  const Image<float> filled = interpolate_background(disp, opt);
  for (std::size_t i = 0; i < disp.size(); ++i) {
    const float d = disp.px[i], g = gt.px[i];
    if (d >= 0) ++r.estimates;
    if (!(g > 0)) continue;
    ++r.gt_pixels;
    if (d >= 0) {
      ++r.gt_with_estimate;
      const double e = std::fabs(d - g);
      r.abs_error_sum += e;
      r.bad1_estimated += e > 1.0;
      r.bad2_estimated += e > 2.0;
      if (kitti_bad(d, g)) ++r.bad_estimated;
    }
    const float f = filled.px[i];
    if (f < 0 || kitti_bad(f, g)) ++r.bad_interpolated;
  }
  return r;
}

Image<float> disparity_of(const std::vector<std::uint16_t>& disp16, int w, int h) {
  Image<float> d(w, h, -1.f);
  for (std::size_t i = 0; i < disp16.size(); ++i)
    if (disp16[i] != kDispInvalid && disp16[i] != 0) d.px[i] = disp16[i] / 16.f;
  return d;
}

}  // namespace elas
