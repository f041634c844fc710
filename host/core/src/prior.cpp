#include "elas/prior.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "elas/parallel.hpp"
#include "host_pass.hpp"

namespace elas {

namespace {
void every_kth(const std::vector<SupportPoint>& pts, int k, std::vector<SupportPoint>& out) {
  out.clear();
  out.reserve(pts.size() / static_cast<std::size_t>(k) + 1);
  for (std::size_t i = 0; i < pts.size(); i += static_cast<std::size_t>(k)) out.push_back(pts[i]);
}
}  // namespace

std::vector<SupportPoint> subsample(const std::vector<SupportPoint>& pts, int k) {
  std::vector<SupportPoint> out;
  every_kth(pts, k, out);
  return out;
}

namespace {
[[noreturn]] void bad_point(const SupportPoint& p, int width, int height) {
  throw std::invalid_argument("subsample_cells: point (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                              ") outside the " + std::to_string(width) + "x" + std::to_string(height) +
                              " frame or out of raster order");
}
}  // namespace

std::vector<SupportPoint> subsample_cells(const std::vector<SupportPoint>& pts, int cell, int width, int height) {
  std::vector<SupportPoint> out;
  subsample_cells(pts, cell, width, height, out);
  return out;
}

void subsample_cells(const std::vector<SupportPoint>& pts, int cell, int width, int height,
                     std::vector<SupportPoint>& out) {
  if (cell < 1) throw std::invalid_argument("subsample_cells: cell = " + std::to_string(cell) + " must be >= 1");
  out.clear();
  if (pts.empty()) return;
  const int n = static_cast<int>(pts.size());
  const SupportPoint* q = pts.data();
  detail::CellSelector cells(q, pts.size(), cell, width, height, out);
  int prev_y = -1;
  for (int i = 0; i < n;) {
    // One image row: [i, row_end).
    const int y = q[i].y;
    if (y <= prev_y || y >= height) bad_point(q[i], width, height);
    prev_y = y;
    cells.row(y, i);
    int prev_x = -1;
    for (; i < n && q[i].y == y; ++i) {
      const SupportPoint& p = q[i];
      if (p.x <= prev_x || p.x >= width) bad_point(p, width, height);
      prev_x = p.x;
      cells.point(i);
    }
  }
  cells.finish(n);
}

int support_cell_size(int max_points, int width, int height) {
  if (max_points < 1) throw std::invalid_argument("support_cell_size: max_points = " + std::to_string(max_points) + " must be >= 1");
  int s = 1;
  while (static_cast<long long>(ceil_div(width, s)) * ceil_div(height, s) > max_points) ++s;
  return s;
}

bool support_bound_applies(std::size_t records, const HostParams& h) {
  const std::size_t k = static_cast<std::size_t>(std::max(h.subsample, 1));
  return h.support_max_points > 0 && (records + k - 1) / k > static_cast<std::size_t>(h.support_max_points);
}

std::vector<SupportPoint> subsample(const std::vector<SupportPoint>& pts, const HostParams& h, int width,
                                    int height) {
  std::vector<SupportPoint> out;
  subsample(pts, h, width, height, out);
  return out;
}

