// H3: exact Delaunay triangulation. Every output is checked against
// properties computed independently of the implementation: orientation,
// manifold edges, coverage of the convex hull (found here by gift wrapping),
// the triangle count 2n - 2 - h, and the empty-circumcircle property.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "elas/delaunay.hpp"
#include "elas/frame.hpp"
#include "elas/prior.hpp"

using namespace elas;

namespace {

using Edge = std::pair<int, int>;

// Distinct points (first occurrence of each x, y) as input indices.
std::vector<int> distinct_indices(const std::vector<SupportPoint>& pts) {
  std::set<std::pair<int, int>> seen;
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(pts.size()); ++i)
    if (seen.insert({pts[i].x, pts[i].y}).second) out.push_back(i);
  return out;
}

// Number of distinct points on the convex hull boundary (corners and points
// on hull edges), by gift wrapping; 0 if all points are collinear.
struct HullInfo {
  std::vector<int> corners;  // strictly convex, orient > 0 order
  int boundary_points = 0;
  long long twice_area = 0;
};
HullInfo hull_of(const std::vector<SupportPoint>& pts, const std::vector<int>& ids) {
  HullInfo hi;
  if (ids.size() < 3) return hi;
  // Start: smallest (y, x) is a hull corner.
  int start = ids[0];
  for (int i : ids)
    if (std::make_pair(pts[i].y, pts[i].x) < std::make_pair(pts[start].y, pts[start].x)) start = i;
  int cur = start;
  do {
    hi.corners.push_back(cur);
    int cand = -1;
    for (int i : ids) {
      if (i == cur) continue;
      if (cand < 0) {
        cand = i;
        continue;
      }
      const std::int64_t o = orient2d(pts[cur], pts[cand], pts[i]);
      const auto d2 = [&](int j) {
        const std::int64_t dx = pts[j].x - pts[cur].x, dy = pts[j].y - pts[cur].y;
        return dx * dx + dy * dy;
      };
      // Keep every point on the left (orient >= 0) of cur -> cand; on ties
      // take the farthest so that collinear points are skipped.
      if (o < 0 || (o == 0 && d2(i) > d2(cand))) cand = i;
    }
    cur = cand;
    if (hi.corners.size() > ids.size()) break;
  } while (cur != start);
  if (hi.corners.size() < 3) return {};  // all collinear
  const int h = static_cast<int>(hi.corners.size());
  for (int k = 0; k < h; ++k) {
    const SupportPoint& a = pts[hi.corners[k]];
    const SupportPoint& b = pts[hi.corners[(k + 1) % h]];
    hi.twice_area += static_cast<long long>(a.x) * b.y - static_cast<long long>(b.x) * a.y;
  }
  for (int i : ids)
    for (int k = 0; k < h; ++k) {
      const SupportPoint& a = pts[hi.corners[k]];
      const SupportPoint& b = pts[hi.corners[(k + 1) % h]];
      const SupportPoint& q = pts[i];
      if (orient2d(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
          std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y) && !(q.x == b.x && q.y == b.y)) {
        ++hi.boundary_points;
        break;
      }
    }
  return hi;
}

