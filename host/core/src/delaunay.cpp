// H3 — exact Delaunay triangulation by divide and conquer (docs/delaunay.md).
//
// 1. The points are checked and, unless already in raster order (y, then
//    x: the F4 records), sorted; equal (x, y) are then adjacent and all but
//    the first dropped.
// 2. The bounding box is cut into square cells of about kPointsPerCell
//    points on average, and a k-d tree built over them: each node split
//    across its longer side at the middle cell, until it holds at most
//    kLeafPoints points (counted on a summed-count table) or one cell.
//    Dense regions thus end in small leaves and sparse ones in large. The
//    points are placed leaf by leaf in the tree's order by a counting sort,
//    within a leaf row by row and right to left in a row. Every node of the
//    tree is then a contiguous run of points.
// 3. Inside a leaf the run is halved recursively (down to 2 or 3 points)
//    and the halves, separated in the (y, -x) order, merged; up the tree
//    each node merges its two children across the node's split line. A
//    merge is Guibas and Stolfi's: the lower common tangent, then the
//    "rising bubble" that adds the cross edges one by one and deletes the
//    edges of either half whose circle a new cross edge's circle condemns.
//    Every piece keeps the hull edge out of its extreme vertex in each of
//    the orders (x, y) and (y, -x), first and last, so that a merge across
//    either axis starts from the right vertices.
// Exact integer predicates throughout (32-bit products, 64-bit sums: the
// bounds are in docs/delaunay.md). The result depends on the point set
// only, so it is deterministic and independent of the input order.
#include "elas/delaunay.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace elas {

namespace {

// Coordinates of a vertex, 0..kDelaunayMaxCoord < 2^14.
struct XY {
  std::int16_t x, y;
};

// cross(b - a, c - a). Every difference is below 2^14 in magnitude, each
// product below 2^28, the result below 2^29: exact in 32 bits.
inline std::int32_t orient(XY a, XY b, XY c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }

// The lifted 3x3 determinant, translated to d: the lifts (< 2^29) and the
// 2x2 minors (< 2^29) in 32 bits, the three products and their sum
// (< 3 * 2^58) in 64 bits. Positive iff d lies strictly inside the circle
// through a, b, c when orient(a, b, c) > 0.
inline std::int64_t in_circle(XY a, XY b, XY c, XY d) {
  const std::int32_t adx = a.x - d.x, ady = a.y - d.y;
  const std::int32_t bdx = b.x - d.x, bdy = b.y - d.y;
  const std::int32_t cdx = c.x - d.x, cdy = c.y - d.y;
  const std::int32_t al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return static_cast<std::int64_t>(al) * (bdx * cdy - cdx * bdy) + static_cast<std::int64_t>(bl) * (cdx * ady - adx * cdy) +
         static_cast<std::int64_t>(cl) * (adx * bdy - bdx * ady);
}

// The merge step's arithmetic type: every value of a Rel and of the base
// is below 2^29 in magnitude, so 32 bits suffice; a 64-bit target computes
// them in its native word (no sign extensions before the 64-bit products,
// the same exact values).
using Word = std::conditional_t<sizeof(void*) >= 8, std::int64_t, std::int32_t>;

// A point relative to a merge step's base edge from o to d: p - o, its
// lift |p - o|^2 and c = cross(d - o, p - o) (each below 2^29 in magnitude).
struct Rel {
  Word x, y, z, c;
  // A candidate for the next cross edge must lie strictly right of o -> d... as
  // seen from the base running from R to L: orient(p, d, o) > 0, i.e. c < 0.
  bool valid() const { return c < 0; }
};

class RelativeTo {
 public:
  RelativeTo(XY o, XY d) : o_(o), bx_(d.x - o.x), by_(d.y - o.y), bz_(bx_ * bx_ + by_ * by_) {}
  Rel operator()(XY p) const {
    const Word x = p.x - o_.x, y = p.y - o_.y;
    return {x, y, x * x + y * y, bx_ * y - by_ * x};
  }
  // in_circle(d, o, p, q): the lifted determinant of (d, p, q) relative to
  // o, |B|^2 cross(P, Q) - |P|^2 cross(B, Q) + |Q|^2 cross(B, P) with B = d - o,
  // P = p - o, Q = q - o (in_circle is invariant under translation and
  // alternating, so in_circle(d, o, p, q) = det[B; P; Q] lifted). Each product
  // below 2^58: exact in 64 bits. The same with (p, q) = (l, r) is
  // in_circle(l, d, o, r).
  std::int64_t in_circle(const Rel& p, const Rel& q) const {
    return static_cast<std::int64_t>(bz_) * (p.x * q.y - p.y * q.x) - static_cast<std::int64_t>(p.z) * q.c +
           static_cast<std::int64_t>(q.z) * p.c;
  }

