// H3 — exact incremental Delaunay triangulation (docs/delaunay.md).
//
// 1. Points are keyed (y, x, index) and sorted (an O(n) check on raster
//    input); equal (x, y) are adjacent then and all but the first dropped.
// 2. The strictly convex hull (monotone chain on the sorted order) is
//    triangulated as a fan and made Delaunay by Lawson flips.
// 3. Every other point is inside that hull or on its boundary: it is located
//    by a visibility walk from a triangle created recently near the same x,
//    inserted (1 -> 3 split, or 2 -> 4 / 1 -> 2 on an edge) and the
//    triangulation restored by Lawson flips.
// Inserting the hull first is what keeps raster order cheap: a new row's
// first point never lies outside the current triangulation, so it is never
// joined to a whole collinear previous row (docs/delaunay.md).
#include "elas/delaunay.hpp"

#include <algorithm>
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

inline int next_edge(int e) { return e % 3 == 2 ? e - 2 : e + 1; }
inline int prev_edge(int e) { return e % 3 == 0 ? e + 2 : e - 1; }

// Triangles as half-edges: edge e of triangle e / 3 runs from vertex tv[e]
// to tv[next_edge(e)]; twin[e] is the opposite half-edge or -1 (hull).
// Triangle slots are rewritten in place by flips, never freed, so any slot
// is a valid place to start a walk.
class Mesh {
 public:
  explicit Mesh(std::vector<Pt> pts) : p_(std::move(pts)) {
    tv_.reserve(6 * p_.size());
    twin_.reserve(6 * p_.size());
  }

  int triangles() const { return static_cast<int>(tv_.size() / 3); }
  int vertex(int e) const { return tv_[e]; }
  long long flips() const { return flips_; }
  long long walk_steps() const { return steps_; }

  // Fan over a strictly convex polygon given with orient > 0, then Lawson.
  void init_convex(const std::vector<int>& hull) {
    const int h = static_cast<int>(hull.size());
    for (int i = 1; i + 1 < h; ++i) {
      const int t = add(hull[0], hull[i], hull[i + 1]);
      if (i > 1) link(3 * t, 3 * (t - 1) + 2);
    }
    for (int e = 0; e < static_cast<int>(tv_.size()); ++e)
      if (twin_[e] > e) stack_.push_back(e);
    legalize(true);
  }

  // Inserts vertex v, locating it from triangle `start`. Returns a triangle
  // incident to v.
  int insert(int v, int start) {
    int on_edge = -1;
    const int t = locate(start, p_[v], on_edge);
    if (on_edge < 0) {
      split_triangle(t, v);
    } else {
      split_edge(on_edge, v);
    }
    legalize(false);
    return t;
  }

 private:
  int add(int a, int b, int c) {
    const int t = triangles();
    tv_.push_back(a);
    tv_.push_back(b);
    tv_.push_back(c);
    twin_.insert(twin_.end(), 3, -1);
    return t;
  }

  void link(int e, int f) {
    twin_[e] = f;
    if (f >= 0) twin_[f] = e;
  }

  // Visibility walk; valid because the triangulation is Delaunay between
  // insertions (no cycles, Edelsbrunner). The walk never leaves the hull:
  // every point is inside it. on_edge: the half-edge q lies on, else -1.
  int locate(int t, const Pt& q, int& on_edge) {
    const long long limit = 4LL * triangles() + 16;
    int came = -1;  // half-edge of t we entered through: q is strictly inside it
    for (long long step = 0; step < limit; ++step) {
      int zero = -1, zeros = 0, cross = -1;
      for (int k = 0; k < 3; ++k) {
        const int e = 3 * t + k;
        if (e == came) continue;
        const std::int64_t o = orient(p_[tv_[e]], p_[tv_[next_edge(e)]], q);
        if (o < 0) {
          cross = e;
          break;
        }
        if (o == 0) {
          zero = e;
          ++zeros;
        }
      }
      if (cross < 0) {
        if (zeros > 1) throw std::logic_error("delaunay: point coincides with a vertex (duplicate not removed)");
        on_edge = zero;
        steps_ += step;
        return t;
      }
      came = twin_[cross];
      if (came < 0) throw std::logic_error("delaunay: walk left the convex hull");
      t = came / 3;
    }
    throw std::logic_error("delaunay: point location did not terminate");
  }

  // q strictly inside t = [a, b, c]: t -> [a, b, v], new [b, c, v], [c, a, v].
  void split_triangle(int t, int v) {
    const int e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const int a = tv_[e0], b = tv_[e1], c = tv_[e2];
    const int h1 = twin_[e1], h2 = twin_[e2];
    tv_[e2] = v;
    const int t1 = add(b, c, v);
    const int t2 = add(c, a, v);
    link(3 * t1, h1);
    link(3 * t2, h2);
    link(e1, 3 * t1 + 2);
    link(3 * t1 + 1, 3 * t2 + 2);
    link(3 * t2 + 1, e2);
    stack_.push_back(e0);
    stack_.push_back(3 * t1);
    stack_.push_back(3 * t2);
  }

  // v strictly inside edge e = A -> B of T = [A, B, C] (and of its twin
  // f = B -> A of U = [B, A, D] if any): each side is split by split_half,
  // T -> [A, v, C] + [v, B, C], U -> [B, v, D] + [v, A, D].
  void split_edge(int e, int v) {
    const int f = twin_[e];
    const int t2 = split_half(e, v);
    if (f < 0) return;  // hull edge: A -> v and v -> B stay hull edges
    const int u2 = split_half(f, v);
    link(e, 3 * u2);  // A -> v with v -> A
    link(f, 3 * t2);  // B -> v with v -> B
  }