// Checks everything that makes `tris` a Delaunay triangulation of pts.
// full_circle_check: every point against every circumcircle (small sets);
// otherwise the edge-local test, which implies the global one.
void check_delaunay(const std::vector<SupportPoint>& pts, const std::vector<Triangle>& tris, bool full_circle_check) {
  const std::vector<int> ids = distinct_indices(pts);
  const HullInfo hi = hull_of(pts, ids);
  if (hi.corners.empty()) {
    CHECK(tris.empty());
    return;
  }
  const long long n = static_cast<long long>(ids.size());
  REQUIRE(static_cast<long long>(tris.size()) == 2 * n - 2 - hi.boundary_points);

  std::set<int> allowed(ids.begin(), ids.end()), used;
  std::map<Edge, std::vector<int>> edges;  // directed edge -> triangles (opposite vertex)
  long long area = 0;
  for (const Triangle& t : tris) {
    for (int k = 0; k < 3; ++k) REQUIRE(allowed.count(t[k]) == 1);
    const std::int64_t o = orient2d(pts[t[0]], pts[t[1]], pts[t[2]]);
    REQUIRE(o > 0);
    area += o;
    for (int k = 0; k < 3; ++k) {
      used.insert(t[k]);
      edges[{t[k], t[(k + 1) % 3]}].push_back(t[(k + 2) % 3]);
    }
  }
  CHECK(used.size() == ids.size());
  CHECK(area == hi.twice_area);
  int boundary = 0;
  for (const auto& [e, opp] : edges) {
    REQUIRE(opp.size() == 1);  // each directed edge once: manifold, consistent
    const auto twin = edges.find({e.second, e.first});
    if (twin == edges.end()) {
      ++boundary;
      continue;
    }
    if (!full_circle_check) {
      // Locally Delaunay: the far vertex is not strictly inside.
      const Triangle& dummy = {e.first, e.second, opp[0]};
      CHECK(incircle(pts[dummy[0]], pts[dummy[1]], pts[dummy[2]], pts[twin->second[0]]) <= 0);
    }
  }
  CHECK(boundary == hi.boundary_points);
  if (full_circle_check)
    for (const Triangle& t : tris)
      for (int i : ids) CHECK(incircle(pts[t[0]], pts[t[1]], pts[t[2]], pts[i]) <= 0);
}

std::vector<SupportPoint> lattice(int x0, int y0, int nx, int ny, int step, double keep, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution k(keep);
  std::vector<SupportPoint> pts;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      if (k(rng)) pts.push_back({x0 + i * step, y0 + j * step, (i + j) % 64});
  return pts;
}

std::vector<SupportPoint> random_points(int n, int w, int h, unsigned seed, bool raster) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1), ud(0, 63);
  std::vector<SupportPoint> pts(n);
  for (auto& q : pts) q = {ux(rng), uy(rng), ud(rng)};
  if (raster)
    std::sort(pts.begin(), pts.end(),
              [](const SupportPoint& a, const SupportPoint& b) { return std::tie(a.y, a.x) < std::tie(b.y, b.x); });
  return pts;
}

