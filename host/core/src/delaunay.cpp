// H3 — exact incremental Delaunay triangulation (docs/delaunay.md).
//
// 1. Points are keyed (y, x, index) and sorted (an O(n) check on raster
//    input); equal (x, y) are adjacent then and all but the first dropped.
// 2. The strictly convex hull (monotone chain over the row extremes) is
//    triangulated as a fan and made Delaunay by Lawson flips.
// 3. Every other point is inside that hull or on its boundary. The points
//    are inserted in deterministic biased-randomized rounds swept down the
//    frame together (coarse rounds leading), each located by a visibility
//    walk from a triangle of a recently inserted vertex nearby, split in
//    (1 -> 3, or 2 -> 4 / 1 -> 2 on an edge) and the triangulation restored
//    by Lawson flips.
// Hull first: no point is ever inserted outside the triangulation. Rounds:
// no point is inserted next to the long thin fans that plain raster order
// leaves below the current row (6-15 flips per point instead of 1.5-3).
#include "elas/delaunay.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace elas {

namespace {

struct Pt {
  std::int32_t x, y;
};

inline std::int64_t orient(const Pt& a, const Pt& b, const Pt& c) {
  return static_cast<std::int64_t>(b.x - a.x) * (c.y - a.y) - static_cast<std::int64_t>(b.y - a.y) * (c.x - a.x);
}

inline std::int64_t in_circle(const Pt& a, const Pt& b, const Pt& c, const Pt& d) {
  const std::int64_t adx = a.x - d.x, ady = a.y - d.y;
  const std::int64_t bdx = b.x - d.x, bdy = b.y - d.y;
  const std::int64_t cdx = c.x - d.x, cdy = c.y - d.y;
  const std::int64_t al = adx * adx + ady * ady;
  const std::int64_t bl = bdx * bdx + bdy * bdy;
  const std::int64_t cl = cdx * cdx + cdy * cdy;
  return al * (bdx * cdy - cdx * bdy) + bl * (cdx * ady - adx * cdy) + cl * (adx * bdy - bdx * ady);
}

// Buffers kept from call to call (one set per thread): on this kind of
// machine, faulting in a few MB of fresh pages per frame costs as much as
// the triangulation itself.
struct Workspace {
  std::vector<std::uint64_t> key;
  std::vector<Pt> p;
  std::vector<int> orig, hull, order, start, cell_vertex, col_vertex, round_vertex, per_round, off;
  std::vector<std::uint8_t> round;
  std::vector<char> is_hull;
  std::vector<int> d, vt, stack;
};

template <class T>
void ensure(std::vector<T>& v, std::size_t n) {
  if (v.size() < n) v.resize(n);
}

// Half-edge k (0..2) of triangle t has id e = 4 t + k and runs from vertex
// k to vertex k + 1 (mod 3). A triangle is 8 ints, its three vertices, a
// spare, the three twin half-edges (-1: hull edge), a spare: one 32-byte
// block per triangle.
inline int next_edge(int e) { return (e & 3) == 2 ? e - 2 : e + 1; }
inline int prev_edge(int e) { return (e & 3) == 0 ? e + 2 : e - 1; }
inline int tri_of(int e) { return e >> 2; }

// The Lawson flip stack: a plain array over a workspace vector, grown
// rarely (out of line), so pushes and pops stay a store and a load.
class EdgeStack {
 public:
  explicit EdgeStack(std::vector<int>& buf) : buf_(buf) {
    ensure(buf_, 256);
    data_ = buf_.data();
    cap_ = buf_.size();
  }
  bool empty() const { return n_ == 0; }
  int pop() { return data_[--n_]; }
  void push(int e) {
    if (n_ == cap_) grow();
    data_[n_++] = e;
  }

 private:
  void grow() {
    buf_.resize(2 * cap_);
    data_ = buf_.data();
    cap_ = buf_.size();
  }
  std::vector<int>& buf_;
  int* data_;
  std::size_t n_ = 0, cap_;
};

// Triangle slots are rewritten in place by flips, never freed, so any slot
// is a valid place to start a walk.
class Mesh {
 public:
  Mesh(Workspace& ws, const std::vector<Pt>& pts, int max_triangles)
      : p_(pts.data()), max_triangles_(max_triangles), stack_(ws.stack) {
    ensure(ws.d, 8 * static_cast<std::size_t>(max_triangles));
    ensure(ws.vt, pts.size());
    d_ = ws.d.data();
    vt_ = ws.vt.data();
    std::fill(vt_, vt_ + pts.size(), -1);
  }