  // The triangle [A, B, C] of half-edge e = A -> B becomes [A, v, C]; the
  // new [v, B, C] is returned (its edge v -> B left for the caller to link).
  int split_half(int e, int v) {
    const int en = next_edge(e), ep = prev_edge(e);
    const int B = tv_[en], C = tv_[ep];
    const int tBC = twin_[en];
    tv_[en] = v;
    const int t2 = add(v, B, C);
    link(3 * t2 + 1, tBC);
    link(3 * t2 + 2, en);
    stack_.push_back(ep);
    stack_.push_back(3 * t2 + 1);
    return t2;
  }

  // Lawson flips over the edges on the stack. After an insertion only the
  // two edges opposite the new vertex need rechecking after a flip; in
  // general (all4) all four sides of the flipped quad do.
  void legalize(bool all4) {
    while (!stack_.empty()) {
      const int e = stack_.back();
      stack_.pop_back();
      const int f = twin_[e];
      if (f < 0) continue;
      // T = [A, B, P] (e = A -> B), U = [B, A, Q] (f = B -> A).
      const int en = next_edge(e), fn = next_edge(f);
      const int A = tv_[e], B = tv_[en], P = tv_[prev_edge(e)], Q = tv_[prev_edge(f)];
      if (in_circle(p_[A], p_[B], p_[P], p_[Q]) <= 0) continue;
      // Flip A-B to P-Q: T -> [A, Q, P], U -> [B, P, Q].
      const int tAQ = twin_[fn], tBP = twin_[en];
      tv_[en] = Q;
      tv_[fn] = P;
      link(e, tAQ);
      link(f, tBP);
      link(en, fn);
      ++flips_;
      stack_.push_back(e);
      stack_.push_back(prev_edge(f));
      if (all4) {
        stack_.push_back(prev_edge(e));
        stack_.push_back(f);
      }
    }
  }

  std::vector<Pt> p_;
  std::vector<int> tv_, twin_, stack_;
  long long flips_ = 0, steps_ = 0;
};

// Strictly convex hull of points sorted lexicographically, with orient > 0.
std::vector<int> convex_hull(const std::vector<Pt>& p) {
  const int n = static_cast<int>(p.size());
  std::vector<int> h(2 * static_cast<std::size_t>(n) + 1);
  int k = 0;
  for (int i = 0; i < n; ++i) {
    while (k >= 2 && orient(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  for (int i = n - 2, lower = k + 1; i >= 0; --i) {
    while (k >= lower && orient(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  h.resize(k > 1 ? k - 1 : k);  // the last point repeats the first
  return h;
}

}  // namespace

std::int64_t orient2d(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c) {
  return orient({a.x, a.y}, {b.x, b.y}, {c.x, c.y});
}

std::int64_t incircle(const SupportPoint& a, const SupportPoint& b, const SupportPoint& c, const SupportPoint& d) {
  return in_circle({a.x, a.y}, {b.x, b.y}, {c.x, c.y}, {d.x, d.y});
}

std::vector<Triangle> delaunay_triangulate(const std::vector<SupportPoint>& pts, DelaunayStats* stats) {
  DelaunayStats st;
  st.input_points = static_cast<int>(pts.size());
  std::vector<Triangle> out;

  // Keys (y, x, index): sorted on raster input already.
  const std::size_t n = pts.size();
  std::vector<std::uint64_t> key(n);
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
  std::vector<Pt> p;
  std::vector<int> orig;
  p.reserve(n);
  orig.reserve(n);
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

  const std::vector<int> hull = p.size() >= 3 ? convex_hull(p) : std::vector<int>{};
  if (hull.size() < 3) {
    st.degenerate = true;
    if (stats) *stats = st;
    return out;
  }
  st.hull_vertices = static_cast<int>(hull.size());

  const int m = static_cast<int>(p.size());
  const int max_x = std::max_element(p.begin(), p.end(), [](const Pt& a, const Pt& b) { return a.x < b.x; })->x;
  std::vector<char> is_hull(m, 0);
  for (int v : hull) is_hull[v] = 1;

  std::vector<std::int32_t> xs(m);
  for (int v = 0; v < m; ++v) xs[v] = p[v].x;
  Mesh mesh(std::move(p));
  mesh.init_convex(hull);
  // Locality hint: per 16-pixel column, a triangle made by a recent point
  // there (on raster input: the row above).
  std::vector<int> hint((max_x >> 4) + 1, -1);
  int last = 0;
  for (int v = 0; v < m; ++v) {
    if (is_hull[v]) continue;
    int& h = hint[xs[v] >> 4];
    last = mesh.insert(v, h >= 0 ? h : last);
    h = last;
  }
  st.flips = mesh.flips();
  st.walk_steps = mesh.walk_steps();
  st.triangles = mesh.triangles();
  out.resize(st.triangles);
  for (int t = 0; t < st.triangles; ++t)
    out[t] = {orig[mesh.vertex(3 * t)], orig[mesh.vertex(3 * t + 1)], orig[mesh.vertex(3 * t + 2)]};
  if (stats) *stats = st;
  return out;
}

}  // namespace elas