// Golden sets for the regression test of the exact output (raw mt19937
// draws, no distributions: the same sets with any standard library).
std::uint64_t fnv(std::uint64_t h, std::int64_t v) {
  for (int i = 0; i < 8; ++i) h = (h ^ ((static_cast<std::uint64_t>(v) >> (8 * i)) & 0xFF)) * 0x100000001B3ull;
  return h;
}
// The triangles in output order, and as a set (each rotated to start at its
// smallest index, sorted), with the statistics that describe the output.
std::pair<std::uint64_t, std::uint64_t> golden_hashes(const std::vector<std::vector<SupportPoint>>& sets) {
  std::uint64_t ordered = 0xCBF29CE484222325ull, as_set = 0xCBF29CE484222325ull;
  for (const auto& pts : sets) {
    DelaunayStats st;
    const std::vector<Triangle> tris = delaunay_triangulate(pts, &st);
    std::vector<Triangle> canon = tris;
    for (Triangle& t : canon) std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    std::sort(canon.begin(), canon.end());
    for (auto* h : {&ordered, &as_set}) {
      *h = fnv(*h, st.triangles);
      *h = fnv(*h, st.hull_vertices);
      *h = fnv(*h, st.duplicates);
      *h = fnv(*h, st.degenerate);
    }
    for (const Triangle& t : tris)
      for (int v : t) ordered = fnv(ordered, v);
    for (const Triangle& t : canon)
      for (int v : t) as_set = fnv(as_set, v);
  }
  return {ordered, as_set};
}
void raster_sort(std::vector<SupportPoint>& pts) {
  std::stable_sort(pts.begin(), pts.end(),
                   [](const SupportPoint& a, const SupportPoint& b) { return std::tie(a.y, a.x) < std::tie(b.y, b.x); });
}
// Raster-ordered sets with many collinear and cocircular points: small
// boxes, lattices of step 1..4 with points removed, duplicates, single rows
// and columns, two rows, rows of points 8 px apart (the SPEC H2 rule's
// slivers), and a few shuffled (the sorting path).
std::vector<std::vector<SupportPoint>> golden_sets() {
  std::mt19937 rng(20261221);
  std::vector<std::vector<SupportPoint>> sets;
  for (int k = 0; k < 400; ++k) {
    const int w = 1 + static_cast<int>(rng() % 40), h = 1 + static_cast<int>(rng() % 25);
    const int step = 1 + static_cast<int>(rng() % 4), keep = static_cast<int>(rng() % 101);
    std::vector<SupportPoint> pts;
    for (int y = 0; y < h; y += step)
      for (int x = 0; x < w; x += step)
        if (static_cast<int>(rng() % 100) < keep) {
          pts.push_back({x, y, 0});
          if (rng() % 16 == 0) pts.push_back({x, y, 1});  // a duplicate
        }
    if (k % 10 == 9) std::shuffle(pts.begin(), pts.end(), rng);
    sets.push_back(pts);
  }
  for (int k = 0; k < 200; ++k) {  // random points in small boxes
    const int n = 3 + static_cast<int>(rng() % 80), w = 2 + static_cast<int>(rng() % 14), h = 1 + static_cast<int>(rng() % 14);
    std::vector<SupportPoint> pts;
    for (int i = 0; i < n; ++i) pts.push_back({static_cast<int>(rng() % w), static_cast<int>(rng() % h), 0});
    raster_sort(pts);
    sets.push_back(pts);
  }
  for (int len : {2, 3, 7, 64}) {  // one row, one column, two rows
    std::vector<SupportPoint> row, col, two;
    for (int i = 0; i < len; ++i) {
      row.push_back({3 * i, 5, 0});
      col.push_back({9, 2 * i, 0});
    }
    for (int y : {4, 11})
      for (int i = 0; i < len; ++i) two.push_back({5 * i + (y == 11 ? 2 : 0), y, 0});
    sets.insert(sets.end(), {row, col, two});
  }
  for (int k = 0; k < 3; ++k) {  // frame-sized: rows of points 8 px apart, and sparse random points
    std::vector<SupportPoint> slivers, sparse;
    for (int y = 4; y < 371; ++y)
      for (int x = 13 + static_cast<int>(rng() % 8); x < 1237; x += 8)
        if (rng() % 100 < 12u) slivers.push_back({x, y, 0});
    for (int i = 0; i < 20000; ++i)
      sparse.push_back({static_cast<int>(rng() % 1242), static_cast<int>(rng() % 375), 0});
    raster_sort(sparse);
    sets.insert(sets.end(), {slivers, sparse});
  }
  return sets;
}

}  // namespace

