#include "elas/support.hpp"

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "elas/parallel.hpp"

namespace elas {

bool support_accept(int m1, int m2, int ratio) {
  if (ratio > 0) return 256 * m1 < ratio * m2;
  return m1 < (m2 >> 1) + (m2 >> 2) + (m2 >> 3) + (m2 >> 5);
}

MinPair min_pair(const int* cost, int count, int m2_excl) {
  MinPair r;
  if (count <= 0) return r;
  r.d1 = 0;
  r.m1 = cost[0];
  for (int d = 1; d < count; ++d)
    if (cost[d] < r.m1) {
      r.m1 = cost[d];
      r.d1 = d;
    }
  for (int d = 0; d < count; ++d) {
    if (std::abs(d - r.d1) <= m2_excl) continue;
    if (r.m2 < 0 || cost[d] < r.m2) r.m2 = cost[d];
  }
  return r;
}

SparseMap support_match(const CensusImage& cl, const CensusImage& cr, const SupportParams& p, int threads) {
  if (cl.width() != cr.width() || cl.height() != cr.height() || cl.window() != cr.window())
    throw std::invalid_argument("support_match: census images differ in size or window");
  if (cl.window() != p.window) throw std::invalid_argument("support_match: census window differs from the support window Ws");
  const int w = cl.width(), h = cl.height(), rs = cl.radius(), words = cl.words();
  SparseMap s(w, h, kNone);
  parallel_rows(h, threads, [&](int y0, int y1) {
    std::vector<int> cost(static_cast<std::size_t>(p.disp_num));
    // Right view (SPEC §4 support left-right check): per right pixel xr the
    // minimum of C(xr + d, d) * 256 + d over the candidates d of the left
    // pixel xr + d: the smallest cost and, on ties, the smallest d (d < 256),
    // without a data-dependent branch.
    std::vector<int> right_key(static_cast<std::size_t>(w));
    for (int y = std::max(y0, rs); y < std::min(y1, h - rs); ++y) {
      std::int16_t* row = s.row(y);
      if (p.lr_en) std::fill(right_key.begin(), right_key.end(), INT_MAX);
      for (int x = rs; x < w - rs; ++x) {
        const int dmax = std::min(p.disp_num - 1, x - rs);
        const int count = dmax + 1;
        const bool enough = count >= p.min_candidates;
        if (!enough && !p.lr_en) continue;  // MIN_CANDIDATES does not apply on the right
        hamming_costs(cl.at(x, y), cr.at(x, y), words, count, cost.data());
        if (p.lr_en) {
          int* key = &right_key[static_cast<std::size_t>(x)];
          for (int d = 0; d < count; ++d) key[-d] = std::min(key[-d], cost[d] << 8 | d);
        }
        if (!enough) continue;
        const MinPair mp = min_pair(cost.data(), count, p.m2_excl);
        if (mp.m2 < 0) continue;
        if (support_accept(mp.m1, mp.m2, p.ratio)) row[x] = static_cast<std::int16_t>(mp.d1);
      }
      if (!p.lr_en) continue;
      for (int x = rs; x < w - rs; ++x) {
        const int d1 = row[x];
        if (d1 == kNone) continue;
        // dRs(x - d1) exists whenever d1 was accepted (d1 is a candidate of x)
        const int key = right_key[static_cast<std::size_t>(x - d1)];
        if (key == INT_MAX || std::abs((key & 255) - d1) > p.lr_thresh) row[x] = kNone;
      }
    }
  });
  return s;
}

SparseMap consistency_filter(const SparseMap& s, int q, int incon_thresh, int min_support, int threads) {
  SparseMap c(s.width, s.height, kNone);
  parallel_rows(s.height, threads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      for (int x = 0; x < s.width; ++x) {
        const int v = s.at(x, y);
        if (v == kNone) continue;
        int n = 0;
        for (int yy = std::max(0, y - q); yy <= std::min(s.height - 1, y + q); ++yy) {
          const std::int16_t* row = s.row(yy);
          // Branch-free: |s' - v| <= t  <=>  (unsigned)(s' - v + t) <= 2t; an
          // absent neighbour (kNone) is excluded explicitly.
          for (int xx = std::max(0, x - q); xx <= std::min(s.width - 1, x + q); ++xx)
            n += (row[xx] != kNone) &
                 (static_cast<unsigned>(row[xx] - v + incon_thresh) <= static_cast<unsigned>(2 * incon_thresh));
        }
        if (n >= min_support) c.at(x, y) = static_cast<std::int16_t>(v);
      }
    }
  });
  return c;
}

SparseMap redundancy_filter(const SparseMap& c, int redun_dist, int redun_thresh) {
  if (redun_dist <= 0) return c;
  SparseMap k(c.width, c.height, kNone);
  for (int y = 0; y < c.height; ++y) {
    for (int x = 0; x < c.width; ++x) {
      const int v = c.at(x, y);
      if (v == kNone) continue;
      bool redundant = false;
      for (int j = 1; j <= redun_dist && !redundant; ++j) {
        if (x - j >= 0 && k.at(x - j, y) != kNone && std::abs(c.at(x - j, y) - v) <= redun_thresh) redundant = true;
        if (y - j >= 0 && k.at(x, y - j) != kNone && std::abs(c.at(x, y - j) - v) <= redun_thresh) redundant = true;
      }
      if (!redundant) k.at(x, y) = static_cast<std::int16_t>(v);
    }
  }
  return k;
}

SupportResult run_support(const FrameBuffer& fb, const SupportParams& p, const SynthParams& s, int threads) {
  const CensusImage cl = census_transform(left_of(fb), p.window, threads);
  const CensusImage cr = census_transform(right_of(fb), p.window, threads);
  SupportResult r;
  r.support = support_match(cl, cr, p, threads);
  r.consistent = consistency_filter(r.support, s.incon_win, p.incon_thresh, p.min_support, threads);
  r.kept = redundancy_filter(r.consistent, p.redun_dist, p.redun_thresh);
  return r;
}

}  // namespace elas
