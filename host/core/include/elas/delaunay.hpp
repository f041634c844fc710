// H3 — Delaunay triangulation of the support points (SPEC §8): our own,
// exact in 64-bit integers, no CGAL, no Triangle. Algorithm, exactness bound
// and duplicate policy: docs/delaunay.md.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/prior.hpp"
#include "elas/records.hpp"

namespace elas {

struct DelaunayStats {
  int input_points = 0;
  int duplicates = 0;    // dropped (same x, y as an earlier point)
  int triangles = 0;
  bool degenerate = false;  // fewer than 3 distinct points, or all collinear
  int hull_vertices = 0;    // strictly convex hull corners (0 when degenerate)
  long long flips = 0;      // edges deleted by the merges (work measure; the counterpart of a flip)
  long long walk_steps = 0; // in-circle tests done by the merges (work measure)
};

// Largest coordinate accepted. With 0 <= x, y <= kDelaunayMaxCoord every
// coordinate difference is below 2^14, so |orient2d| < 2^29 and
// |incircle| < 3 * 2^29 * 2^29 < 2^60: both exact in int64 (docs/delaunay.md).
constexpr int kDelaunayMaxCoord = 16383;

// cross(b - a, c - a) = (bx-ax)(cy-ay) - (by-ay)(cx-ax). Positive means
// a -> b -> c turns counter-clockwise in the (x, y) axes, which with y down
// looks clockwise on screen; SPEC §8's fill rule orders vertices this way.
std::int64_t orient2d(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c);
// Positive iff d lies strictly inside the circle through a, b, c when
// orient2d(a, b, c) > 0; zero iff the four points are cocircular.
std::int64_t incircle(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c, const SupportPoint& d);

// Triangles as indices into pts, each with orient2d(v0, v1, v2) > 0.
// Deterministic. Empty when degenerate (not an error). Duplicates are
// dropped: only the first occurrence of an (x, y) is used as a vertex.
// Throws std::invalid_argument if a coordinate lies outside
// 0..kDelaunayMaxCoord. Fast when pts is in raster order (y, then x), the
// order of the F4 records; any order is accepted.
// Scratch memory is kept per thread between calls.
std::vector<Triangle> delaunay_triangulate(const std::vector<SupportPoint>& pts, DelaunayStats* stats = nullptr);
// The same into a caller's vector (its capacity is reused: no allocation
// per frame once it has room for 2n triangles, which the call uses while it
// runs; n = the distinct points). Empty on return when degenerate or on a
// throw.
void delaunay_triangulate(const std::vector<SupportPoint>& pts, std::vector<Triangle>& out,
                          DelaunayStats* stats = nullptr);
// Grows the calling thread's scratch memory for sets of up to `points`
// points, spanning up to width x height, and writes its pages, so that a
// first frame of that size takes no page faults in it (ElasDriver::reserve).
void delaunay_reserve(std::size_t points, int width, int height);

}  // namespace elas