void subsample(const std::vector<SupportPoint>& pts, const HostParams& h, int width, int height,
               std::vector<SupportPoint>& out) {
  if (!support_bound_applies(pts.size(), h)) return every_kth(pts, h.subsample, out);
  // Usually one pass; a frame with many split blocks takes the next size.
  for (int cell = support_cell_size(h.support_max_points, width, height);; ++cell) {
    subsample_cells(pts, cell, width, height, out);
    if (out.size() <= static_cast<std::size_t>(h.support_max_points)) return;
  }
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

// One edge's bound on the pixels of a row, stepped from row to row.
// E(x, y) = ex (y - yi) - ey (x - xi) = alpha x + c(y), alpha = -ey,
// c(y + 1) = c(y) + ex. A pixel passes the edge iff E >= need (need = 0 on a
// top-left edge, 1 otherwise: SPEC §8's E > 0 or E = 0 and top-left).
// alpha > 0 (left edge): x >= ceil((need - c) / alpha);
// alpha < 0 (right edge): x <= floor((c - need) / -alpha);
// alpha = 0 (horizontal): the whole row passes iff c >= need.
// The quotient is kept exactly as q + r / den (0 <= r < den) and stepped by
// a constant per row, so the row loop has no division.
struct EdgeBound {
  int kind = 0;  // +1 left, -1 right, 0 horizontal
  std::int64_t q = 0, r = 0, den = 1, sq = 0, sr = 0;
  std::int64_t c = 0, ex = 0, need = 0;  // horizontal edges

  EdgeBound(const SupportPoint& a, const SupportPoint& b, int y) {
    ex = b.x - a.x;
    const std::int64_t ey = b.y - a.y;
    need = top_left(a, b) ? 0 : 1;
    c = ex * (y - a.y) + ey * a.x;
    kind = ey < 0 ? 1 : ey > 0 ? -1 : 0;
    if (kind == 0) return;
    den = ey < 0 ? -ey : ey;
    const std::int64_t t = kind > 0 ? need - c : c - need;  // the numerator at row y
    const std::int64_t step = kind > 0 ? -ex : ex;          // its change per row
    q = floor_div(t, den);
    r = t - q * den;
    sq = floor_div(step, den);
    sr = step - sq * den;
  }
  void next_row() {
    c += ex;
    q += sq;
    r += sr;
    const bool carry = r >= den;
    q += carry;
    r -= carry ? den : 0;
  }
  std::int64_t bound() const { return kind > 0 ? q + (r != 0) : q; }
};

// Division by an invariant integer (Granlund-Montgomery): with
// inv = floor(2^55 / d2) + 1 = (2^55 + e) / d2, 0 < e <= d2, and
// M = Q d2 + R (0 <= R < d2): M inv / 2^55 = Q + (R + M e / 2^55) / d2. For
// 0 <= M < 256 d2 and d2 <= 2^23, M e < 256 d2^2 <= 2^54, so the bracket is
// below R + 1/2 < d2 and (M * inv) >> 55 = Q exactly; M inv < 2^63 + M fits
// in 64 unsigned bits. (docs/delaunay.md)
constexpr int kRecipShift = 55;
constexpr std::int64_t kRecipMaxDen2 = std::int64_t{1} << 23;

// Prior bytes of [p, end) for N = n, n + 2A, ...: mu = floor(N / d2). The
// caller guarantees 0 <= N < 256 d2 over the span (all vertex d in
// 0..DISP_NUM-1 <= 255, so no clamping is needed either).
void fill_span_recip(std::uint32_t* p, std::uint32_t* end, std::uint64_t n, std::int64_t a2, std::uint64_t inv) {
  for (; p != end; ++p, n += static_cast<std::uint64_t>(a2)) {
    const std::uint32_t mu = static_cast<std::uint32_t>((n * inv) >> kRecipShift);
    *p = (*p & 0x0000FFFFu) | (mu << 16) | (1u << 24);
  }
}

// General case: mu = clamp(q, 0, dmax), q + r / d2 the exact quotient at the
// first pixel, stepped by qa + ra / d2 per pixel (carry without a branch).
void fill_span_exact(std::uint32_t* p, std::uint32_t* end, std::int64_t q, std::int64_t r, std::int64_t qa,
                     std::int64_t ra, std::int64_t d2, std::int64_t dmax) {
  for (; p != end; ++p) {
    const std::int64_t mu = std::clamp<std::int64_t>(q, 0, dmax);
    *p = (*p & 0x0000FFFFu) | (static_cast<std::uint32_t>(mu) << 16) | (1u << 24);
    const std::int64_t rn = r + ra - d2;
    const bool carry = rn >= 0;
    r = carry ? rn : r + ra;
    q += qa + carry;
  }
}

}  // namespace

