#include "elas/grid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "elas/params.hpp"
#include "elas/prior.hpp"
#include "host_pass.hpp"

namespace elas {

namespace {
[[noreturn]] void bad_grid_point(const SupportPoint& p, int width, int height) {
  throw std::invalid_argument("build_grid: point (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ", " +
                              std::to_string(p.d) + ") outside the " + std::to_string(width) + "x" +
                              std::to_string(height) + " frame or d outside 0..255");
}
}  // namespace

GridMasks::GridMasks(int width, int height, int grid_size, int num_disp)
    : cols_(ceil_div(width, grid_size)),
      rows_(ceil_div(height, grid_size)),
      grid_size_(grid_size),
      words_(grid_words(num_disp)),
      words_data_(static_cast<std::size_t>(cols_) * rows_ * words_, 0) {}

void grid_reserve(int width, int height, int grid_size, int num_disp) {
  if (grid_size < 1) throw std::invalid_argument("grid_reserve: grid size " + std::to_string(grid_size) + " must be >= 1");
  detail::GridScratch& s = detail::grid_scratch();
  const std::size_t words = static_cast<std::size_t>(ceil_div(std::max(width, 0), grid_size)) *
                            static_cast<std::size_t>(ceil_div(std::max(height, 0), grid_size)) * grid_words(num_disp);
  const std::size_t copies = (detail::GridWriter::kCopies - 1) * words;
  if (s.copies.size() < copies) s.copies.resize(copies);
  if (s.col_offset.size() < static_cast<std::size_t>(std::max(width, 0))) s.col_offset.resize(static_cast<std::size_t>(width));
}

void GridMasks::reset(int width, int height, int grid_size, int num_disp) {
  cols_ = ceil_div(width, grid_size);
  rows_ = ceil_div(height, grid_size);
  grid_size_ = grid_size;
  words_ = grid_words(num_disp);
  words_data_.assign(static_cast<std::size_t>(cols_) * rows_ * words_, 0);
}

GridMasks build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                     int num_disp, bool diffusion) {
  GridMasks g;
  build_grid(pts, width, height, grid_size, disp_num, num_disp, diffusion, g);
  return g;
}

void build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                int num_disp, bool diffusion, GridMasks& g) {
  g.reset(width, height, grid_size, num_disp);
  detail::GridWriter writer(g, width, grid_size, disp_num);
  const SupportPoint* q = pts.data();
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n;) {
    // One image row (any order is accepted: a row here is a run of one y).
    const int y = q[i].y;
    if (y < 0 || y >= height) bad_grid_point(q[i], width, height);
    const std::size_t begin = i;
    for (; i < n && q[i].y == y; ++i) {
      const SupportPoint& p = q[i];
      if (static_cast<unsigned>(p.x) >= static_cast<unsigned>(width) || static_cast<unsigned>(p.d) > 255u)
        bad_grid_point(p, width, height);
    }
    writer.add_row(y, q + begin, q + i);
  }
  writer.finish();
  if (diffusion) g = diffuse(g);
}

void build_grid_and_subsample(const std::vector<SupportPoint>& pts, int width, int height, int grid_size,
                              int disp_num, int num_disp, const HostParams& h, GridMasks& grid,
                              std::vector<SupportPoint>& used) {
  if (!support_bound_applies(pts.size(), h)) {  // every K-th record: nothing to share
    build_grid(pts, width, height, grid_size, disp_num, num_disp, h.grid_diffusion, grid);
    subsample(pts, h, width, height, used);
    return;
  }
  const int cell = support_cell_size(h.support_max_points, width, height);
  grid.reset(width, height, grid_size, num_disp);
  detail::GridWriter writer(grid, width, grid_size, disp_num);
  const SupportPoint* q = pts.data();
  const int n = static_cast<int>(pts.size());
  detail::CellSelector cells(q, pts.size(), cell, width, height, used);
  // Both stages' checks at once; a point either refuses sends the frame
  // through the two stages one after the other, which throw their own
  // messages in their own order.
  bool ok = true;
  int prev_y = -1;
  for (int i = 0; i < n && ok;) {
    const int y = q[i].y;
    if (y <= prev_y || y >= height) {
      ok = false;
      break;
    }
    prev_y = y;
    const int begin = i;
    cells.row(y, begin);
    int prev_x = -1;
    for (; i < n && q[i].y == y; ++i) {
      const SupportPoint& p = q[i];
      if (p.x <= prev_x || p.x >= width || static_cast<unsigned>(p.d) > 255u) {
        ok = false;
        break;
      }
      prev_x = p.x;
      cells.point(i);
    }
    if (!ok) break;
    writer.add_row(y, q + begin, q + i);  // the row's points, checked
  }
  if (!ok) {
    build_grid(pts, width, height, grid_size, disp_num, num_disp, h.grid_diffusion, grid);
    subsample(pts, h, width, height, used);
    return;
  }
  writer.finish();
  cells.finish(n);
  // Usually done; a frame with many split blocks takes the next sizes, as
  // subsample() does.
  for (int c = cell + 1; used.size() > static_cast<std::size_t>(h.support_max_points); ++c)
    subsample_cells(pts, c, width, height, used);
  if (h.grid_diffusion) grid = diffuse(grid);
}

GridMasks diffuse(const GridMasks& g) {
  GridMasks out = g;
  for (int gy = 0; gy < g.rows(); ++gy)
    for (int gx = 0; gx < g.cols(); ++gx) {
      std::uint64_t* dst = out.cell(gx, gy);
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
          const int nx = gx + i, ny = gy + j;
          if (nx < 0 || ny < 0 || nx >= g.cols() || ny >= g.rows()) continue;
          const std::uint64_t* src = g.cell(nx, ny);
          for (int w = 0; w < g.words_per_cell(); ++w) dst[w] |= src[w];
        }
    }
  return out;
}

}  // namespace elas
