#include "elas/grid.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "elas/params.hpp"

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

GridMasks build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                     int num_disp, bool diffusion) {
  GridMasks g(width, height, grid_size, num_disp);
  const int words = g.words_per_cell();
  // Per column, the offset of its cell within a row of cells (no division
  // per point); per disparity, the word and the bits d-1, d, d+1 (clamped)
  // as at most two masks, the second for the next word.
  static thread_local std::vector<int> col_offset;  // kept: no allocation per frame
  col_offset.resize(static_cast<std::size_t>(std::max(width, 0)));
  for (int x = 0; x < width; ++x) col_offset[x] = x / grid_size * words;
  struct Bits {
    int word;
    std::uint64_t lo, hi;
  };
  Bits bits[256];
  for (int d = 0; d < 256; ++d) {
    bits[d] = {std::max(0, d - 1) >> 6, 0, 0};
    for (int b = std::max(0, d - 1); b <= std::min(disp_num - 1, d + 1); ++b)
      ((b >> 6) == bits[d].word ? bits[d].lo : bits[d].hi) |= std::uint64_t{1} << (b & 63);
  }
  std::uint64_t* data = g.beats().data();
  const SupportPoint* q = pts.data();
  const std::size_t n = pts.size();
  for (std::size_t i = 0; i < n;) {
    // One image row (any order is accepted: a row here is a run of one y).
    const int y = q[i].y;
    if (y < 0 || y >= height) bad_grid_point(q[i], width, height);
    std::uint64_t* row = data + static_cast<std::size_t>(y / grid_size) * g.cols() * words;
    const std::uint64_t* last = nullptr;
    int last_d = -1;
    for (; i < n && q[i].y == y; ++i) {
      const SupportPoint& p = q[i];
      if (static_cast<unsigned>(p.x) >= static_cast<unsigned>(width) || static_cast<unsigned>(p.d) > 255u)
        bad_grid_point(p, width, height);
      std::uint64_t* cell = row + col_offset[p.x];
      if (cell == last && p.d == last_d) continue;  // runs of one disparity in a cell
      last = cell;
      last_d = p.d;
      const Bits& b = bits[p.d];
      cell[b.word] |= b.lo;
      if (b.hi) cell[b.word + 1] |= b.hi;
    }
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