namespace {

// One triangle, vertices ordered so that orient > 0, with a valid plane,
// clipped to the frame's rows ymin..ymax and columns xmin..xmax.
struct RasterTriangle {
  SupportPoint v[3];
  Plane pl;
  int xmin, xmax, ymin, ymax;
  bool recip;         // fill_span_recip is exact (see kRecipShift)
  std::uint64_t inv;  // its reciprocal
};

// Small triangles: every pixel of the clipped bounding box is tested with
// the three edge functions (stepped, E - need >= 0 on all three) and the
// word rewritten with or without a prior, without branches. No division.
// Needs t.recip.
long long raster_box(FrameBuffer& fb, const RasterTriangle& t) {
  // A horizontal edge limits the rows once (see raster_spans_recip): a
  // sliver one row high whose bottom edge is horizontal is scanned on its
  // top row only.
  int y0 = t.ymin, y1 = t.ymax;
  for (int k = 0; k < 3; ++k) {
    const SupportPoint &a = t.v[k], &b = t.v[k == 2 ? 0 : k + 1];
    if (a.y != b.y) continue;
    if (b.x > a.x) y0 = std::max(y0, a.y);  // top edge (top-left: need 0)
    else y1 = std::min(y1, a.y - 1);        // bottom edge (need 1)
  }
  std::int64_t e0[3], ex[3], ey[3];
  for (int k = 0; k < 3; ++k) {
    const SupportPoint &a = t.v[k], &b = t.v[k == 2 ? 0 : k + 1];
    ex[k] = -static_cast<std::int64_t>(b.y - a.y);  // per column
    ey[k] = b.x - a.x;                              // per row
    e0[k] = edge_fn(a, b, t.xmin, y0) - (top_left(a, b) ? 0 : 1);
  }
  const Plane& pl = t.pl;
  std::uint64_t n0 = static_cast<std::uint64_t>(2 * (pl.a * t.xmin + pl.b * y0 + pl.c) + pl.den);
  const std::uint64_t na = static_cast<std::uint64_t>(2 * pl.a), nb = static_cast<std::uint64_t>(2 * pl.b);
  long long count = 0;
  for (int y = y0; y <= y1; ++y) {
    std::int64_t e[3] = {e0[0], e0[1], e0[2]};
    std::uint64_t n = n0;  // wraps outside the triangle: those values are not used
    std::uint32_t* row = &fb.words[fb.idx(0, y)];
    for (int x = t.xmin; x <= t.xmax; ++x) {
      const bool in = (e[0] | e[1] | e[2]) >= 0;
      const std::uint32_t mu = static_cast<std::uint32_t>((n * t.inv) >> kRecipShift);
      const std::uint32_t w = row[x];
      row[x] = in ? (w & 0x0000FFFFu) | (mu << 16) | (1u << 24) : w;
      count += in;
      for (int k = 0; k < 3; ++k) e[k] += ex[k];
      n += na;
    }
    for (int k = 0; k < 3; ++k) e0[k] += ey[k];
    n0 += nb;
  }
  return count;
}

// Any triangle: row by row the span [lo, hi] that passes all three edges
// (EdgeBound), filled by fill_span_recip or fill_span_exact.
long long raster_spans(FrameBuffer& fb, const RasterTriangle& t, std::int64_t dmax) {
  const Plane& pl = t.pl;
  EdgeBound eb[3] = {{t.v[0], t.v[1], t.ymin}, {t.v[1], t.v[2], t.ymin}, {t.v[2], t.v[0], t.ymin}};
  const std::int64_t d2 = 2 * pl.den;
  const std::int64_t qa = t.recip ? 0 : floor_div(2 * pl.a, d2), ra = 2 * pl.a - qa * d2;  // 0 <= ra < d2
  long long count = 0;
  for (int y = t.ymin; y <= t.ymax; ++y) {
    if (y > t.ymin)
      for (auto& b : eb) b.next_row();
    std::int64_t lo = t.xmin, hi = t.xmax;
    for (const auto& b : eb) {
      if (b.kind > 0) lo = std::max(lo, b.bound());
      else if (b.kind < 0) hi = std::min(hi, b.bound());
      else if (b.c < b.need) hi = -1;
    }
    if (lo > hi) continue;
    const std::int64_t n = 2 * (pl.a * lo + pl.b * y + pl.c) + pl.den;
    std::uint32_t* row = &fb.words[fb.idx(0, y)];
    if (t.recip) {
      fill_span_recip(row + lo, row + hi + 1, static_cast<std::uint64_t>(n), 2 * pl.a, t.inv);
    } else {
      const std::int64_t q = floor_div(n, d2);
      fill_span_exact(row + lo, row + hi + 1, q, n - q * d2, qa, ra, d2, dmax);
    }
    count += hi - lo + 1;
  }
  return count;
}

// The same spans as raster_spans for a triangle with t.recip and vertex
// coordinates in 0..2^14 - 1, with less work per row: every quantity of an
// edge fits in 32 bits (|ex (y - ay)|, |ey x| < 2^28), a horizontal edge becomes a row limit once instead of
// a test per row, and the left and right edges are separate fixed-size
// lists (NL + NR = 3, or 2 with a horizontal edge) so the row loop has no
// branch on an edge's kind.
// The prior byte and its flag are the upper half of a frame word
// (FrameBuffer: bits 16-23 and 24, bits 25-31 zero): written as one 16-bit
// store, without reading the word, where the target is little-endian.
inline void set_prior_half(std::uint32_t* w, std::uint32_t mu) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  const std::uint16_t upper = static_cast<std::uint16_t>(mu | 0x100u);
  std::memcpy(reinterpret_cast<unsigned char*>(w) + 2, &upper, 2);
#else
  *w = (*w & 0x0000FFFFu) | (mu << 16) | (1u << 24);
#endif
}