  int triangles() const { return nt_; }
  int vertex(int t, int k) const { return d_[8 * t + k]; }
  // A triangle incident to inserted vertex v (kept up to date by every
  // split and flip).
  int triangle_of(int v) const { return vt_[v]; }
  long long flips() const { return flips_; }
  long long walk_steps() const { return steps_; }

  // Fan over a strictly convex polygon given with orient > 0, then Lawson.
  void init_convex(const std::vector<int>& hull) {
    const int h = static_cast<int>(hull.size());
    for (int i = 1; i + 1 < h; ++i) {
      const int t = add(hull[0], hull[i], hull[i + 1]);
      if (i > 1) link(4 * t, 4 * (t - 1) + 2);
    }
    for (int t = 0; t < nt_; ++t)
      for (int k = 0; k < 3; ++k)
        if (twin(4 * t + k) > 4 * t + k) stack_.push(4 * t + k);
    legalize(true);
  }

  // Inserts vertex v, locating it from triangle `start`.
  void insert(int v, int start) {
    int on_edge = -1;
    const int t = locate(start, p_[v], on_edge);
    if (on_edge < 0) {
      split_triangle(t, v);
    } else {
      split_edge(on_edge, v);
    }
    legalize(false);
  }

 private:
  int& vert(int e) { return d_[e + (e & ~3)]; }
  int& twin(int e) { return d_[e + (e & ~3) + 4]; }

  int add(int a, int b, int c) {
    if (nt_ >= max_triangles_) throw std::logic_error("delaunay: triangle store overflow");
    const int t = nt_++;
    int* q = d_ + 8 * static_cast<std::size_t>(t);
    q[0] = a;
    q[1] = b;
    q[2] = c;
    q[4] = q[5] = q[6] = -1;
    vt_[a] = vt_[b] = vt_[c] = t;
    return t;
  }

  void link(int e, int f) {
    twin(e) = f;
    if (f >= 0) twin(f) = e;
  }

  // Visibility walk; valid because the triangulation is Delaunay between
  // insertions (no cycles, Edelsbrunner). The walk never leaves the hull:
  // every point is inside it. on_edge: the half-edge q lies on, else -1.
  int locate(int t, const Pt& q, int& on_edge) {
    const long long limit = 4LL * nt_ + 16;
    for (long long step = 0; step < limit; ++step) {
      const int* tri = d_ + 8 * static_cast<std::size_t>(t);
      const Pt &a = p_[tri[0]], &b = p_[tri[1]], &c = p_[tri[2]];
      // All three sides at once (no early exit: fewer mispredicted branches).
      const std::int64_t o0 = orient(a, b, q), o1 = orient(b, c, q), o2 = orient(c, a, q);
      const int k = o0 < 0 ? 0 : o1 < 0 ? 1 : o2 < 0 ? 2 : -1;
      if (k < 0) {
        const int zeros = (o0 == 0) + (o1 == 0) + (o2 == 0);
        if (zeros > 1) throw std::logic_error("delaunay: point coincides with a vertex (duplicate not removed)");
        on_edge = zeros == 0 ? -1 : 4 * t + (o0 == 0 ? 0 : o1 == 0 ? 1 : 2);
        steps_ += step;
        return t;
      }
      const int next = tri[4 + k];
      if (next < 0) throw std::logic_error("delaunay: walk left the convex hull");
      t = tri_of(next);
    }
    throw std::logic_error("delaunay: point location did not terminate");
  }

  // q strictly inside t = [a, b, c]: t -> [a, b, v], new [b, c, v], [c, a, v].
  void split_triangle(int t, int v) {
    const int e0 = 4 * t, e1 = e0 + 1, e2 = e0 + 2;
    const int a = vert(e0), b = vert(e1), c = vert(e2);
    const int h1 = twin(e1), h2 = twin(e2);
    vert(e2) = v;
    vt_[a] = vt_[b] = vt_[v] = t;
    const int t1 = add(b, c, v);
    const int t2 = add(c, a, v);
    link(4 * t1, h1);
    link(4 * t2, h2);
    link(e1, 4 * t1 + 2);
    link(4 * t1 + 1, 4 * t2 + 2);
    link(4 * t2 + 1, e2);
    stack_.push(e0);
    stack_.push(4 * t1);
    stack_.push(4 * t2);
  }

