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
          const bool in_band = mu != kNone && std::abs(d - mu) <= p.plane_radius;
          if (!in_band && !((mask[d >> 6] >> (d & 63)) & 1u)) continue;
          const int e = hamming(a, cr.at(x - d, y), words) + (in_band ? p.pen[std::abs(d - mu)] : p.pen_out);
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
        dl[x] = static_cast<std::int16_t>(best_d);
      }
      std::uint16_t* out = &res.disp[static_cast<std::size_t>(y) * w];
      for (int x = rd; x < w - rd; ++x) {
        const int d = dl[x];
        if (d < 0) continue;
        if (p.lr_en) {
          const int dr = best_r_d[x - d];
          if (dr < 0 || std::abs(dr - d) > p.lr_thresh) continue;
        }
        out[x] = disp16(d);
      }
    }
  });
  return res;
}

DenseResult run_dense(const FrameBuffer& fb, const GridMasks& grid, const DenseParams& p, int threads) {
  const CensusImage cl = census_transform(left_of(fb), p.window, threads);
  const CensusImage cr = census_transform(right_of(fb), p.window, threads);
  return dense_match(cl, cr, fb, grid, p, threads);
}

}  // namespace elas