 private:
  XY o_;
  Word bx_, by_, bz_;
};

// The two orders a merge separates by, as integer keys: (x, y) across a
// vertical line, (y, -x) across a horizontal one (the (x, y) order of the
// frame turned by -90 degrees, a rotation, so every orientation stays).
inline std::int32_t x_key(XY a) { return a.x << 15 | a.y; }
inline std::int32_t y_key(XY a) { return a.y << 15 | (kDelaunayMaxCoord - a.x); }

// A piece's extreme vertices: first and last in each order.
enum Extreme { kXMin, kXMax, kYMin, kYMax };
inline std::int32_t key_of(int k, XY a) { return k <= kXMax ? x_key(a) : y_key(a); }

// Half-edge e runs from org to the org of its twin e ^ 1; onext / oprev
// link the half-edges out of the same vertex counter-clockwise / clockwise,
// and the left face of e lies between e and onext(e). org is the caller's
// index of the vertex (-1 once the edge is deleted; oprev then links the
// free list, onext keeps a valid index); at: its coordinates.
struct HalfEdge {
  int org, onext, oprev;
  XY at;
};

// An edge's two half-edges (32 bytes) in one cache line: the store starts
// at a 32-byte boundary when the allocation allows it (kAlignSlack spare
// half-edges).
constexpr std::size_t kAlignSlack = 2;
inline HalfEdge* align_pairs(HalfEdge* h) {
  static_assert(sizeof(HalfEdge) == 16, "two half-edges per 32 bytes");
  const auto misaligned = [](const HalfEdge* p) { return reinterpret_cast<std::uintptr_t>(p) % 32 != 0; };
  return misaligned(h) && !misaligned(h + 1) ? h + 1 : h;
}

// A triangulated set of points: n = 0 (empty), 1 (placed point v, no
// edges) or more; e[k]: the counter-clockwise hull edge (the one with the
// outer face on its right) out of extreme vertex k.
struct Piece {
  int n = 0, v = -1;
  int e[4] = {-1, -1, -1, -1};
};

// Points per cell on average (step 2), and the most points a node of the
// cell tree holds as a leaf: dense regions end in small leaves, sparse ones
// in large. Measured on the KITTI-like sets of elas-bench-delaunay --sweep
// (docs/delaunay.md): 3, 4 or 6 per cell with leaves of 8..20 points all run
// within 2 % of each other and 2-3 % faster than the uniform cells of 8
// points each that were the leaves before 2026-12-25.
constexpr int kPointsPerCell = 4;
constexpr int kLeafPoints = 12;

// Buffers kept from call to call (one set per thread): no allocation or
// page faults per frame once they have grown.
struct Workspace {
  std::vector<std::uint64_t> key;
  std::vector<XY> p, q;
  std::vector<int> orig, id, at, rank, start, next, sat, col_cell, row_cell;
  std::vector<HalfEdge> h;
};

class Triangulator {
 public:
  // q, id: the placed points' coordinates and caller's indices.
  Triangulator(Workspace& ws, int n) : q_(ws.q.data()), id_(ws.id.data()) {
    // At most 3n - 6 edges are alive at any time, and a slot is only taken
    // fresh when no deleted one is free.
    ws.h.resize(6 * static_cast<std::size_t>(n) + 8 + kAlignSlack);
    h_ = align_pairs(ws.h.data());
  }

  int org(int e) const { return h_[e].org; }
  int onext(int e) const { return h_[e].onext; }
  int lnext(int e) const { return h_[e ^ 1].oprev; }  // the next edge of the left face
  XY at(int e) const { return h_[e].at; }
  int slots() const { return used_; }
  // Points the outer face's half-edge e at a sentinel edge (the first slot
  // pair not in use) whose twin's org is 0, so that e's "third vertex" is 0:
  // the triangle read at e is then never counted. The rings are no longer
  // valid after this: only for the extraction.
  void seal_outer(int e) {
    h_[used_ + 1].org = 0;
    h_[e].onext = used_;
  }
  long long incircle_tests() const { return incircle_tests_; }
  long long deleted() const { return deleted_; }

