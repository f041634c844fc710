// H2 — support set (subsampling, corners) and H4 — exact planes and the
// prior matrix (SPEC §8). The triangulation itself (H3) is in delaunay.hpp.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "elas/frame.hpp"
#include "elas/params.hpp"
#include "elas/records.hpp"

namespace elas {

// Keep record i iff i % k == 0.
std::vector<SupportPoint> subsample(const std::vector<SupportPoint>& pts, int k);
// The bounded rule (docs/spec-decisions.md): the frame is cut into
// cell x cell blocks anchored at (0, 0); a block whose points' disparities
// span at most kSupportCellRange keeps its first point (raster order), any
// other block its first lowest-d and first highest-d point, so a depth edge
// through a block keeps both sides. At most 2 points per block, in raster
// order. pts must be in raster order (y, then x: the F4 records). Throws
// std::invalid_argument for cell < 1, a point outside width x height, or
// input out of raster order.
constexpr int kSupportCellRange = 2;
std::vector<SupportPoint> subsample_cells(const std::vector<SupportPoint>& pts, int cell, int width, int height);
// The same into `out` (replaced; its capacity reused; not pts itself).
void subsample_cells(const std::vector<SupportPoint>& pts, int cell, int width, int height,
                     std::vector<SupportPoint>& out);
// The smallest block size with at most max_points (>= 1) blocks.
int support_cell_size(int max_points, int width, int height);
// Whether H2's bound changes anything for a frame of `records` F4 points:
// h.support_max_points = N > 0 and SPEC §8's every K-th record would keep
// more than N (ceil(records / K) > N).
bool support_bound_applies(std::size_t records, const HostParams& h);
// H2 as configured. Every h.subsample-th record (SPEC §8), unless
// support_bound_applies: then subsample_cells with the smallest block size,
// from support_cell_size(N, ...) up, that keeps at most N points (usually
// the first).
std::vector<SupportPoint> subsample(const std::vector<SupportPoint>& pts, const HostParams& h, int width, int height);
// The same into `out` (replaced; its capacity reused; not pts itself).
void subsample(const std::vector<SupportPoint>& pts, const HostParams& h, int width, int height,
               std::vector<SupportPoint>& out);

// Appends (0,0), (W-1,0), (0,H-1), (W-1,H-1) with the disparity of the
// nearest point (squared distance, ties: first in order). No points: no corners.
void add_corners(std::vector<SupportPoint>& pts, int width, int height);

// Indices into a point list.
using Triangle = std::array<int, 3>;

// d = (A x + B y + C) / Den, Den > 0; valid=false when Den = 0.
struct Plane {
  std::int64_t a = 0, b = 0, c = 0, den = 0;
  bool valid = false;
};
Plane fit_plane(const SupportPoint& p0, const SupportPoint& p1, const SupportPoint& p2);
// -0.7 < A/Den < 7/17 by default (exact).
bool plane_slope_ok(const Plane& pl, const HostParams& h);
// Round half up, clamped to 0 .. disp_num-1.
int plane_prior(const Plane& pl, int x, int y, int disp_num);

// Whether integer pixel (x, y) belongs to the triangle under the top-left
// fill rule (orientation-independent).
bool triangle_covers(const SupportPoint& v0, const SupportPoint& v1, const SupportPoint& v2, int x, int y);

struct PriorStats {
  int triangles = 0;
  int valid_planes = 0;
  long long pixels = 0;  // pixels given a prior
};

// Whether rasterize_prior clears the prior bytes before writing the
// planes, or the caller guarantees they are clear already (a frame buffer
// just built by make_frame_buffer, which writes every word with its prior
// half zero): a pass over the whole frame less, 1.4 MB read and written for
// a KITTI-size frame.
enum class PriorInit { kClearFirst, kAlreadyClear };

// Rasterizes every triangle's plane into the frame buffer's prior bytes.
// Pixels in no triangle, or of an invalid plane, are NONE (with
// kAlreadyClear: keep the zero they had).
// threads > 1 splits the frame into bands of rows, one per thread (the
// result does not depend on it).
PriorStats rasterize_prior(FrameBuffer& fb, const std::vector<SupportPoint>& pts,
                           const std::vector<Triangle>& tris, int disp_num, const HostParams& h, int threads = 1,
                           PriorInit init = PriorInit::kClearFirst);
// Grows the calling thread's scratch memory of rasterize_prior for frames
// of up to `height` rows and `triangles` triangles and writes its pages
// (ElasDriver::reserve: no page faults in a first frame).
void prior_reserve(int height, std::size_t triangles);

}  // namespace elas
