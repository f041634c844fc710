// H3 — Delaunay triangulation of the support points (SPEC §8): our own,
// exact in 64-bit integers, no CGAL, no Triangle.
#pragma once

#include <vector>

#include "elas/prior.hpp"
#include "elas/records.hpp"

namespace elas {

struct DelaunayStats {
  int input_points = 0;
  int duplicates = 0;    // dropped (same x, y as an earlier point)
  int triangles = 0;
  bool degenerate = false;  // fewer than 3 distinct points, or all collinear
};

// Triangles as indices into pts, counter-clockwise in (x, y-down) image
// coordinates as defined in docs/delaunay.md. Deterministic. Empty when
// degenerate (not an error).
std::vector<Triangle> delaunay_triangulate(const std::vector<SupportPoint>& pts, DelaunayStats* stats = nullptr);

}  // namespace elas