TEST_CASE("exact predicates: hand-computed values and the int64 bound", "[delaunay]") {
  // a=(0,0) b=(2,0) c=(0,2), d=(1,1) is the circumcentre: adx=ady=-1,
  // (bdx,bdy)=(1,-1), (cdx,cdy)=(-1,1), all lifts 2:
  // det = 2*(1*1-(-1)*(-1)) + 2*((-1)*(-1)-(-1)*1) + 2*((-1)*(-1)-1*(-1)) = 0+4+4 = 8.
  const SupportPoint a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
  CHECK(orient2d(a, b, c) == 4);
  CHECK(orient2d(a, c, b) == -4);
  CHECK(incircle(a, b, c, {1, 1, 0}) == 8);
  CHECK(incircle(a, b, c, {2, 2, 0}) == 0);   // cocircular (square)
  CHECK(incircle(a, b, c, {3, 3, 0}) < 0);    // outside
  CHECK(incircle(a, c, b, {1, 1, 0}) == -8);  // orientation flips the sign

  // At the bound: compare with 128-bit arithmetic on extreme and random
  // points (an overflow in int64 would show up here). 32-bit ARM has no
  // __int128; the bound is the same on every target, so x86-64 checks it.
#ifdef __SIZEOF_INT128__
  const int M = kDelaunayMaxCoord;
  const auto ref = [](const SupportPoint& p, const SupportPoint& q, const SupportPoint& r, const SupportPoint& s) {
    const __int128 adx = p.x - s.x, ady = p.y - s.y, bdx = q.x - s.x, bdy = q.y - s.y, cdx = r.x - s.x,
                   cdy = r.y - s.y;
    const __int128 det = (adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) +
                         (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady);
    return det;
  };
  const SupportPoint e0{0, 0, 0}, e1{M, 0, 0}, e2{0, M, 0}, e3{M, M, 0};
  CHECK(incircle(e0, e1, e2, e3) == 0);
  CHECK(static_cast<__int128>(incircle(e0, e1, e3, {M - 1, M, 0})) == ref(e0, e1, e3, {M - 1, M, 0}));
  CHECK(static_cast<__int128>(incircle(e1, e3, e2, {0, 1, 0})) == ref(e1, e3, e2, {0, 1, 0}));
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> u(0, 1), full(0, M);
  for (int i = 0; i < 2000; ++i) {
    SupportPoint q[4];
    for (auto& v : q) v = {u(rng) ? M - full(rng) % 8 : full(rng) % 8, u(rng) ? M - full(rng) % 8 : full(rng), 0};
    REQUIRE(static_cast<__int128>(incircle(q[0], q[1], q[2], q[3])) == ref(q[0], q[1], q[2], q[3]));
  }
#endif
}

TEST_CASE("fewer than 3 points or all collinear: empty, flagged degenerate", "[delaunay]") {
  DelaunayStats st;
  CHECK(delaunay_triangulate({}, &st).empty());
  CHECK(st.degenerate);
  CHECK(delaunay_triangulate({{5, 5, 1}}, &st).empty());
  CHECK(st.degenerate);
  CHECK(delaunay_triangulate({{5, 5, 1}, {7, 5, 1}}, &st).empty());
  CHECK(st.degenerate);
  CHECK(delaunay_triangulate({{5, 5, 1}, {5, 5, 2}, {5, 5, 3}}, &st).empty());  // one distinct point
  CHECK(st.degenerate);
  CHECK(st.duplicates == 2);
  std::vector<SupportPoint> row, col, diag;
  for (int i = 0; i < 100; ++i) {
    row.push_back({3 * i, 7, 0});
    col.push_back({9, 2 * i, 0});
    diag.push_back({10 + 3 * i, 4 + 2 * i, 0});
  }
  for (const auto* set : {&row, &col, &diag}) {
    CHECK(delaunay_triangulate(*set, &st).empty());
    CHECK(st.degenerate);
    CHECK(st.input_points == 100);
  }
}

TEST_CASE("one triangle comes out with orient2d > 0", "[delaunay]") {
  // (0,0) (4,0) (0,3): orient = 4*3 - 0 = 12 > 0 in this order.
  const std::vector<SupportPoint> pts{{0, 0, 1}, {0, 3, 2}, {4, 0, 3}};
  DelaunayStats st;
  const auto tris = delaunay_triangulate(pts, &st);
  REQUIRE(tris.size() == 1);
  CHECK(!st.degenerate);
  CHECK(st.triangles == 1);
  // A rotation of (0, 2, 1).
  const Triangle t = tris[0];
  const bool rot = (t == Triangle{0, 2, 1}) || (t == Triangle{2, 1, 0}) || (t == Triangle{1, 0, 2});
  CHECK(rot);
}

