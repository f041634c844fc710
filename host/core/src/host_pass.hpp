// The per-point work of H1 (grid masks) and of H2's bounded rule (one or
// two points per block), each as a small state machine fed one image row
// of F4 points at a time. build_grid and subsample_cells run one of them;
// build_grid_and_subsample runs both in one pass, so that each F4 point is
// read from memory once. Internal to host/core.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "elas/grid.hpp"
#include "elas/params.hpp"
#include "elas/prior.hpp"

namespace elas::detail {

// floor(v / cell) for every v in 0..n-1: a table read instead of a division
// per point.
inline void quotient_table(std::vector<int>& t, int n, int cell) {
  t.resize(static_cast<std::size_t>(std::max(n, 0)));
  for (int v = 0, q = 0, r = 0; v < n; ++v) {
    t[v] = q;
    if (++r == cell) r = 0, ++q;
  }
}

// GridWriter's buffers, kept per thread (grid_reserve grows them before a
// first frame): no allocation or page faults per frame.
struct GridScratch {
  std::vector<int> col_offset;
  std::vector<std::uint64_t> copies;  // GridWriter::kCopies - 1 grids
};
inline GridScratch& grid_scratch() {
  static thread_local GridScratch s;
  return s;
}

// H1: bits d-1, d, d+1 (clamped) of each point's cell, fed the points of
// one image row at a time; finish() after the last row. The caller checks
// 0 <= y < height, 0 <= x < width and 0 <= d <= 255.
class GridWriter {
 public:
  static constexpr int kMaxWords = 4;  // grid_words(256)
  // The points of a row go round kCopies copies of the grid, ORed into
  // the grid by finish(): consecutive points mostly share a cell, and one
  // copy would make each point's read-modify-write wait for the previous
  // point's store. H1 + H2 one pass, synthetic 1242x375 / Aloe half at
  // --max-points 12600: 1 copy 0.93 / 0.75 ms, 2 copies 0.81 / 0.69,
  // 4 copies 0.80 / 0.67.
  static constexpr int kCopies = 4;

  GridWriter(GridMasks& g, int width, int grid_size, int disp_num)
      : data_(g.beats().data()), row_words_(static_cast<std::size_t>(g.cols()) * g.words_per_cell()),
        grid_words_(g.beats().size()), words_(g.words_per_cell()), grid_size_(grid_size) {
    GridScratch& s = grid_scratch();
    s.copies.assign((kCopies - 1) * grid_words_, 0);
    copy_[0] = data_;
    for (int c = 1; c < kCopies; ++c) copy_[c] = s.copies.data() + (c - 1) * grid_words_;
    // Per column, the offset of its cell within a row of cells (no division
    // per point); per disparity, the bits d-1, d, d+1 (clamped) as a
    // cell-sized mask (words past the cell's are zero).
    s.col_offset.resize(static_cast<std::size_t>(std::max(width, 0)));
    for (int x = 0; x < width; ++x) s.col_offset[x] = x / grid_size * words_;
    col_offset_ = s.col_offset.data();
    for (int d = 0; d < 256; ++d) {
      for (int w = 0; w < kMaxWords; ++w) mask_[d][w] = 0;
      // (Bits past 255 cannot be set: no cell has them, and records carry d <= 255.)
      for (int b = std::max(0, d - 1); b <= std::min({disp_num - 1, d + 1, 64 * kMaxWords - 1}); ++b)
        mask_[d][b >> 6] |= std::uint64_t{1} << (b & 63);
    }
  }

  // The points [p, end) of image row y: each point ORs its mask into its
  // cell (in copy k mod kCopies for the row's k-th point), every word of
  // it, with no branch. (Measured with one copy, H1 alone, synthetic
  // 1242x375 / Aloe half: a test that skips repeated disparities, 0.70 /
  // 0.78 ms, mispredicts on real scenes; ORing a cell's run of points in
  // registers, 0.70 / 0.54 ms, mispredicts at each run's end; this, 0.53 /
  // 0.33 ms.)
  void add_row(int y, const SupportPoint* p, const SupportPoint* end) {
    const std::size_t row = static_cast<std::size_t>(y / grid_size_) * row_words_;
    switch (words_) {
      case 1: return add_words<1>(row, p, end);
      case 2: return add_words<2>(row, p, end);
      case 3: return add_words<3>(row, p, end);
      default: return add_words<4>(row, p, end);
    }
  }
  // The copies into the grid.
  void finish() {
    for (int c = 1; c < kCopies; ++c)
      for (std::size_t i = 0; i < grid_words_; ++i) data_[i] |= copy_[c][i];
  }

