#include "elas/dense.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <stdexcept>

#include "elas/parallel.hpp"

namespace elas {

DenseResult dense_match(const CensusImage& cl, const CensusImage& cr, const FrameBuffer& fb, const GridMasks& grid,
                        const DenseParams& p, int threads) {
  const int w = cl.width(), h = cl.height(), rd = cl.radius(), words = cl.words();
  if (cr.width() != w || cr.height() != h || fb.width != w || fb.height != h)
    throw std::invalid_argument("dense_match: census images and frame buffer differ in size");
  if (cl.window() != p.window || cr.window() != p.window)
    throw std::invalid_argument("dense_match: census window differs from the dense window Wd");
  if (grid.grid_size() != p.grid_size || grid.cols() != ceil_div(w, p.grid_size) ||
      grid.rows() != ceil_div(h, p.grid_size))
    throw std::invalid_argument("dense_match: grid masks are not the GRID_SIZE cells of this frame");
  if (grid.words_per_cell() * 64 < p.disp_num) throw std::invalid_argument("dense_match: grid masks narrower than DISP_NUM");

  DenseResult res;
  res.left_raw = SparseMap(w, h, kNone);
  res.disp.assign(static_cast<std::size_t>(w) * h, kDispInvalid);

  parallel_rows(h, threads, [&](int y0, int y1) {
    std::vector<int> best_r_cost(static_cast<std::size_t>(w));
    std::vector<int> best_r_d(static_cast<std::size_t>(w));
    std::vector<int> offset(static_cast<std::size_t>(w));
    std::vector<int> energy(static_cast<std::size_t>(p.disp_num) + 1);  // kNoCost: not a candidate
    for (int y = y0; y < y1; ++y) {
      if (y < rd || y >= h - rd) continue;
      std::fill(best_r_cost.begin(), best_r_cost.end(), INT_MAX);
      std::fill(best_r_d.begin(), best_r_d.end(), -1);
      std::int16_t* dl = res.left_raw.row(y);
      for (int x = rd; x < w - rd; ++x) {
        const int dmax = std::min(p.disp_num - 1, x - rd);
        const int mu = fb.prior(x, y);
        const std::uint64_t* mask = grid.cell_of_pixel(x, y);
        const std::uint64_t* a = cl.at(x, y);
        int best = INT_MAX, best_d = -1;
        for (int d = 0; d <= dmax; ++d) {
          energy[static_cast<std::size_t>(d)] = kNoCost;
          const bool in_band = mu != kNone && std::abs(d - mu) <= p.plane_radius;
          if (!in_band && !((mask[d >> 6] >> (d & 63)) & 1u)) continue;
          const int e = hamming(a, cr.at(x - d, y), words) + (in_band ? p.pen[std::abs(d - mu)] : p.pen_out);
          energy[static_cast<std::size_t>(d)] = e;
          if (e < best) {
            best = e;
            best_d = d;
          }
          const int xr = x - d;
          if (e < best_r_cost[xr]) {
            best_r_cost[xr] = e;
            best_r_d[xr] = d;
          }
        }
        energy[static_cast<std::size_t>(dmax) + 1] = kNoCost;
        dl[x] = static_cast<std::int16_t>(best_d);
        offset[static_cast<std::size_t>(x)] =
            p.subpixel_en && best_d >= 1
                ? subpixel_offset(energy[static_cast<std::size_t>(best_d) - 1], best,
                                  energy[static_cast<std::size_t>(best_d) + 1])
                : 0;
      }
      std::uint16_t* out = &res.disp[static_cast<std::size_t>(y) * w];
      for (int x = rd; x < w - rd; ++x) {
        const int d = dl[x];
        if (d < 0) continue;
        if (p.lr_en) {
          const int dr = best_r_d[x - d];
          if (dr < 0 || std::abs(dr - d) > p.lr_thresh) continue;
        }
        out[x] = static_cast<std::uint16_t>(16 * d + offset[static_cast<std::size_t>(x)]);
      }
    }
  });
  if (p.median != 0) res.disp = median_filter(res.disp, w, h, p.median);
  return res;
}

std::vector<std::uint16_t> median_filter(const std::vector<std::uint16_t>& disp, int w, int h, int k) {
  if (k != 3) throw std::invalid_argument("median_filter: only the 3x3 median is implemented");
  if (disp.size() != static_cast<std::size_t>(w) * h) throw std::invalid_argument("median_filter: size mismatch");
  // Invalid pixels, and those outside the frame, count as the lowest value:
  // key 0, a valid word v has key v + 1. A median of key 0 is invalid.
  auto key = [&](int x, int y) -> int {
    if (x < 0 || y < 0 || x >= w || y >= h) return 0;
    const std::uint16_t v = disp[static_cast<std::size_t>(y) * w + x];
    return v == kDispInvalid ? 0 : v + 1;
  };
  std::vector<std::uint16_t> out(disp.size());
  int win[9];
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int n = 0;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) win[n++] = key(x + i, y + j);
      std::nth_element(win, win + 4, win + 9);
      out[static_cast<std::size_t>(y) * w + x] = win[4] == 0 ? kDispInvalid : static_cast<std::uint16_t>(win[4] - 1);
    }
  return out;
}

int subpixel_offset(int e_minus, int e, int e_plus) {
  if (e_minus == kNoCost || e_plus == kNoCost) return 0;
  // a >= 1 (a tie would have made d - 1 the minimum), b >= 0; the parabola's
  // vertex is at 8 (a - b) / (a + b) sixteenths, in (-8, 8].
  const int a = e_minus - e, b = e_plus - e;
  const int q = (33 * a + b) / (2 * (a + b));  // = floor(8 (a - b) / (a + b) + 1/2) + 8, 0..16
  return std::min(q, 15) - 8;
}

DenseResult run_dense(const FrameBuffer& fb, const GridMasks& grid, const DenseParams& p, int threads) {
  const CensusImage cl = census_transform(left_of(fb), p.window, threads);
  const CensusImage cr = census_transform(right_of(fb), p.window, threads);
  return dense_match(cl, cr, fb, grid, p, threads);
}

}  // namespace elas