TEST_CASE("square and two rows: cocircular and collinear inputs", "[delaunay]") {
  // Four cocircular points: 2 triangles either way.
  check_delaunay({{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {4, 4, 0}}, delaunay_triangulate({{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {4, 4, 0}}), true);
  // Two full rows: every point on the hull, n - 2 triangles.
  for (int gap : {1, 2, 7}) {
    std::vector<SupportPoint> pts;
    for (int x = 0; x < 60; ++x) pts.push_back({x, 10, 0});
    for (int x = 0; x < 60; x += gap) pts.push_back({x + 3, 11, 0});
    const auto tris = delaunay_triangulate(pts);
    CHECK(static_cast<int>(tris.size()) == static_cast<int>(pts.size()) - 2);
    check_delaunay(pts, tris, true);
  }
  // One row plus one point off it.
  std::vector<SupportPoint> fan;
  for (int x = 0; x < 50; ++x) fan.push_back({x, 0, 0});
  fan.push_back({25, 9, 0});
  const auto tris = delaunay_triangulate(fan);
  CHECK(tris.size() == 49);
  check_delaunay(fan, tris, true);
}

TEST_CASE("duplicates are dropped, counted, and the first occurrence is used", "[delaunay]") {
  std::vector<SupportPoint> pts = lattice(0, 0, 6, 5, 3, 1.0, 1);
  const std::size_t n = pts.size();
  std::vector<SupportPoint> dup = pts;
  for (std::size_t i = 0; i < n; i += 3) dup.push_back({pts[i].x, pts[i].y, 99});  // later copies
  dup.insert(dup.begin() + 4, pts[10]);                                             // an earlier copy
  DelaunayStats st;
  const auto tris = delaunay_triangulate(dup, &st);
  CHECK(st.duplicates == static_cast<int>((n + 2) / 3) + 1);
  CHECK(st.input_points == static_cast<int>(dup.size()));
  check_delaunay(dup, tris, true);
  // Index 4 is the inserted copy of pts[10]; the original (now at 11) is
  // the later one and must not be used.
  for (const Triangle& t : tris)
    for (int v : t) {
      CHECK(v != 11);
      CHECK(v < static_cast<int>(n) + 1);
    }
}

TEST_CASE("lattices with 0-50 % of the points removed", "[delaunay]") {
  for (double keep : {1.0, 0.9, 0.75, 0.5}) {
    for (unsigned seed = 1; seed <= 4; ++seed) {
      const auto pts = lattice(2, 3, 17, 11, 5, keep, seed);
      DelaunayStats st;
      const auto tris = delaunay_triangulate(pts, &st);
      CHECK(st.duplicates == 0);
      check_delaunay(pts, tris, true);
    }
  }
  // A full step-5 lattice of a KITTI-sized frame, and one with 30 % removed.
  for (double keep : {1.0, 0.7}) {
    const auto pts = lattice(0, 0, 249, 75, 5, keep, 3);
    DelaunayStats st;
    const auto tris = delaunay_triangulate(pts, &st);
    if (keep == 1.0) CHECK(st.hull_vertices == 4);
    check_delaunay(pts, tris, false);
  }
}

TEST_CASE("random fuzz: small dense boxes (many collinear/cocircular), any order", "[delaunay]") {
  for (unsigned seed = 0; seed < 300; ++seed) {
    std::mt19937 rng(seed);
    const int n = 3 + static_cast<int>(rng() % 60);
    const int w = 2 + static_cast<int>(rng() % 12), h = 2 + static_cast<int>(rng() % 12);
    const auto pts = random_points(n, w, h, seed, seed % 2 == 0);
    const auto tris = delaunay_triangulate(pts);
    check_delaunay(pts, tris, true);
  }
}

TEST_CASE("random fuzz: larger raster-ordered and shuffled sets", "[delaunay]") {
  for (unsigned seed = 0; seed < 12; ++seed) {
    const bool raster = seed % 3 != 0;
    const auto pts = random_points(3000, 1242, 375, 100 + seed, raster);
    const auto tris = delaunay_triangulate(pts);
    check_delaunay(pts, tris, false);
  }
}

TEST_CASE("deterministic, and the appended corner points of H2 are handled", "[delaunay]") {
  auto pts = random_points(2000, 400, 200, 42, true);
  const auto a = delaunay_triangulate(pts);
  const auto b = delaunay_triangulate(pts);
  CHECK(a == b);
  pts.push_back({0, 0, 1});
  pts.push_back({399, 0, 1});
  pts.push_back({0, 199, 1});
  pts.push_back({399, 199, 1});
  DelaunayStats st;
  const auto tris = delaunay_triangulate(pts, &st);
  CHECK(st.hull_vertices == 4);
  check_delaunay(pts, tris, false);
}

TEST_CASE("coordinates outside the exact range are rejected", "[delaunay]") {
  const int M = kDelaunayMaxCoord;
  CHECK_NOTHROW(delaunay_triangulate({{0, 0, 0}, {M, 0, 0}, {0, M, 0}, {M, M, 0}, {1, M - 1, 0}}));
  check_delaunay({{0, 0, 0}, {M, 0, 0}, {0, M, 0}, {M, M, 0}, {1, M - 1, 0}},
                 delaunay_triangulate({{0, 0, 0}, {M, 0, 0}, {0, M, 0}, {M, M, 0}, {1, M - 1, 0}}), true);
  CHECK_THROWS_AS(delaunay_triangulate({{0, 0, 0}, {M + 1, 0, 0}, {0, 5, 0}}), std::invalid_argument);
  CHECK_THROWS_WITH(delaunay_triangulate({{0, 0, 0}, {3, -1, 0}, {0, 5, 0}}), Catch::Contains("point 1"));
}

TEST_CASE("the triangles depend on the point set only, not on the input order", "[delaunay]") {
  // Insertion order comes from the sorted coordinates and a hash of them, so
  // a shuffled input gives the same triangles (as coordinate triples).
  const auto pts = random_points(1500, 300, 120, 9, true);
  const auto as_coords = [](const std::vector<SupportPoint>& p, const std::vector<Triangle>& tris) {
    std::set<std::array<std::pair<int, int>, 3>> out;
    for (const Triangle& t : tris) {
      std::array<std::pair<int, int>, 3> c{};
      for (int k = 0; k < 3; ++k) c[k] = {p[t[k]].x, p[t[k]].y};
      std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());  // keeps the orientation
      out.insert(c);
    }
    return out;
  };
  auto shuffled = pts;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937(5));
  CHECK(as_coords(pts, delaunay_triangulate(pts)) == as_coords(shuffled, delaunay_triangulate(shuffled)));
}