struct Bound32 {
  std::int32_t q, r, den, sq, sr;
  void next_row() {
    q += sq;
    r += sr;
    const bool carry = r >= den;
    q += carry;
    r -= carry ? den : 0;
  }
};

// floor(a / b), b > 0. An edge's divisor is its height in rows, almost
// always small: for b < kEdgeRecipSize and |a / b| < 2^16, a multiply by
// the reciprocal floor(2^46 / b) + 1 of a table instead of a division (the
// Cortex-A9 has no divider; here it is a few times faster than idiv). With
// t = a + 2^16 b in 0 .. 2^17 b and b < 2^11: t b < 2^39 < 2^46, so
// (t * inv) >> 46 = floor(t / b) exactly (the argument of kRecipShift), and
// t * inv < 2^63 + t fits 64 unsigned bits.
constexpr int kEdgeRecipShift = 46, kEdgeRecipSize = 2048;
constexpr std::int32_t kEdgeBias = std::int32_t{1} << 16;
constexpr std::array<std::uint64_t, kEdgeRecipSize> make_edge_recip_table() {
  std::array<std::uint64_t, kEdgeRecipSize> t{};
  for (int b = 1; b < kEdgeRecipSize; ++b)
    t[static_cast<std::size_t>(b)] = (std::uint64_t{1} << kEdgeRecipShift) / static_cast<std::uint64_t>(b) + 1;
  return t;
}
constexpr std::array<std::uint64_t, kEdgeRecipSize> kEdgeRecip = make_edge_recip_table();

inline std::int32_t floor_div32(std::int32_t a, std::int32_t b) {  // b > 0
  if (b < kEdgeRecipSize && a >= -b * kEdgeBias && a < b * kEdgeBias) {
    const std::uint64_t t = static_cast<std::uint64_t>(a + b * kEdgeBias);
    return static_cast<std::int32_t>((t * kEdgeRecip[static_cast<std::size_t>(b)]) >> kEdgeRecipShift) - kEdgeBias;
  }
  const std::int32_t q = a / b;
  return q - ((a % b != 0) & (a < 0));
}

template <int NL, int NR>
long long raster_rows(FrameBuffer& fb, const RasterTriangle& t, const Bound32* left, const Bound32* right, int y0,
                      int y1) {
  Bound32 l[NL > 0 ? NL : 1], r[NR > 0 ? NR : 1];
  for (int k = 0; k < NL; ++k) l[k] = left[k];
  for (int k = 0; k < NR; ++k) r[k] = right[k];
  for (int y = t.ymin; y < y0; ++y) {  // rows above a horizontal edge's limit
    for (int k = 0; k < NL; ++k) l[k].next_row();
    for (int k = 0; k < NR; ++k) r[k].next_row();
  }
  const Plane& pl = t.pl;
  const std::uint64_t a2 = static_cast<std::uint64_t>(2 * pl.a), inv = t.inv;
  std::uint64_t n_row = static_cast<std::uint64_t>(2 * (pl.b * y0 + pl.c) + pl.den);  // N at x = 0, wrapping
  const std::uint64_t b2 = static_cast<std::uint64_t>(2 * pl.b);
  long long count = 0;
  for (int y = y0; y <= y1; ++y) {
    std::int32_t lo = t.xmin, hi = t.xmax;
    for (int k = 0; k < NL; ++k) lo = std::max(lo, l[k].q + (l[k].r != 0));
    for (int k = 0; k < NR; ++k) hi = std::min(hi, r[k].q);
    if (lo <= hi) {
      std::uint32_t* p = &fb.words[fb.idx(lo, y)];
      std::uint64_t n = n_row + a2 * static_cast<std::uint64_t>(lo);
      for (std::int32_t x = lo; x <= hi; ++x, ++p, n += a2)
        set_prior_half(p, static_cast<std::uint32_t>((n * inv) >> kRecipShift));
      count += hi - lo + 1;
    }
    for (int k = 0; k < NL; ++k) l[k].next_row();
    for (int k = 0; k < NR; ++k) r[k].next_row();
    n_row += b2;
  }
  return count;
}