  // Placed points [lo, hi), in the (y, -x) order: halved down to 2 or 3
  // points, the halves merged across a horizontal line.
  Piece run(int lo, int hi) {
    const int n = hi - lo;
    if (n <= 1) {
      Piece s;
      s.n = n;
      s.v = lo;
      return s;
    }
    if (n <= 3) return base(lo, n);
    const int mid = lo + n / 2;
    const Piece top = run(lo, mid);
    const Piece bottom = run(mid, hi);
    return merge(top, bottom, false);
  }

  // L before R in the (x, y) order (vertical = true) or the (y, -x) order.
  Piece merge(const Piece& L, const Piece& R, bool vertical) {
    if (L.n == 0) return R;
    if (R.n == 0) return L;
    const int lmax = vertical ? kXMax : kYMax, rmin = vertical ? kXMin : kYMin;
    const int pmin = vertical ? kYMin : kXMin, pmax = vertical ? kYMax : kXMax;  // across the split
    // The extreme vertices, and which side has the merged piece's extremes
    // across the split, read before the merge deletes edges (a deleted hull
    // edge's slot may be reused).
    int lv[4], rv[4];
    for (int k = 0; k < 4; ++k) {
      lv[k] = vertex(L, k);
      rv[k] = vertex(R, k);
    }
    const bool pmin_L = key_of(pmin, coords(L, pmin)) < key_of(pmin, coords(R, pmin));
    const bool pmax_L = key_of(pmax, coords(R, pmax)) < key_of(pmax, coords(L, pmax));

    int base;
    if (L.n == 1 && R.n == 1) {
      base = new_edge(R.v, L.v);
    } else if (L.n == 1) {
      const XY x = q_[L.v];
      int rdi = R.e[rmin];
      while (right_of(x, rdi)) rdi = h_[rdi ^ 1].onext;  // rprev
      base = new_edge(-1, L.v, rdi);
    } else if (R.n == 1) {
      const XY x = q_[R.v];
      int ldi = h_[L.e[lmax]].oprev;  // the clockwise hull edge out of L's last vertex
      while (left_of(x, ldi)) ldi = lnext(ldi);
      base = new_edge(R.v, -1, -1, ldi);
    } else {
      // The lower common tangent.
      int ldi = h_[L.e[lmax]].oprev, rdi = R.e[rmin];
      for (;;) {
        if (left_of(h_[rdi].at, ldi)) {
          ldi = lnext(ldi);
        } else if (right_of(h_[ldi].at, rdi)) {
          rdi = h_[rdi ^ 1].onext;
        } else {
          break;
        }
      }
      base = connect(rdi ^ 1, ldi);
    }
    const int low = base;  // from R to L

    // The rising bubble: base runs from R to L; the next cross edge ends at
    // the candidate of L or R whose circle with base is empty. The tests
    // whose outcome is close to random (which candidates are valid, which
    // one wins) are computed on both sides and combined without branches;
    // only the rare deletions branch. All four tests of a step share the
    // base, so they are evaluated relative to its origin (RelativeTo).
    //
    // A step changes one side only, so each side's candidate (lcand =
    // onext(base ^ 1), rcand = oprev(base)), its end (l1, r1) and the end of
    // the edge after it (l2, r2) are carried from step to step; only the
    // taken side's are read anew: its next candidate is onext(lcand ^ 1) or
    // oprev(rcand ^ 1), as connect links it. (The new cross edge goes into
    // the rings between the base and the kept side's candidate, and between
    // the taken candidate's twin and the next one, changing none of the
    // links read; a deletion changes its own side's only, and that side is
    // read again.)
    XY bo = h_[base].at, bd = h_[base ^ 1].at;
    int lcand = h_[base ^ 1].onext, rcand = h_[base].oprev;
    XY l1_at = h_[lcand ^ 1].at, l2_at = h_[h_[lcand].onext ^ 1].at;
    XY r1_at = h_[rcand ^ 1].at, r2_at = h_[h_[rcand].oprev ^ 1].at;
    long long steps = 0;
    for (;;) {
      const RelativeTo rel(bo, bd);
      Rel l1 = rel(l1_at), r1 = rel(r1_at);
      const bool lvalid = l1.valid(), rvalid = r1.valid();
      const bool ldel = lvalid & (rel.in_circle(l1, rel(l2_at)) > 0);
      const bool rdel = rvalid & (rel.in_circle(r1, rel(r2_at)) > 0);
      ++steps;
      if (ldel) [[unlikely]] {
        lcand = condemn(lcand, rel, true);
        l1_at = h_[lcand ^ 1].at;
        l2_at = h_[h_[lcand].onext ^ 1].at;
        l1 = rel(l1_at);
      }
      if (rdel) [[unlikely]] {
        rcand = condemn(rcand, rel, false);
        r1_at = h_[rcand ^ 1].at;
        r2_at = h_[h_[rcand].oprev ^ 1].at;
        r1 = rel(r1_at);
      }
      if (!(lvalid | rvalid)) break;
      // in_circle(l1, bd, bo, r1) > 0: r1 inside the circle of l1.
      const bool take_right = (!lvalid) | (rvalid & (rel.in_circle(l1, r1) > 0));
      // Right: the new base runs from r1 to bd; left: from bo to l1.
      const int a = take_right ? rcand : base ^ 1;
      const int b = take_right ? base ^ 1 : lcand ^ 1;
      const int next = take_right ? h_[rcand ^ 1].oprev : h_[lcand ^ 1].onext;  // read before connect
      base = connect(a, b);
      bo = take_right ? r1_at : bo;
      bd = take_right ? bd : l1_at;
      const XY p1 = h_[next ^ 1].at, p2 = h_[(take_right ? h_[next].oprev : h_[next].onext) ^ 1].at;
      rcand = take_right ? next : rcand;
      r1_at = take_right ? p1 : r1_at;
      r2_at = take_right ? p2 : r2_at;
      lcand = take_right ? lcand : next;
      l1_at = take_right ? l1_at : p1;
      l2_at = take_right ? l2_at : p2;
    }
    const int up = base;  // the upper common tangent, from R to L
    incircle_tests_ += 3 * steps;

    // The merged piece's extremes. A hull vertex of L other than the lower
    // tangent's end keeps its counter-clockwise hull edge, and so does a
    // hull vertex of R other than the upper tangent's start; at those two
    // the tangent is the edge.
    const int lL = h_[low ^ 1].org, uR = h_[up].org;
    const auto from_L = [&](int k) { return lv[k] == lL ? low ^ 1 : L.e[k]; };
    const auto from_R = [&](int k) { return rv[k] == uR ? up : R.e[k]; };
    Piece P;
    P.n = L.n + R.n;
    P.e[rmin] = from_L(rmin);
    P.e[lmax] = from_R(lmax);
    P.e[pmin] = pmin_L ? from_L(pmin) : from_R(pmin);
    P.e[pmax] = pmax_L ? from_L(pmax) : from_R(pmax);
    return P;
  }

