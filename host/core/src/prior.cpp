#include "elas/prior.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace elas {

std::vector<SupportPoint> subsample(const std::vector<SupportPoint>& pts, int k) {
  std::vector<SupportPoint> out;
  out.reserve(pts.size() / static_cast<std::size_t>(k) + 1);
  for (std::size_t i = 0; i < pts.size(); i += static_cast<std::size_t>(k)) out.push_back(pts[i]);
  return out;
}

void add_corners(std::vector<SupportPoint>& pts, int width, int height) {
  if (pts.empty()) return;
  const int cx[4] = {0, width - 1, 0, width - 1};
  const int cy[4] = {0, 0, height - 1, height - 1};
  const std::size_t n = pts.size();
  for (int c = 0; c < 4; ++c) {
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    int best_d = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::int64_t dx = pts[i].x - cx[c], dy = pts[i].y - cy[c];
      const std::int64_t dist = dx * dx + dy * dy;
      if (dist < best) {
        best = dist;
        best_d = pts[i].d;
      }
    }
    pts.push_back({cx[c], cy[c], best_d});
  }
}

namespace {
std::int64_t det3(std::int64_t a1, std::int64_t b1, std::int64_t c1, std::int64_t a2, std::int64_t b2,
                  std::int64_t c2, std::int64_t a3, std::int64_t b3, std::int64_t c3) {
  return a1 * (b2 * c3 - b3 * c2) - b1 * (a2 * c3 - a3 * c2) + c1 * (a2 * b3 - a3 * b2);
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  std::int64_t q = a / b;
  if ((a % b != 0) && (a < 0)) --q;
  return q;
}

std::int64_t edge_fn(const SupportPoint& a, const SupportPoint& b, std::int64_t px, std::int64_t py) {
  return static_cast<std::int64_t>(b.x - a.x) * (py - a.y) - static_cast<std::int64_t>(b.y - a.y) * (px - a.x);
}

bool top_left(const SupportPoint& a, const SupportPoint& b) {
  const int ex = b.x - a.x, ey = b.y - a.y;
  return (ey == 0 && ex > 0) || ey < 0;
}

bool edge_includes(const SupportPoint& a, const SupportPoint& b, std::int64_t px, std::int64_t py) {
  const std::int64_t e = edge_fn(a, b, px, py);
  return e > 0 || (e == 0 && top_left(a, b));
}
}  // namespace

Plane fit_plane(const SupportPoint& p0, const SupportPoint& p1, const SupportPoint& p2) {
  Plane pl;
  pl.den = det3(p0.x, p0.y, 1, p1.x, p1.y, 1, p2.x, p2.y, 1);
  if (pl.den == 0) return pl;
  pl.a = det3(p0.d, p0.y, 1, p1.d, p1.y, 1, p2.d, p2.y, 1);
  pl.b = det3(p0.x, p0.d, 1, p1.x, p1.d, 1, p2.x, p2.d, 1);
  pl.c = det3(p0.x, p0.y, p0.d, p1.x, p1.y, p1.d, p2.x, p2.y, p2.d);
  if (pl.den < 0) {
    pl.den = -pl.den;
    pl.a = -pl.a;
    pl.b = -pl.b;
    pl.c = -pl.c;
  }
  pl.valid = true;
  return pl;
}

bool plane_slope_ok(const Plane& pl, const HostParams& h) {
  if (!pl.valid) return false;
  // a > min_num/min_den  <=>  min_den * A > min_num * Den (Den > 0)
  return static_cast<std::int64_t>(h.slope_min_den) * pl.a > static_cast<std::int64_t>(h.slope_min_num) * pl.den &&
         static_cast<std::int64_t>(h.slope_max_den) * pl.a < static_cast<std::int64_t>(h.slope_max_num) * pl.den;
}

int plane_prior(const Plane& pl, int x, int y, int disp_num) {
  const std::int64_t num = 2 * (pl.a * x + pl.b * y + pl.c) + pl.den;
  const std::int64_t mu = floor_div(num, 2 * pl.den);
  return static_cast<int>(std::clamp<std::int64_t>(mu, 0, disp_num - 1));
}

bool triangle_covers(const SupportPoint& v0, const SupportPoint& v1, const SupportPoint& v2, int x, int y) {
  const std::int64_t o = edge_fn(v0, v1, v2.x, v2.y);
  if (o == 0) return false;
  const SupportPoint& a = v0;
  const SupportPoint& b = o > 0 ? v1 : v2;
  const SupportPoint& c = o > 0 ? v2 : v1;
  return edge_includes(a, b, x, y) && edge_includes(b, c, x, y) && edge_includes(c, a, x, y);
}