long long raster_spans_recip(FrameBuffer& fb, const RasterTriangle& t) {
  Bound32 left[3], right[3];
  int nl = 0, nr = 0, y0 = t.ymin, y1 = t.ymax;
  for (int k = 0; k < 3; ++k) {
    const SupportPoint &a = t.v[k], &b = t.v[k == 2 ? 0 : k + 1];
    const std::int32_t ex = b.x - a.x, ey = b.y - a.y, need = top_left(a, b) ? 0 : 1;
    // E(x, y) = ex (y - ay) - ey (x - ax) >= need.
    if (ey == 0) {
      // Rows with ex (y - ay) >= need: ex > 0 (top edge) keeps y >= ay + (need > 0),
      // ex < 0 (bottom edge) keeps y <= ay - (need > 0).
      if (ex > 0) y0 = std::max(y0, a.y + need);
      else y1 = std::min(y1, a.y - need);
      continue;
    }
    const std::int32_t c = ex * (t.ymin - a.y) + ey * a.x;  // E = c - ey x at row ymin
    Bound32 e;
    if (ey < 0) {  // left edge: x >= ceil((need - c) / -ey)
      e.den = -ey;
      const std::int32_t num = need - c, step = -ex;
      e.q = floor_div32(num, e.den);
      e.r = num - e.q * e.den;
      e.sq = floor_div32(step, e.den);
      e.sr = step - e.sq * e.den;
      left[nl++] = e;
    } else {  // right edge: x <= floor((c - need) / ey)
      e.den = ey;
      const std::int32_t num = c - need, step = ex;
      e.q = floor_div32(num, e.den);
      e.r = num - e.q * e.den;
      e.sq = floor_div32(step, e.den);
      e.sr = step - e.sq * e.den;
      right[nr++] = e;
    }
  }
  if (y0 > y1) return 0;
  if (nl == 2 && nr == 1) return raster_rows<2, 1>(fb, t, left, right, y0, y1);
  if (nl == 1 && nr == 2) return raster_rows<1, 2>(fb, t, left, right, y0, y1);
  if (nl == 1 && nr == 1) return raster_rows<1, 1>(fb, t, left, right, y0, y1);
  throw std::logic_error("raster_spans_recip: a triangle with " + std::to_string(nl) + " left and " +
                         std::to_string(nr) + " right edges");
}


}  // namespace

namespace {

// The multiply-shift reciprocal floor(2^55 / 2Den) + 1 of kRecipShift: from
// a table built at compile time for the small triangles that make up almost
// every frame (Den < 1024: doubled area below 1024 pixels), so that they
// need no 64-bit division (the Cortex-A9 has no divider at all).
constexpr int kRecipTableSize = 1024;
constexpr std::array<std::uint64_t, kRecipTableSize> make_recip_table() {
  std::array<std::uint64_t, kRecipTableSize> t{};
  for (int den = 1; den < kRecipTableSize; ++den)
    t[static_cast<std::size_t>(den)] = (std::uint64_t{1} << kRecipShift) / (2 * static_cast<std::uint64_t>(den)) + 1;
  return t;
}
constexpr std::array<std::uint64_t, kRecipTableSize> kRecipTable = make_recip_table();

std::uint64_t reciprocal(std::int64_t den) {  // 0 < 2 den <= kRecipMaxDen2
  return den < kRecipTableSize ? kRecipTable[static_cast<std::size_t>(den)]
                               : (std::uint64_t{1} << kRecipShift) / static_cast<std::uint64_t>(2 * den) + 1;
}

// A triangle whose plane fits the 32-bit setup: every coordinate in
// 0..2^14-1, every d in 0..dmax <= 255.
bool fast_eligible(const SupportPoint& p0, const SupportPoint& p1, const SupportPoint& p2, std::int64_t dmax) {
  const unsigned coords = static_cast<unsigned>(p0.x | p0.y | p1.x | p1.y | p2.x | p2.y);
  const std::int64_t dlo = std::min({p0.d, p1.d, p2.d}), dhi = std::max({p0.d, p1.d, p2.d});
  return coords < 16384u && dlo >= 0 && dhi <= dmax && dmax <= 255;
}

}  // namespace