 private:
  // cand (out of a base end, left: of L, counterclockwise next onext;
  // right: of R, oprev) has the next candidate in its circle with the base:
  // deletes it and every following one that fails the same way. Returns the
  // first that passes. (Everything by value. Inlined: 2–3 % faster on the
  // KITTI-like sets than a call that kept the step state in registers,
  // 2026-12-24.)
  int condemn(int cand, const RelativeTo rel, bool left) {
    for (;;) {
      const int next = left ? h_[cand].onext : h_[cand].oprev;
      remove(cand);
      cand = next;
      const Rel c1 = rel(h_[cand ^ 1].at);
      ++incircle_tests_;
      if (rel.in_circle(c1, rel(h_[(left ? h_[cand].onext : h_[cand].oprev) ^ 1].at)) <= 0) return cand;
    }
  }

  int vertex(const Piece& s, int k) const { return s.n == 1 ? id_[s.v] : h_[s.e[k]].org; }
  XY coords(const Piece& s, int k) const { return s.n == 1 ? q_[s.v] : h_[s.e[k]].at; }
  // x strictly left / right of the directed line of e.
  bool left_of(XY x, int e) const { return orient(x, h_[e].at, h_[e ^ 1].at) > 0; }
  bool right_of(XY x, int e) const { return orient(x, h_[e ^ 1].at, h_[e].at) > 0; }

  // A free slot pair: a deleted edge's if there is one (no branch).
  int alloc() {
    const bool reuse = free_ >= 0;
    const int e = reuse ? free_ : used_;
    free_ = reuse ? h_[e].oprev : free_;
    used_ += reuse ? 0 : 2;
    return e;
  }