TEST_CASE("many hull corners and a high-degree vertex: cocircular-ish rings", "[delaunay]") {
  // Integer points near a circle of radius 3000 (hundreds of hull corners:
  // the initial Lawson pass starts with hundreds of edges on its stack), an
  // inner ring and its centre (a vertex of high degree: rounding to
  // integers leaves only part of the inner ring as its neighbours).
  std::vector<SupportPoint> pts;
  const auto ring = [&](int r, int count) {
    for (int i = 0; i < count; ++i) {
      const double a = 2 * 3.14159265358979 * i / count;
      pts.push_back({4000 + static_cast<int>(std::lround(r * std::cos(a))), 4000 + static_cast<int>(std::lround(r * std::sin(a))), 0});
    }
  };
  ring(3000, 900);
  ring(40, 300);
  pts.push_back({4000, 4000, 0});
  DelaunayStats st;
  const auto tris = delaunay_triangulate(pts, &st);
  CHECK(st.hull_vertices > 300);
  check_delaunay(pts, tris, false);
  int centre_degree = 0;
  for (const Triangle& t : tris)
    for (int v : t) centre_degree += v == static_cast<int>(pts.size()) - 1;
  CHECK(centre_degree >= 32);
}

TEST_CASE("the output-vector overload replaces the vector's contents", "[delaunay]") {
  const auto big = random_points(800, 200, 100, 21, true);
  const auto small = random_points(40, 30, 30, 22, true);
  std::vector<Triangle> out;
  delaunay_triangulate(big, out);
  CHECK(out == delaunay_triangulate(big));
  delaunay_triangulate(small, out);  // shrinks: no stale triangles of the first call
  CHECK(out == delaunay_triangulate(small));
  check_delaunay(small, out, true);
  DelaunayStats st;
  delaunay_triangulate({{1, 1, 0}, {2, 2, 0}, {3, 3, 0}}, out, &st);
  CHECK(out.empty());
  CHECK(st.degenerate);
  // Grows again from a small result; then the same size reuses the storage.
  delaunay_triangulate(small, out);
  delaunay_triangulate(big, out);
  CHECK(out == delaunay_triangulate(big));
  const Triangle* storage = out.data();
  delaunay_triangulate(big, out);
  CHECK(out.data() == storage);
  CHECK(out == delaunay_triangulate(big));
  // Fewer than 3 distinct points, and a point out of range: empty, nothing
  // left of the call before.
  delaunay_triangulate({{4, 4, 0}, {4, 4, 1}, {9, 2, 0}}, out, &st);
  CHECK(out.empty());
  CHECK(st.degenerate);
  delaunay_triangulate(big, out);
  REQUIRE_FALSE(out.empty());
  CHECK_THROWS_AS(delaunay_triangulate({{0, 0, 0}, {kDelaunayMaxCoord + 1, 0, 0}, {0, 5, 0}}, out), std::invalid_argument);
  CHECK(out.empty());
}