// Bounding boxes up to this many pixels are scanned whole (raster_box),
// larger ones by spans. Callgrind, the synthetic 1242x375 frame, H4
// instructions at 0 / 32 / 48 / 96: every 8th record (43k points, slivers
// one row high) 85.7 / 76.1 / 75.6 / 75.7 M; the H2 bound at 8000 (7k
// points) 20.4 / 21.4 / 21.5 / 26.0 M.
constexpr long long kBoxScanMaxPixels = 48;

namespace {
// Triangles by top row (rasterize_prior), kept per thread.
struct PriorScratch {
  std::vector<int> start, order, top;
};
PriorScratch& prior_scratch() {
  static thread_local PriorScratch s;
  return s;
}
}  // namespace

void prior_reserve(int height, std::size_t triangles) {
  PriorScratch& s = prior_scratch();
  const std::size_t rows = static_cast<std::size_t>(std::max(height, 0)) + 2;
  if (s.start.size() < rows) s.start.resize(rows);
  if (s.order.size() < triangles) s.order.resize(triangles);
  if (s.top.size() < triangles) s.top.resize(triangles);
}

PriorStats rasterize_prior(FrameBuffer& fb, const std::vector<SupportPoint>& pts, const std::vector<Triangle>& tris,
                           int disp_num, const HostParams& h, int threads, PriorInit init) {
  PriorStats st;
  st.triangles = static_cast<int>(tris.size());
  const std::int64_t dmax = disp_num - 1;
  // Every point with coordinates in 0..2^14-1 and d in 0..dmax <= 255 (every
  // real frame): then every triangle is fast_eligible, and the per-triangle
  // test is skipped.
  bool all_eligible = dmax <= 255;
  for (const SupportPoint& p : pts)
    all_eligible &= static_cast<unsigned>(p.x | p.y) < 16384u && p.d >= 0 && p.d <= dmax;
  // Triangles by their top row (counting sort), so that the frame is
  // written in a sliding window of rows rather than all over: the order of
  // the triangles does not change the result (each pixel has one owner).
  std::vector<int>& start = prior_scratch().start;  // kept: no page faults per frame
  std::vector<int>& order = prior_scratch().order;
  start.assign(static_cast<std::size_t>(std::max(fb.height, 0)) + 2, 0);
  order.resize(tris.size());
  const auto top_row = [&](const Triangle& t) {
    return std::clamp(std::min({pts[t[0]].y, pts[t[1]].y, pts[t[2]].y}), 0, fb.height);
  };
  std::vector<int>& top_of = prior_scratch().top;  // each triangle's top row, computed once
  top_of.resize(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    top_of[i] = top_row(tris[i]);
    ++start[static_cast<std::size_t>(top_of[i]) + 1];
  }
  for (std::size_t y = 1; y < start.size(); ++y) start[y] += start[y - 1];
  for (std::size_t i = 0; i < tris.size(); ++i) order[start[static_cast<std::size_t>(top_of[i])]++] = static_cast<int>(i);
  // Bands of rows [y0, y1) on separate threads: each clears its rows and
  // rasterizes every triangle that reaches them, clipped to them; a
  // triangle's plane is counted by the band of its (clamped) top row.
  std::vector<PriorStats> band_stats(static_cast<std::size_t>(std::max(1, threads)));
  const std::vector<int>& sorted = order;  // the calling thread's scratch, read by every band
  const auto band = [&](int y0, int y1, PriorStats& bs) {
    std::uint32_t* rows = fb.words.data() + fb.idx(0, y0);
    const std::size_t words = static_cast<std::size_t>(y1 - y0) * static_cast<std::size_t>(fb.width);
    if (init == PriorInit::kClearFirst)
      for (std::size_t i = 0; i < words; ++i) rows[i] &= 0x0000FFFFu;
    const int last_row = std::max(fb.height - 1, 0);
    const bool banded = y0 > 0 || y1 < fb.height;
    for (const int ti : sorted) {
      const Triangle& t = tris[ti];
      const SupportPoint &p0 = pts[t[0]], &p1 = pts[t[1]], &p2 = pts[t[2]];
      const int top = std::min({p0.y, p1.y, p2.y}), bottom = std::max({p0.y, p1.y, p2.y});
      const int owner_row = std::clamp(top, 0, last_row);
      const bool counts = !banded || (owner_row >= y0 && owner_row < y1);
      if (!counts && (bottom < y0 || top >= y1)) continue;
      RasterTriangle rt;
      const bool eligible = all_eligible || fast_eligible(p0, p1, p2, dmax);
      if (eligible) {
        // Every coordinate in 0..2^14-1 and every d in 0..dmax <= 255: Den,
        // A and B in 32 bits from the vertex differences (the same
        // determinants as fit_plane), and C from the plane through v0,
        // A x0 + B y0 + C = d0 Den (Cramer's solution is exact).
        const std::int32_t dx1 = p1.x - p0.x, dy1 = p1.y - p0.y, dx2 = p2.x - p0.x, dy2 = p2.y - p0.y;
        const std::int32_t dd1 = p1.d - p0.d, dd2 = p2.d - p0.d;
        std::int32_t o = dx1 * dy2 - dy1 * dx2;  // |o| < 2^29
        if (o == 0) continue;
        std::int32_t a = dd1 * dy2 - dd2 * dy1, b = dx1 * dd2 - dx2 * dd1;  // |a|, |b| < 2^23
        rt.v[0] = p0;
        if (o > 0) {
          rt.v[1] = p1;
          rt.v[2] = p2;
        } else {  // the fill rule's order; every determinant changes sign
          rt.v[1] = p2;
          rt.v[2] = p1;
          o = -o;
          a = -a;
          b = -b;
        }
        rt.pl.den = o;
        rt.pl.a = a;
        rt.pl.b = b;
        rt.pl.c = static_cast<std::int64_t>(p0.d) * o - static_cast<std::int64_t>(a) * p0.x -
                  static_cast<std::int64_t>(b) * p0.y;
        rt.pl.valid = true;
        if (!plane_slope_ok(rt.pl, h)) continue;
        rt.recip = 2 * static_cast<std::int64_t>(o) <= kRecipMaxDen2;
      } else {
        rt.v[0] = p0;
        rt.v[1] = p1;
        rt.v[2] = p2;
        const std::int64_t o = edge_fn(rt.v[0], rt.v[1], rt.v[2].x, rt.v[2].y);
        if (o == 0) continue;
        if (o < 0) std::swap(rt.v[1], rt.v[2]);
        rt.pl = fit_plane(rt.v[0], rt.v[1], rt.v[2]);
        if (!plane_slope_ok(rt.pl, h)) continue;
        // Inside the closed triangle the plane lies between the vertices' d, so
        // with every vertex d in 0..dmax, mu needs no clamp and N < 256 * 2 Den.
        const SupportPoint &v0 = rt.v[0], &v1 = rt.v[1], &v2 = rt.v[2];
        rt.recip = std::min({v0.d, v1.d, v2.d}) >= 0 && std::max({v0.d, v1.d, v2.d}) <= dmax && dmax <= 255 &&
                   2 * rt.pl.den <= kRecipMaxDen2;
      }
      bs.valid_planes += counts;
      const SupportPoint &v0 = rt.v[0], &v1 = rt.v[1], &v2 = rt.v[2];
      rt.ymin = std::max(y0, top);
      rt.ymax = std::min(y1 - 1, bottom);
      rt.xmin = std::max(0, std::min({v0.x, v1.x, v2.x}));
      rt.xmax = std::min(fb.width - 1, std::max({v0.x, v1.x, v2.x}));
      if (rt.ymin > rt.ymax || rt.xmin > rt.xmax) continue;
      rt.inv = rt.recip ? reciprocal(rt.pl.den) : 0;
      const bool fast = rt.recip && (eligible || static_cast<unsigned>(v0.x | v0.y | v1.x | v1.y | v2.x | v2.y) < 16384u);
      const long long box = static_cast<long long>(rt.xmax - rt.xmin + 1) * (rt.ymax - rt.ymin + 1);
      bs.pixels += !fast                         ? raster_spans(fb, rt, dmax)
                   : box <= kBoxScanMaxPixels ? raster_box(fb, rt)
                                              : raster_spans_recip(fb, rt);
    }
  };
  if (fb.height <= 0) {
    band(0, 0, band_stats[0]);  // no rows: only the planes are counted
  } else {
    std::atomic<int> next{0};
    parallel_rows(fb.height, std::max(1, threads), [&](int y0, int y1) { band(y0, y1, band_stats[next++]); });
  }
  for (const PriorStats& bs : band_stats) {
    st.valid_planes += bs.valid_planes;
    st.pixels += bs.pixels;
  }
  return st;
}

}  // namespace elas