  // A new edge between placed points a and b (a lone vertex each), or from
  // org(after_a) (a = -1: inserted after after_a's predecessor, so that it
  // precedes after_a counter-clockwise) to a placed point b, or from a
  // placed point a to org(after_b) (b = -1: inserted after after_b).
  int new_edge(int a, int b, int before = -1, int after_b = -1) {
    const int e = alloc();
    if (before >= 0) {  // org(before) -> b
      const int p = h_[before].oprev;
      h_[e] = {h_[before].org, before, p, h_[before].at};
      h_[p].onext = e;
      h_[before].oprev = e;
      h_[e ^ 1] = {id_[b], e ^ 1, e ^ 1, q_[b]};
    } else if (after_b >= 0) {  // a -> org(after_b)
      h_[e] = {id_[a], e, e, q_[a]};
      const int n = h_[after_b].onext;
      h_[e ^ 1] = {h_[after_b].org, n, after_b, h_[after_b].at};
      h_[after_b].onext = e ^ 1;
      h_[n].oprev = e ^ 1;
    } else {
      h_[e] = {id_[a], e, e, q_[a]};
      h_[e ^ 1] = {id_[b], e ^ 1, e ^ 1, q_[b]};
    }
    return e;
  }

  // A new edge from dest(a) to org(b), in the left face of a and of b:
  // Guibas and Stolfi's connect, with each splice an insertion into a ring
  // (after lnext(a) = oprev(a ^ 1) at dest(a), after b at org(b)).
  int connect(int a, int b) {
    const int as = a ^ 1;
    const int x = h_[as].oprev, bn = h_[b].onext;
    const int e = alloc();
    h_[e] = {h_[as].org, as, x, h_[as].at};
    h_[e ^ 1] = {h_[b].org, bn, b, h_[b].at};
    h_[x].onext = e;
    h_[as].oprev = e;
    h_[b].onext = e ^ 1;
    h_[bn].oprev = e ^ 1;
    return e;
  }

  void remove(int e) {
    for (const int f : {e, e ^ 1}) {
      const int p = h_[f].oprev, n = h_[f].onext;
      h_[p].onext = n;
      h_[n].oprev = p;
      h_[f].org = -1;
    }
    h_[e].oprev = free_;
    free_ = e;
    ++deleted_;
  }

  // 2 or 3 placed points from lo.
  Piece base(int lo, int n) {
    Piece s;
    s.n = n;
    int ccw[3];  // the counter-clockwise hull edge out of lo + i
    const int ab = new_edge(lo, lo + 1);
    if (n == 2) {
      ccw[0] = ab;
      ccw[1] = ab ^ 1;
    } else {
      const int bc = new_edge(lo + 1, lo + 2);
      // Join the rings at b: ab ^ 1 and bc, two edges either way round.
      h_[ab ^ 1].onext = h_[ab ^ 1].oprev = bc;
      h_[bc].onext = h_[bc].oprev = ab ^ 1;
      const std::int32_t o = orient(q_[lo], q_[lo + 1], q_[lo + 2]);
      if (o == 0) {  // collinear, b between a and c: never an extreme
        ccw[0] = ab;
        ccw[1] = -1;
        ccw[2] = bc ^ 1;
      } else {
        const int ca = connect(bc, ab);
        if (o > 0) {
          ccw[0] = ab, ccw[1] = bc, ccw[2] = ca;
        } else {
          ccw[0] = ca ^ 1, ccw[1] = ab ^ 1, ccw[2] = bc ^ 1;
        }
      }
    }
    // The run is in the (y, -x) order: its first and last points are the
    // extremes in that order.
    int xmin = 0, xmax = 0;
    for (int i = 1; i < n; ++i) {
      const std::int32_t k = x_key(q_[lo + i]);
      xmin = k < x_key(q_[lo + xmin]) ? i : xmin;
      xmax = k > x_key(q_[lo + xmax]) ? i : xmax;
    }
    s.e[kXMin] = ccw[xmin];
    s.e[kXMax] = ccw[xmax];
    s.e[kYMin] = ccw[0];
    s.e[kYMax] = ccw[n - 1];
    return s;
  }

  const XY* q_;
  const int* id_;
  HalfEdge* h_;
  int used_ = 0, free_ = -1;
  long long incircle_tests_ = 0, deleted_ = 0;
};

// The k-d tree over the cells [cx0, cx1) x [cy0, cy1), each node split
// across its longer side at the middle cell, and a node with at most
// kLeafPoints points (or a single cell) a leaf: ranks the leaves in tree
// order, every cell with its leaf's rank (number_leaves), or triangulates
// the leaves in that order (solve). sat: the cells' point counts summed
// over [0, cx) x [0, cy), (gw + 1) per row.
class CellTree {
 public:
  CellTree(std::vector<int>& rank, std::vector<int>& start, const std::vector<int>& sat, int gw)
      : rank_(rank), start_(start), sat_(sat), gw_(gw) {}