namespace {

// One edge's bound on the pixels of a row, tracked from row to row without
// division. E(x, y) = ex (y - yi) - ey (x - xi) is affine: +dx per column,
// +dy per row. A pixel passes the edge iff E >= need (need = 0 on a
// top-left edge, 1 otherwise: SPEC §8's E > 0 or E = 0 and top-left).
// dx > 0: the passing pixels of a row are x >= bound (a left edge);
// dx < 0: x <= bound (a right edge); dx = 0: all or none (horizontal).
// x is the bound clamped to [x0 - 1, x1 + 1] (the triangle's columns), so
// following it costs at most the triangle's width per edge, plus a step per
// row.
struct EdgeBound {
  std::int64_t e = 0;  // E(x, y) at the current x and row
  std::int64_t dx = 0, dy = 0, need = 0;
  int x = 0, x0 = 0, x1 = 0;

  EdgeBound(const SupportPoint& a, const SupportPoint& b, int y, int xlo, int xhi) : x0(xlo), x1(xhi) {
    dx = -static_cast<std::int64_t>(b.y - a.y);
    dy = b.x - a.x;
    need = top_left(a, b) ? 0 : 1;
    x = std::clamp(a.x, x0, x1);
    e = edge_fn(a, b, x, y);
    settle();
  }
  void next_row() {
    e += dy;
    settle();
  }
  void settle() {
    if (dx > 0) {  // smallest passing x, or x1 + 1 if none
      while (e < need && x <= x1) ++x, e += dx;
      while (x > x0 && e - dx >= need) --x, e -= dx;
    } else if (dx < 0) {  // largest passing x, or x0 - 1 if none
      while (e < need && x >= x0) --x, e -= dx;
      while (x < x1 && e + dx >= need) ++x, e += dx;
    }
  }
};

}  // namespace

// Per triangle: exact plane, then row by row the span [lo, hi] of pixels that
// pass all three edges (EdgeBound), then along the span the prior by exact
// quotient/remainder stepping: N(x) = 2 (A x + B y + C) + Den and
// mu = floor(N / 2 Den), N growing by 2A per column. No division in the
// pixel or row loops; one per triangle for the column step of mu.
PriorStats rasterize_prior(FrameBuffer& fb, const std::vector<SupportPoint>& pts, const std::vector<Triangle>& tris,
                           int disp_num, const HostParams& h) {
  fb.clear_prior();
  PriorStats st;
  st.triangles = static_cast<int>(tris.size());
  const std::int64_t dmax = disp_num - 1;
  for (const Triangle& t : tris) {
    const SupportPoint& v0 = pts[t[0]];
    SupportPoint v1 = pts[t[1]], v2 = pts[t[2]];
    const std::int64_t o = edge_fn(v0, v1, v2.x, v2.y);
    if (o == 0) continue;
    if (o < 0) std::swap(v1, v2);
    const Plane pl = fit_plane(v0, v1, v2);
    if (!plane_slope_ok(pl, h)) continue;
    ++st.valid_planes;
    const int ymin = std::max(0, std::min({v0.y, v1.y, v2.y}));
    const int ymax = std::min(fb.height - 1, std::max({v0.y, v1.y, v2.y}));
    const int xmin = std::max(0, std::min({v0.x, v1.x, v2.x}));
    const int xmax = std::min(fb.width - 1, std::max({v0.x, v1.x, v2.x}));
    if (ymin > ymax || xmin > xmax) continue;
    EdgeBound eb[3] = {{v0, v1, ymin, xmin, xmax}, {v1, v2, ymin, xmin, xmax}, {v2, v0, ymin, xmin, xmax}};
    const std::int64_t d2 = 2 * pl.den;
    const std::int64_t qa = floor_div(2 * pl.a, d2), ra = 2 * pl.a - qa * d2;  // 0 <= ra < d2
    std::int64_t q = v0.d;  // running estimate of mu, corrected per row
    for (int y = ymin; y <= ymax; ++y) {
      if (y > ymin)
        for (auto& b : eb) b.next_row();
      int lo = xmin, hi = xmax;
      for (const auto& b : eb) {
        if (b.dx > 0) lo = std::max(lo, b.x);
        else if (b.dx < 0) hi = std::min(hi, b.x);
        else if (b.e < b.need) hi = -1;
      }
      if (lo > hi) continue;
      // Exact quotient/remainder of N(lo) from the estimate q.
      std::int64_t r = 2 * (pl.a * lo + pl.b * y + pl.c) + pl.den - q * d2;
      while (r < 0) --q, r += d2;
      while (r >= d2) ++q, r -= d2;
      std::int64_t qx = q, rx = r;
      std::uint32_t* row = &fb.words[fb.idx(0, y)];
      for (int x = lo; x <= hi; ++x) {
        const std::uint32_t mu = static_cast<std::uint32_t>(std::clamp<std::int64_t>(qx, 0, dmax));
        row[x] = (row[x] & 0x0000FFFFu) | (mu << 16) | (1u << 24);
        qx += qa;
        rx += ra;
        if (rx >= d2) ++qx, rx -= d2;
      }
      st.pixels += hi - lo + 1;
    }
  }
  return st;
}

}  // namespace elas