 private:
  template <int Words>
  void add_words(std::size_t row, const SupportPoint* p, const SupportPoint* end) {
    std::uint64_t* base[kCopies];
    for (int c = 0; c < kCopies; ++c) base[c] = copy_[c] + row;
    for (; end - p >= kCopies; p += kCopies)
      for (int c = 0; c < kCopies; ++c) {
        std::uint64_t* cell = base[c] + col_offset_[p[c].x];
        const std::uint64_t* m = mask_[p[c].d];
        for (int w = 0; w < Words; ++w) cell[w] |= m[w];
      }
    for (int c = 0; p != end; ++p, ++c) {
      std::uint64_t* cell = base[c] + col_offset_[p->x];
      const std::uint64_t* m = mask_[p->d];
      for (int w = 0; w < Words; ++w) cell[w] |= m[w];
    }
  }

  std::uint64_t* data_;
  std::size_t row_words_, grid_words_;
  int words_, grid_size_;
  std::uint64_t* copy_[kCopies];
  const int* col_offset_ = nullptr;
  std::uint64_t mask_[256][kMaxWords];
};

// H2's bounded rule (subsample_cells). The caller checks the points (raster
// order, inside the frame), calls row() at each new image row with the
// index of its first point, point() for every point and finish() after the
// last.
class CellSelector {
 public:
  CellSelector(const SupportPoint* pts, std::size_t n, int cell, int width, int height, std::vector<SupportPoint>& out)
      : q_(pts), out_(out) {
    // Kept per thread: no allocation per frame.
    static thread_local std::vector<int> col_cell, row_cell;
    static thread_local std::vector<std::uint64_t> chosen;  // bitmap over a band's points
    static thread_local std::vector<Block> block;
    quotient_table(col_cell, width, cell);
    quotient_table(row_cell, height, cell);
    const int cols = ceil_div(width, cell);
    block.resize(static_cast<std::size_t>(cols));
    for (Block& b : block) b.first = -1;
    col_cell_ = col_cell.data();
    row_cell_ = row_cell.data();
    chosen_ = &chosen;
    block_ = &block;
    out_.clear();
    out_.reserve(std::min(n, 2 * static_cast<std::size_t>(cols) * ceil_div(height, cell)));
  }
  void row(int y, int i) {
    if (row_cell_[y] == band_) return;
    if (band_ >= 0) flush(i);
    band_ = row_cell_[y];
    band_begin_ = i;
  }
  void point(int i) {
    const SupportPoint& p = q_[i];
    Block& b = (*block_)[static_cast<std::size_t>(col_cell_[p.x])];
    if (b.first < 0) {
      b = {i, i, i, p.d, p.d};
    } else if (p.d < b.lo_d) {
      b.lo = i;
      b.lo_d = p.d;
    } else if (p.d > b.hi_d) {
      b.hi = i;
      b.hi_d = p.d;
    }
  }
  void finish(int n) {
    if (band_ >= 0) flush(n);
  }

 private:
  struct Block {
    int first, lo, hi, lo_d, hi_d;  // indices into pts, and the extreme disparities
  };
  // Emits the chosen points of the band [band_begin_, end): marked in a
  // bitmap and read back in index order, so the output stays in raster
  // order without a sort.
  void flush(int end) {
    const int begin = band_begin_;
    std::vector<std::uint64_t>& chosen = *chosen_;
    chosen.assign(static_cast<std::size_t>(end - begin + 63) / 64, 0);
    const auto mark = [&](int i) { chosen[(i - begin) >> 6] |= std::uint64_t{1} << ((i - begin) & 63); };
    for (Block& b : *block_) {
      if (b.first < 0) continue;
      if (b.hi_d - b.lo_d <= kSupportCellRange) {
        mark(b.first);
      } else {
        mark(b.lo);
        mark(b.hi);
      }
      b.first = -1;
    }
    for (std::size_t w = 0; w < chosen.size(); ++w)
      for (std::uint64_t m = chosen[w]; m; m &= m - 1)
        out_.push_back(q_[begin + 64 * static_cast<int>(w) + __builtin_ctzll(m)]);
  }

  const SupportPoint* q_;
  std::vector<SupportPoint>& out_;
  const int* col_cell_ = nullptr;
  const int* row_cell_ = nullptr;
  std::vector<std::uint64_t>* chosen_ = nullptr;
  std::vector<Block>* block_ = nullptr;
  int band_ = -1, band_begin_ = 0;
};

}  // namespace elas::detail