  int leaves() const { return next_; }

  // Also start[r + 1]: leaf r's point count.
  void number_leaves(int cx0, int cx1, int cy0, int cy1) {
    int count;
    if (leaf(cx0, cx1, cy0, cy1, count)) {
      const int r = next_++;
      start_[static_cast<std::size_t>(r) + 1] = count;
      for (int cy = cy0; cy < cy1; ++cy)
        for (int cx = cx0; cx < cx1; ++cx) rank_[static_cast<std::size_t>(cy) * gw_ + cx] = r;
    } else if (cx1 - cx0 >= cy1 - cy0) {
      const int cm = (cx0 + cx1) / 2;
      number_leaves(cx0, cm, cy0, cy1);
      number_leaves(cm, cx1, cy0, cy1);
    } else {
      const int cm = (cy0 + cy1) / 2;
      number_leaves(cx0, cx1, cy0, cm);
      number_leaves(cx0, cx1, cm, cy1);
    }
  }

  Piece solve(Triangulator& t, int cx0, int cx1, int cy0, int cy1) {
    int count;
    if (leaf(cx0, cx1, cy0, cy1, count)) {
      const int r = rank_[static_cast<std::size_t>(cy0) * gw_ + cx0];
      return t.run(start_[r], start_[r + 1]);
    }
    if (cx1 - cx0 >= cy1 - cy0) {
      const int cm = (cx0 + cx1) / 2;
      const Piece l = solve(t, cx0, cm, cy0, cy1);
      const Piece r = solve(t, cm, cx1, cy0, cy1);
      return t.merge(l, r, true);
    }
    const int cm = (cy0 + cy1) / 2;
    const Piece top = solve(t, cx0, cx1, cy0, cm);
    const Piece bottom = solve(t, cx0, cx1, cm, cy1);
    return t.merge(top, bottom, false);
  }

 private:
  bool leaf(int cx0, int cx1, int cy0, int cy1, int& count) const {
    const int w = gw_ + 1;
    count = sat_[static_cast<std::size_t>(cy1) * w + cx1] - sat_[static_cast<std::size_t>(cy0) * w + cx1] -
                      sat_[static_cast<std::size_t>(cy1) * w + cx0] + sat_[static_cast<std::size_t>(cy0) * w + cx0];
    return count <= kLeafPoints || (cx1 - cx0 == 1 && cy1 - cy0 == 1);
  }

  std::vector<int>& rank_;
  std::vector<int>& start_;
  const std::vector<int>& sat_;
  int gw_, next_ = 0;
};

// floor((v - lo) / cell) for v in lo..hi: a table instead of a division per point.
void cell_table(std::vector<int>& t, int lo, int hi, int cell) {
  t.resize(static_cast<std::size_t>(hi - lo + 1));
  for (int v = 0, c = 0, r = 0; v <= hi - lo; ++v) {
    t[v] = c;
    if (++r == cell) r = 0, ++c;
  }
}

[[noreturn]] void bad_point(std::size_t i, const SupportPoint& q) {
  throw std::invalid_argument("delaunay: point " + std::to_string(i) + " (" + std::to_string(q.x) + ", " +
                              std::to_string(q.y) + ") outside 0.." + std::to_string(kDelaunayMaxCoord));
}

}  // namespace

std::int64_t orient2d(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c) {
  return static_cast<std::int64_t>(b.x - a.x) * (c.y - a.y) - static_cast<std::int64_t>(b.y - a.y) * (c.x - a.x);
}

std::int64_t incircle(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c, const SupportPoint& d) {
  const std::int64_t adx = a.x - d.x, ady = a.y - d.y;
  const std::int64_t bdx = b.x - d.x, bdy = b.y - d.y;
  const std::int64_t cdx = c.x - d.x, cdy = c.y - d.y;
  const std::int64_t al = adx * adx + ady * ady;
  const std::int64_t bl = bdx * bdx + bdy * bdy;
  const std::int64_t cl = cdx * cdx + cdy * cdy;
  return al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady);
}

namespace {
Workspace& workspace() {
  static thread_local Workspace ws;
  return ws;
}

// v.size() >= n, its pages written (a resize that grows value-initializes).
template <typename T>
void grow(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}
}  // namespace