  // v strictly inside edge e = A -> B of T = [A, B, C] (and of its twin
  // f = B -> A of U = [B, A, D] if any): each side is split by split_half,
  // T -> [A, v, C] + [v, B, C], U -> [B, v, D] + [v, A, D].
  void split_edge(int e, int v) {
    const int f = twin(e);
    const int t2 = split_half(e, v);
    if (f < 0) return;  // hull edge: A -> v and v -> B stay hull edges
    const int u2 = split_half(f, v);
    link(e, 4 * u2);  // A -> v with v -> A
    link(f, 4 * t2);  // B -> v with v -> B
  }

  // The triangle [A, B, C] of half-edge e = A -> B becomes [A, v, C]; the
  // new [v, B, C] is returned (its edge v -> B left for the caller to link).
  int split_half(int e, int v) {
    const int en = next_edge(e), ep = prev_edge(e);
    const int B = vert(en), C = vert(ep);
    const int tBC = twin(en);
    vert(en) = v;
    vt_[vert(e)] = vt_[v] = tri_of(e);
    const int t2 = add(v, B, C);
    link(4 * t2 + 1, tBC);
    link(4 * t2 + 2, en);
    stack_.push(ep);
    stack_.push(4 * t2 + 1);
    return t2;
  }

  // Lawson flips over the edges on the stack. After an insertion only the
  // two edges opposite the new vertex need rechecking after a flip; in
  // general (all4) all four sides of the flipped quad do.
  void legalize(bool all4) {
    static constexpr int kNext[3] = {1, 2, 0}, kPrev[3] = {2, 0, 1};
    while (!stack_.empty()) {
      const int e = stack_.pop();
      int* T = d_ + 2 * (e & ~3);  // the record of e's triangle
      const int ke = e & 3, f = T[4 + ke];
      if (f < 0) continue;
      int* U = d_ + 2 * (f & ~3);
      const int kf = f & 3, ken = kNext[ke], kfn = kNext[kf];
      // T = [A, B, P] (e = A -> B), U = [B, A, Q] (f = B -> A).
      const int A = T[ke], B = T[ken], P = T[kPrev[ke]], Q = U[kPrev[kf]];
      if (in_circle(p_[A], p_[B], p_[P], p_[Q]) <= 0) continue;
      // Flip A-B to P-Q: T -> [A, Q, P], U -> [B, P, Q].
      const int en = (e & ~3) | ken, fn = (f & ~3) | kfn;
      const int tAQ = U[4 + kfn], tBP = T[4 + ken];
      T[ken] = Q;
      U[kfn] = P;
      vt_[A] = e >> 2;
      vt_[B] = f >> 2;
      link(e, tAQ);
      link(f, tBP);
      T[4 + ken] = fn;
      U[4 + kfn] = en;
      ++flips_;
      stack_.push(e);
      stack_.push((f & ~3) | kPrev[kf]);
      if (all4) {
        stack_.push((e & ~3) | kPrev[ke]);
        stack_.push(f);
      }
    }
  }

