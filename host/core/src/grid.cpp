#include "elas/grid.hpp"

#include <algorithm>

#include "elas/params.hpp"

namespace elas {

GridMasks::GridMasks(int width, int height, int grid_size, int num_disp)
    : cols_(ceil_div(width, grid_size)),
      rows_(ceil_div(height, grid_size)),
      grid_size_(grid_size),
      words_(grid_words(num_disp)),
      words_data_(static_cast<std::size_t>(cols_) * rows_ * words_, 0) {}

GridMasks build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                     int num_disp, bool diffusion) {
  GridMasks g(width, height, grid_size, num_disp);
  for (const auto& p : pts) {
    const int gx = p.x / grid_size, gy = p.y / grid_size;
    for (int d = std::max(0, p.d - 1); d <= std::min(disp_num - 1, p.d + 1); ++d) g.set(gx, gy, d);
  }
  return diffusion ? diffuse(g) : g;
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