void delaunay_reserve(std::size_t points, int width, int height) {
  Workspace& ws = workspace();
  const std::size_t slots = 6 * points + 8 + kAlignSlack;  // as Triangulator
  grow(ws.key, points);
  grow(ws.p, points);
  grow(ws.q, points);
  for (auto* v : {&ws.orig, &ws.id, &ws.at}) grow(*v, points);
  // Cells of about kPointsPerCell points: at most one per point, or per pixel
  // of a small frame.
  const int w = std::max(width, 1), h = std::max(height, 1);
  const std::size_t cells = std::min(points, static_cast<std::size_t>(w) * h) + 1;
  for (auto* v : {&ws.rank, &ws.start, &ws.next}) grow(*v, cells + 1);
  // The summed counts: a row and a column more than the cells' grid, which
  // is at most the frame's.
  grow(ws.sat, cells + static_cast<std::size_t>(w) + h + 2);
  grow(ws.col_cell, static_cast<std::size_t>(w));
  grow(ws.row_cell, static_cast<std::size_t>(h));
  grow(ws.h, slots);
}

void delaunay_triangulate(const std::vector<SupportPoint>& pts, std::vector<Triangle>& out, DelaunayStats* stats) {
  Workspace& ws = workspace();
  DelaunayStats st;
  st.input_points = static_cast<int>(pts.size());
  // out keeps its size from the last call until the triangles are written
  // (so that growing it zeroes only what the last call did not hold); every
  // early exit empties it.

  // Distinct points in raster order (p) and their input indices (orig):
  // the first occurrence of each (x, y) in input order.
  const std::size_t n = pts.size();
  std::vector<XY>& p = ws.p;
  std::vector<int>& orig = ws.orig;
  p.resize(n);
  orig.resize(n);
  int m = 0, min_x = kDelaunayMaxCoord, max_x = 0;
  const auto keep = [&](int i) {
    const XY v{static_cast<std::int16_t>(pts[i].x), static_cast<std::int16_t>(pts[i].y)};
    const bool dup = m > 0 && p[m - 1].x == v.x && p[m - 1].y == v.y;
    p[m] = v;
    orig[m] = i;
    m += !dup;
    min_x = std::min<int>(min_x, v.x);
    max_x = std::max<int>(max_x, v.x);
  };
  // One pass: the range check, whether the input is in raster order
  // already, and the points kept as if it were (the F4 stream is).
  bool raster = true;
  for (std::size_t i = 0; i < n; ++i) {
    const SupportPoint& q = pts[i];
    if (static_cast<unsigned>(q.x) > static_cast<unsigned>(kDelaunayMaxCoord) ||
        static_cast<unsigned>(q.y) > static_cast<unsigned>(kDelaunayMaxCoord)) {
      out.clear();
      bad_point(i, q);
    }
    if (i > 0) raster &= (pts[i - 1].y < q.y) | ((pts[i - 1].y == q.y) & (pts[i - 1].x <= q.x));
    keep(static_cast<int>(i));
  }
  if (!raster) {  // sorted, and kept again
    m = 0, min_x = kDelaunayMaxCoord, max_x = 0;
    std::vector<std::uint64_t>& key = ws.key;
    key.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      key[i] = (static_cast<std::uint64_t>(pts[i].y) << 46) | (static_cast<std::uint64_t>(pts[i].x) << 32) | i;
    const auto sorted_end = std::is_sorted_until(key.begin(), key.end());
    std::sort(sorted_end, key.end());
    std::inplace_merge(key.begin(), sorted_end, key.end());
    for (std::size_t i = 0; i < n; ++i) keep(static_cast<int>(key[i] & 0xFFFFFFFFu));
  }
  st.duplicates = static_cast<int>(n) - m;
  if (m < 3) {
    st.degenerate = true;
    out.clear();
    if (stats) *stats = st;
    return;
  }

  // Cells of cell x cell pixels, about kPointsPerCell points each.
  const int min_y = p[0].y, max_y = p[m - 1].y;
  const std::int64_t area = static_cast<std::int64_t>(max_x - min_x + 1) * (max_y - min_y + 1);
  int cell = 1;
  while (static_cast<std::int64_t>(cell + 1) * (cell + 1) * m <= kPointsPerCell * area) ++cell;
  cell_table(ws.col_cell, min_x, max_x, cell);
  cell_table(ws.row_cell, min_y, max_y, cell);
  const int gw = ws.col_cell.back() + 1, gh = ws.row_cell.back() + 1;
  const std::size_t cells = static_cast<std::size_t>(gw) * gh;
  std::vector<int>& rank = ws.rank;
  std::vector<int>& start = ws.start;
  std::vector<int>& sat = ws.sat;
  std::vector<int>& at = ws.at;
  at.resize(m);
  rank.assign(cells, 0);
  const int* col_cell = ws.col_cell.data() - min_x;
  for (int i = 0; i < m; ++i) {
    const int c = ws.row_cell[p[i].y - min_y] * gw + col_cell[p[i].x];
    at[i] = c;
    ++rank[c];
  }
  // Summed counts, then the leaves ranked (rank[] reused: it held the counts).
  sat.assign(static_cast<std::size_t>(gw + 1) * (gh + 1), 0);
  for (int cy = 0; cy < gh; ++cy) {
    int row = 0;
    const int* s0 = sat.data() + static_cast<std::size_t>(cy) * (gw + 1);
    int* s1 = sat.data() + static_cast<std::size_t>(cy + 1) * (gw + 1);
    for (int cx = 0; cx < gw; ++cx) {
      row += rank[static_cast<std::size_t>(cy) * gw + cx];
      s1[cx + 1] = s0[cx + 1] + row;
    }
  }
  start.resize(cells + 1);
  start[0] = 0;
  CellTree tree(rank, start, sat, gw);
  tree.number_leaves(0, gw, 0, gh);
  // Counting sort by leaf rank; within a leaf rows in order, each row right
  // to left (the (y, -x) order).
  const int leaves = tree.leaves();
  for (int r = 0; r < leaves; ++r) start[r + 1] += start[r];
  ws.next.assign(start.begin(), start.begin() + leaves);
  ws.q.resize(m);
  ws.id.resize(m);
  for (int i = 0; i < m;) {
    int j = i + 1;
    while (j < m && p[j].y == p[i].y) ++j;
    for (int k = j - 1; k >= i; --k) {
      const int pos = ws.next[rank[at[k]]]++;
      ws.q[pos] = p[k];
      ws.id[pos] = orig[k];
    }
    i = j;
  }

  Triangulator tri(ws, m);
  const Piece all = tree.solve(tri, 0, gw, 0, gh);

  // The outer face, walked from the hull edge out of the first vertex in
  // (x, y) order (outer face on its right, so on the left of its twin), each
  // of its half-edges sealed for the extraction below.
  {
    const int e0 = all.e[kXMin] ^ 1;
    int e = e0, corners = 0;
    do {
      const int nx = tri.lnext(e);
      tri.seal_outer(e);
      corners += orient(tri.at(e), tri.at(e ^ 1), tri.at(nx ^ 1)) != 0;
      e = nx;
    } while (e != e0);
    st.hull_vertices = corners;
  }
  // Every inner face is a triangle: the left face of e is (org(e),
  // dest(e), dest(onext(e))). It is written once, at the half-edge from its
  // smallest vertex. One sequential pass over the edges: the half-edge from
  // the smaller end of each, and its third vertex (a load from elsewhere in
  // the edge store), counted when the triangle starts at its smallest
  // vertex. A deleted edge has org -1 and a sealed outer half-edge third
  // vertex 0, so that one unsigned comparison drops both. No branch on the
  // tests (their outcome is random). Written into out directly, then cut to
  // the count: 2m - 2 - h triangles with h >= 3 hull points, and every slot
  // written at most one past the count, so 2m suffice.
  out.resize(2 * static_cast<std::size_t>(m));
  Triangle* tris = out.data();
  int count = 0;
  for (int e = 0; e < tri.slots(); e += 2) {
    const int a0 = tri.org(e), b0 = tri.org(e + 1);
    const int f = e | static_cast<int>(b0 < a0);
    const int a = tri.org(f), b = tri.org(f ^ 1), c = tri.org(tri.onext(f) ^ 1);
    tris[count] = {a, b, c};
    count += static_cast<unsigned>(a) < static_cast<unsigned>(c);
  }
  out.resize(count);
  st.triangles = count;
  st.degenerate = count == 0;
  if (st.degenerate) st.hull_vertices = 0;
  st.flips = tri.deleted();
  st.walk_steps = tri.incircle_tests();
  if (stats) *stats = st;
}

std::vector<Triangle> delaunay_triangulate(const std::vector<SupportPoint>& pts, DelaunayStats* stats) {
  std::vector<Triangle> out;
  delaunay_triangulate(pts, out, stats);
  return out;
}

}  // namespace elas