  const Pt* p_;
  int* d_ = nullptr;   // 8 ints per triangle
  int* vt_ = nullptr;  // per vertex
  int max_triangles_, nt_ = 0;
  EdgeStack stack_;
  long long flips_ = 0, steps_ = 0;
};

// Strictly convex hull, with orient > 0, of points sorted by (y, x): a
// monotone chain over the candidates only, the first and last point of
// every row (a hull corner is extreme in its row). cand: scratch.
void convex_hull(const std::vector<Pt>& p, std::vector<int>& cand, std::vector<int>& h) {
  const int n = static_cast<int>(p.size());
  cand.clear();
  for (int i = 0; i < n; ++i)
    if (i == 0 || i == n - 1 || p[i - 1].y != p[i].y || p[i + 1].y != p[i].y) cand.push_back(i);
  const int c = static_cast<int>(cand.size());
  h.resize(2 * static_cast<std::size_t>(c) + 1);
  int k = 0;
  for (int j = 0; j < c; ++j) {
    const int i = cand[j];
    while (k >= 2 && orient(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  for (int j = c - 2, lower = k + 1; j >= 0; --j) {
    const int i = cand[j];
    while (k >= lower && orient(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  h.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
}

// A fixed mix of the coordinates: the insertion rounds depend on the points
// only, not on their order or on a random generator.
inline std::uint32_t point_hash(const Pt& q) {
  std::uint32_t h = static_cast<std::uint32_t>(q.x) * 0x9E3779B1u ^ static_cast<std::uint32_t>(q.y) * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return h;
}

inline int isqrt(std::int64_t v) {  // floor(sqrt(v)), v >= 0
  std::int64_t r = 0;
  while ((r + 1) * (r + 1) <= v) ++r;
  return static_cast<int>(r);
}

inline int trailing_zeros(std::uint32_t v) {  // v != 0
#if defined(__GNUC__)
  return __builtin_ctz(v);
#else
  int n = 0;
  for (; !(v & 1u); v >>= 1) ++n;
  return n;
#endif
}

}  // namespace

std::int64_t orient2d(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c) {
  return orient({a.x, a.y}, {b.x, b.y}, {c.x, c.y});
}

std::int64_t incircle(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c, const SupportPoint& d) {
  return in_circle({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, {d.x, d.y});
}

void delaunay_triangulate(const std::vector<SupportPoint>& pts, std::vector<Triangle>& out, DelaunayStats* stats) {
  static thread_local Workspace ws;
  DelaunayStats st;
  st.input_points = static_cast<int>(pts.size());
  out.clear();

  // Keys (y, x, index): sorted on raster input already.
  const std::size_t n = pts.size();
  std::vector<std::uint64_t>& key = ws.key;
  key.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SupportPoint& q = pts[i];
    if (q.x < 0 || q.y < 0 || q.x > kDelaunayMaxCoord || q.y > kDelaunayMaxCoord)
      throw std::invalid_argument("delaunay: point " + std::to_string(i) + " (" + std::to_string(q.x) + ", " +
                                  std::to_string(q.y) + ") outside 0.." + std::to_string(kDelaunayMaxCoord));
    key[i] = (static_cast<std::uint64_t>(q.y) << 46) | (static_cast<std::uint64_t>(q.x) << 32) | i;
  }
  const auto sorted_end = std::is_sorted_until(key.begin(), key.end());
  if (sorted_end != key.end()) {
    std::sort(sorted_end, key.end());
    std::inplace_merge(key.begin(), sorted_end, key.end());
  }

  // Unique points in sorted order and their input indices.
  std::vector<Pt>& p = ws.p;
  std::vector<int>& orig = ws.orig;
  p.clear();
  orig.clear();
  const std::uint64_t kPos = ~std::uint64_t{0} << 32;
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && (key[i] & kPos) == (key[i - 1] & kPos)) {
      ++st.duplicates;
      continue;
    }
    const int idx = static_cast<int>(key[i] & 0xFFFFFFFFu);
    p.push_back({pts[idx].x, pts[idx].y});
    orig.push_back(idx);
  }

  std::vector<int>& hull = ws.hull;
  hull.clear();
  if (p.size() >= 3) convex_hull(p, ws.order, hull);  // order: free until later
  if (hull.size() < 3) {
    st.degenerate = true;
    if (stats) *stats = st;
    return;
  }
  st.hull_vertices = static_cast<int>(hull.size());

  const int m = static_cast<int>(p.size());
  const int max_x = std::max_element(p.begin(), p.end(), [](const Pt& a, const Pt& b) { return a.x < b.x; })->x;
  std::vector<char>& is_hull = ws.is_hull;
  is_hull.assign(m, 0);
  for (int v : hull) is_hull[v] = 1;

  // Insertion order: rounds of a deterministic biased-randomized order
  // (round 0 ~ 16 points, each later round doubles the density), each round
  // in raster order, the rounds swept down the frame together with coarser
  // rounds leading: round r runs lead(r) rows ahead of round r + 1, lead(r)
  // about twice round r's point spacing. Every point is then inserted into
  // a triangulation already filled around it at about half its density (no
  // long thin fans below a raster front), and the rows being worked on stay
  // a narrow band (cache). docs/delaunay.md.
  int levels = 0;
  while ((32 << levels) < m && levels < 30) ++levels;
  std::vector<std::uint8_t>& round = ws.round;
  round.resize(m);
  std::vector<int>& per_round = ws.per_round;
  per_round.assign(levels + 1, 0);
  int min_y = kDelaunayMaxCoord, max_y = 0, min_x = kDelaunayMaxCoord;
  for (int v = 0; v < m; ++v) {
    const int tz = trailing_zeros(point_hash(p[v]) | (1u << levels));
    round[v] = static_cast<std::uint8_t>(levels - tz);
    ++per_round[round[v]];
    min_x = std::min(min_x, p[v].x);
    min_y = std::min(min_y, p[v].y);
    max_y = std::max(max_y, p[v].y);
  }
  // off[r]: how many rows round r runs ahead of the last round.
  const std::int64_t area = static_cast<std::int64_t>(max_x - min_x + 1) * (max_y - min_y + 1);
  std::vector<int>& off = ws.off;
  off.assign(levels + 1, 0);
  for (int r = levels - 1, seen = m - per_round[levels]; r >= 0; seen -= per_round[r], --r)
    off[r] = off[r + 1] + 2 * isqrt(area / std::max(1, seen));
  std::vector<int>& order = ws.order;
  {
    const int keys = max_y - min_y + off[0] + 2;
    std::vector<int>& start = ws.start;
    start.assign(keys + 1, 0);
    const auto key_of = [&](int v) { return p[v].y - min_y + off[0] - off[round[v]]; };
    for (int v = 0; v < m; ++v)
      if (!is_hull[v]) ++start[key_of(v) + 1];
    for (int k = 0; k < keys; ++k) start[k + 1] += start[k];
    order.resize(start[keys]);
    for (int v = 0; v < m; ++v)
      if (!is_hull[v]) order[start[key_of(v)]++] = v;
  }
  // A triangulation of m points with h of them on the hull has 2m - 2 - h
  // <= 2m - 5 triangles.
  Mesh mesh(ws, p, 2 * m);
  mesh.init_convex(hull);
  // Where to start each walk: at a triangle of the last vertex inserted in
  // the point's grid cell (cells about 1.5 point spacings wide; coarser
  // rounds have usually put one there already), else of the nearer of the
  // round's previous vertex and its last one in the same 16-pixel column.
  int shift = 0;
  while (shift < 10 && (std::int64_t{4} << (2 * shift)) * m < 9 * area) ++shift;
  const int gw = ((max_x - min_x) >> shift) + 1;
  std::vector<int>& cell_vertex = ws.cell_vertex;
  cell_vertex.assign(static_cast<std::size_t>(gw) * (((max_y - min_y) >> shift) + 1), -1);
  const int cols = (max_x >> 4) + 1;
  std::vector<int>& col_vertex = ws.col_vertex;
  std::vector<int>& round_vertex = ws.round_vertex;
  col_vertex.assign(static_cast<std::size_t>(levels + 1) * cols, -1);
  round_vertex.assign(levels + 1, -1);
  for (int v : order) {
    const Pt at = p[v];
    int& gv = cell_vertex[static_cast<std::size_t>((at.y - min_y) >> shift) * gw + ((at.x - min_x) >> shift)];
    int& cv = col_vertex[static_cast<std::size_t>(round[v]) * cols + (at.x >> 4)];
    int& rv = round_vertex[round[v]];
    int from = gv;
    if (from < 0) {
      const auto dist = [&](int u) { return u < 0 ? 1 << 30 : std::abs(p[u].x - at.x) + std::abs(p[u].y - at.y); };
      from = dist(cv) <= dist(rv) ? cv : rv;
    }
    mesh.insert(v, mesh.triangle_of(from >= 0 ? from : hull[0]));
    gv = cv = rv = v;
  }
  st.flips = mesh.flips();
  st.walk_steps = mesh.walk_steps();
  st.triangles = mesh.triangles();
  out.resize(st.triangles);
  for (int t = 0; t < st.triangles; ++t)
    out[t] = {orig[mesh.vertex(t, 0)], orig[mesh.vertex(t, 1)], orig[mesh.vertex(t, 2)]};
  if (stats) *stats = st;
}

std::vector<Triangle> delaunay_triangulate(const std::vector<SupportPoint>& pts, DelaunayStats* stats) {
  std::vector<Triangle> out;
  delaunay_triangulate(pts, out, stats);
  return out;
}

}  // namespace elas