TEST_CASE("delaunay_reserve and prior_reserve change no result", "[delaunay][prior]") {
  const auto pts = random_points(2000, 300, 200, 17, true);
  const std::vector<Triangle> before = delaunay_triangulate(pts);
  delaunay_reserve(0, 0, 0);
  CHECK(delaunay_triangulate(pts) == before);
  delaunay_reserve(50000, 1242, 375);  // larger than any set below: the scratch shrinks nowhere
  CHECK(delaunay_triangulate(pts) == before);
  CHECK(delaunay_triangulate(random_points(500, 40, 30, 18, false)).size() > 0);
  CHECK(delaunay_triangulate(pts) == before);
  FrameBuffer fb;
  fb.width = 300;
  fb.height = 200;
  fb.words.assign(300 * 200, 0);
  FrameBuffer reserved = fb;
  const PriorStats st = rasterize_prior(fb, pts, before, 64, HostParams{});
  CHECK(st.pixels > 0);
  prior_reserve(0, 0);
  prior_reserve(2000, 100000);
  const PriorStats st2 = rasterize_prior(reserved, pts, before, 64, HostParams{});
  CHECK(st2.pixels == st.pixels);
  CHECK(reserved.words == fb.words);
}

// The triangulation is fixed among the cocircular ties by the algorithm's
// merge order and strict tests; the prior, the dense output and their
// recorded hashes (cli/v2_outputs.sha256) depend on that choice (SPEC §8
// allows any, so long as it is deterministic). The hashes below were
// recorded on 2026-12-25, when the cell tree's leaves became adaptive (at
// most kLeafPoints points): a faster H3 must give the same triangles, in the
// same order. A change of the merge order changes both: the uniform cells
// before it gave 0x123EBDFF1F244B48 / 0x212E353F004CC398 (the same code
// with kPointsPerCell 8 and kLeafPoints 1 still does), and taking the right
// candidate on a cocircular tie gave 0x4D50BF7C12279E5B / 0x1D08190C12C3BEDB.
TEST_CASE("the same triangles, in the same order, as recorded with the adaptive leaves", "[delaunay]") {
  const auto sets = golden_sets();
  std::size_t points = 0;
  for (const auto& pts : sets) {
    points += pts.size();
    const auto tris = delaunay_triangulate(pts);
    check_delaunay(pts, tris, pts.size() <= 100);
  }
  CHECK(sets.size() == 618);
  CHECK(points == 112105);
  const auto [ordered, as_set] = golden_hashes(sets);
  CHECK(as_set == 0xC0F0520FCFD4D635ull);
  CHECK(ordered == 0x6C3A916431163261ull);
}
