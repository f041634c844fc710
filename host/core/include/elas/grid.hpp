// H1 — grid vectors (SPEC §7): a one-hot disparity mask per G x G cell.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/params.hpp"
#include "elas/records.hpp"

namespace elas {

class GridMasks {
 public:
  GridMasks() = default;
  // num_disp: the synthesis D (sets the words per cell).
  GridMasks(int width, int height, int grid_size, int num_disp);
  // The same masks, all clear, in this object's storage (its capacity is
  // kept: no allocation once it has grown).
  void reset(int width, int height, int grid_size, int num_disp);

  int cols() const { return cols_; }
  int rows() const { return rows_; }
  int grid_size() const { return grid_size_; }
  int words_per_cell() const { return words_; }
  bool test(int gx, int gy, int d) const { return (cell(gx, gy)[d >> 6] >> (d & 63)) & 1u; }
  void set(int gx, int gy, int d) { cell(gx, gy)[d >> 6] |= std::uint64_t{1} << (d & 63); }
  const std::uint64_t* cell(int gx, int gy) const { return &words_data_[index(gx, gy)]; }
  std::uint64_t* cell(int gx, int gy) { return &words_data_[index(gx, gy)]; }
  const std::uint64_t* cell_of_pixel(int x, int y) const { return cell(x / grid_size_, y / grid_size_); }
  // The s_axis_grid stream: words_per_cell beats per cell, cells in raster order.
  const std::vector<std::uint64_t>& beats() const { return words_data_; }
  std::vector<std::uint64_t>& beats() { return words_data_; }
  bool operator==(const GridMasks& o) const {
    return cols_ == o.cols_ && rows_ == o.rows_ && words_ == o.words_ && words_data_ == o.words_data_;
  }

 private:
  std::size_t index(int gx, int gy) const { return (static_cast<std::size_t>(gy) * cols_ + gx) * words_; }
  int cols_ = 0, rows_ = 0, grid_size_ = 0, words_ = 0;
  std::vector<std::uint64_t> words_data_;
};

// Bits d-1, d, d+1 (clamped to 0..disp_num-1) of every point's cell; then the
// optional 3x3 OR diffusion.
GridMasks build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                     int num_disp, bool diffusion);
// The same into `grid` (its storage reused).
void build_grid(const std::vector<SupportPoint>& pts, int width, int height, int grid_size, int disp_num,
                int num_disp, bool diffusion, GridMasks& grid);
GridMasks diffuse(const GridMasks& g);
// Grows the calling thread's scratch memory of build_grid and
// build_grid_and_subsample for frames of up to width x height pixels at
// this grid size and D, and writes its pages (ElasDriver::prepare_host_thread:
// no page faults in a first frame).
void grid_reserve(int width, int height, int grid_size, int num_disp);

// H1 and H2 together: grid = build_grid(pts, ..., h.grid_diffusion) and
// used = subsample(pts, h, width, height), the same results. When H2's
// bound applies (support_bound_applies) both run in one pass over the
// points, a row of points at a time; otherwise one after the other.
// Throws what the two would throw.
void build_grid_and_subsample(const std::vector<SupportPoint>& pts, int width, int height, int grid_size,
                              int disp_num, int num_disp, const HostParams& h, GridMasks& grid,
                              std::vector<SupportPoint>& used);

}  // namespace elas
