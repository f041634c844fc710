// Properties of the reference model on random and synthetic frames: shifted
// pairs give their shift, the stages agree with a direct (slow) reading of
// SPEC §4 and §9, threads do not change results, the pipeline is
// deterministic.
#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <cstdlib>
#include <random>
#include <vector>

#include "elas/delaunay.hpp"
#include "elas/dense.hpp"
#include "elas/pipeline.hpp"
#include "elas/support.hpp"
#include "test_helpers.hpp"

using namespace elas;
using elas_test::random_image;
using elas_test::shifted_pair;

namespace {

// A shifted pair with some pixels of the right image replaced by noise, so
// that matching is not trivially unambiguous everywhere.
elas_test::Pair noisy_pair(int w, int h, int k, unsigned seed, int noise_per_mille) {
  elas_test::Pair p = shifted_pair(w, h, k, seed);
  std::mt19937 rng(seed + 1000);
  std::uniform_int_distribution<int> u(0, 999), v(0, 255);
  for (auto& px : p.right.px)
    if (u(rng) < noise_per_mille) px = static_cast<std::uint8_t>(v(rng));
  return p;
}

// SPEC §4, read literally, the support left-right check included: the
// right-view winner dRs(xr) by brute force from its own definition.
SparseMap support_oracle(const CensusImage& cl, const CensusImage& cr, const SupportParams& p) {
  const int w = cl.width(), h = cl.height(), rs = cl.radius();
  auto cost = [&](int x, int y, int d) { return hamming(cl.at(x, y), cr.at(x - d, y), cl.words()); };
  // d is a candidate of left pixel x: x interior, d <= dmax(x)
  auto candidate = [&](int x, int d) { return x >= rs && x < w - rs && d >= 0 && d <= std::min(p.disp_num - 1, x - rs); };
  auto right_winner = [&](int xr, int y) {
    int best = INT_MAX, dr = -1;
    for (int d = 0; d < 256; ++d)
      if (candidate(xr + d, d) && cost(xr + d, y, d) < best) {
        best = cost(xr + d, y, d);
        dr = d;
      }
    return dr;
  };
  SparseMap s(w, h, kNone);
  for (int y = rs; y < h - rs; ++y)
    for (int x = rs; x < w - rs; ++x) {
      const int dmax = std::min(p.disp_num - 1, x - rs);
      if (dmax + 1 < p.min_candidates) continue;
      std::vector<int> c;
      for (int d = 0; d <= dmax; ++d) c.push_back(cost(x, y, d));
      int m1 = INT_MAX;
      for (int v : c) m1 = std::min(m1, v);
      int d1 = 0;
      while (c[d1] != m1) ++d1;
      int m2 = INT_MAX;
      for (int d = 0; d <= dmax; ++d)
        if (std::abs(d - d1) > p.m2_excl) m2 = std::min(m2, c[d]);
      if (m2 == INT_MAX) continue;
      const bool ok = p.ratio > 0 ? static_cast<double>(m1) < m2 * (p.ratio / 256.0)
                                  : m1 < m2 / 2 + m2 / 4 + m2 / 8 + m2 / 32;
      if (!ok) continue;
      if (p.lr_en) {
        const int dr = right_winner(x - d1, y);
        if (dr < 0 || std::abs(dr - d1) > p.lr_thresh) continue;
      }
      s.at(x, y) = static_cast<std::int16_t>(d1);
    }
  return s;
}

int floor_div(int a, int b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

// The sub-pixel amendment (docs/spec-decisions.md), read literally: the
// vertex 16 (c- - c+) / (2 (c- - 2 c + c+)) rounded half up, clamped to -8..7.
int subpixel_oracle(int cm, int c, int cp) {
  const int num = 16 * (cm - cp), den = 2 * (cm - 2 * c + cp);
  return std::clamp(floor_div(2 * num + den, 2 * den), -8, 7);
}

// The median amendment, read literally: the 5th of the 9 values of the 3x3
// window, invalid and outside pixels as -1 (below every word).
std::vector<std::uint16_t> median_oracle(const std::vector<std::uint16_t>& d, int w, int h) {
  std::vector<std::uint16_t> out(d.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::vector<int> v;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
          const bool inside = x + i >= 0 && x + i < w && y + j >= 0 && y + j < h;
          const std::uint16_t word = inside ? d[static_cast<std::size_t>(y + j) * w + x + i] : kDispInvalid;
          v.push_back(word == kDispInvalid ? -1 : word);
        }
      std::sort(v.begin(), v.end());
      out[static_cast<std::size_t>(y) * w + x] = v[4] < 0 ? kDispInvalid : static_cast<std::uint16_t>(v[4]);
    }
  return out;
}

// SPEC §9, read literally: candidates, E, dL, then dR per right pixel from
// its own definition; then the sub-pixel and median amendments.
DenseResult dense_oracle(const CensusImage& cl, const CensusImage& cr, const FrameBuffer& fb, const GridMasks& g,
                         const DenseParams& p) {
  const int w = cl.width(), h = cl.height(), rd = cl.radius();
  DenseResult r;
  r.left_raw = SparseMap(w, h, kNone);
  r.disp.assign(static_cast<std::size_t>(w) * h, kDispInvalid);
  auto candidate = [&](int x, int y, int d) {
    if (x < rd || x >= w - rd || y < rd || y >= h - rd || d < 0 || d > std::min(p.disp_num - 1, x - rd)) return false;
    const int mu = fb.prior(x, y);
    return (mu != kNone && std::abs(d - mu) <= p.plane_radius) || g.test(x / g.grid_size(), y / g.grid_size(), d);
  };
  auto energy = [&](int x, int y, int d) {
    const int mu = fb.prior(x, y);
    const bool band = mu != kNone && std::abs(d - mu) <= p.plane_radius;
    return hamming(cl.at(x, y), cr.at(x - d, y), cl.words()) + (band ? p.pen[std::abs(d - mu)] : p.pen_out);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      int best = INT_MAX;
      for (int d = 0; d < p.disp_num; ++d)
        if (candidate(x, y, d) && energy(x, y, d) < best) {
          best = energy(x, y, d);
          r.left_raw.at(x, y) = static_cast<std::int16_t>(d);
        }
    }
    for (int x = 0; x < w; ++x) {
      const int dl = r.left_raw.at(x, y);
      if (dl < 0) continue;
      bool ok = true;
      if (p.lr_en) {
        const int xr = x - dl;
        int best = INT_MAX, dr = -1;
        for (int d = 0; d < p.disp_num && xr + d < w; ++d)
          if (candidate(xr + d, y, d) && energy(xr + d, y, d) < best) {
            best = energy(xr + d, y, d);
            dr = d;
          }
        ok = dr >= 0 && std::abs(dr - dl) <= p.lr_thresh;
      }
      int f = 0;
      if (p.subpixel_en && candidate(x, y, dl - 1) && candidate(x, y, dl + 1))
        f = subpixel_oracle(energy(x, y, dl - 1), energy(x, y, dl), energy(x, y, dl + 1));
      if (ok) r.disp[static_cast<std::size_t>(y) * w + x] = static_cast<std::uint16_t>(16 * dl + f);
    }
  }
  if (p.median == 3) r.disp = median_oracle(r.disp, w, h);
  return r;
}

}  // namespace

// On uniform noise a few census descriptors repeat (a centre darker or
// brighter than its whole window gives all ones or all zeros), so "exactly k"
// can only fail through such an exact tie: C(d) = 0 for a smaller d.
TEST_CASE("support: a right image shifted by k gives disparity k wherever accepted", "[properties][support]") {
  for (int ws : {5, 9})
    for (int k : {0, 3, 17}) {
      const elas_test::Pair pr = shifted_pair(64, 24, k, 100 + k);
      const int rs = (ws - 1) / 2;
      const CensusImage cl = census_transform(pr.left, ws), cr = census_transform(pr.right, ws);
      for (int excl : {0, 1}) {
        SupportParams p;
        p.window = ws;
        p.disp_num = 32;
        p.m2_excl = excl;
        const SparseMap s = support_match(cl, cr, p);
        int eligible = 0, accepted = 0;
        for (int y = rs; y < 24 - rs; ++y)
          for (int x = rs; x < 64 - rs; ++x) {
            // d = k is a candidate and the whole window is a shifted copy
            if (x - rs < k || x - rs + 1 < p.min_candidates) continue;
            ++eligible;
            const int d = s.at(x, y);
            INFO("ws " << ws << " k " << k << " M2_EXCL " << excl << " at " << x << "," << y << ": " << d);
            if (d != kNone && d != k) {
              // only an exact tie next to k (excluded from m2) can win
              REQUIRE(excl > 0);
              REQUIRE(d < k);
              REQUIRE(k - d <= excl);
              REQUIRE(hamming(cl.at(x, y), cr.at(x - d, y), cl.words()) == 0);
            }
            accepted += d == k;
          }
        CHECK(eligible > 300);
        CHECK(accepted >= eligible * 9 / 10);
      }
    }
}

TEST_CASE("dense: a shifted pair gives k where the mask or the prior holds k", "[properties][dense]") {
  const int w = 64, h = 24;
  for (int k : {0, 5, 12}) {
    const elas_test::Pair pr = shifted_pair(w, h, k, 200 + k);
    FrameBuffer fb = make_frame_buffer(pr.left, pr.right);
    const CensusImage cl = census_transform(pr.left, 5), cr = census_transform(pr.right, 5);
    DenseParams p;
    p.disp_num = 32;
    p.grid_size = 8;
    for (int with_prior = 0; with_prior < 2; ++with_prior) {
      GridMasks g(w, h, 8, 32);
      if (with_prior) {
        set_prior(fb, SparseMap(w, h, static_cast<std::int16_t>(k)));
      } else {
        for (int gy = 0; gy < g.rows(); ++gy)
          for (int gx = 0; gx < g.cols(); ++gx)
            for (int d : {k, k + 3, 30, k >= 2 ? k - 2 : 1}) g.set(gx, gy, d);
      }
      const DenseResult r = run_dense(fb, g, p);
      int total = 0, good = 0;
      for (int y = 2; y < h - 2; ++y)
        for (int x = 2 + k; x < w - 2; ++x) {
          const int dl = r.left_raw.at(x, y);
          INFO("k " << k << " prior " << with_prior << " at " << x << "," << y << ": dL " << dl);
          // E(k) = C(k) + pen = 0 + pen is the least possible energy: with the
          // prior (PEN[0] = 0 < PEN[i]) nothing ties it; with the mask only
          // (PEN_OUT everywhere) a smaller d of cost 0 can
          if (dl != k) {
            REQUIRE(!with_prior);
            REQUIRE(dl < k);
            REQUIRE(hamming(cl.at(x, y), cr.at(x - dl, y), cl.words()) == 0);
          }
          ++total;
          const std::uint16_t v = r.disp[static_cast<std::size_t>(y) * w + x];
          good += v != kDispInvalid && disp16_integer(v) == k;
        }
      CHECK(good >= total * 95 / 100);
    }
  }
}

TEST_CASE("support_match equals a literal reading of SPEC §4", "[properties][support]") {
  const elas_test::Pair pr = noisy_pair(72, 20, 6, 7, 300);
  for (int ws : {5, 9}) {
    const CensusImage cl = census_transform(pr.left, ws), cr = census_transform(pr.right, ws);
    for (int ratio : {0, 128, 205, 255})
      for (int excl : {0, 1, 2})
        for (int minc : {2, 10})
          for (int lr : {-1, 0, 1, 2}) {  // -1: SUPPORT_LR_EN = 0, else SUPPORT_LR_THRESH
            SupportParams p;
            p.window = ws;
            p.disp_num = 24;
            p.ratio = ratio;
            p.m2_excl = excl;
            p.min_candidates = minc;
            p.lr_en = lr >= 0;
            p.lr_thresh = std::max(lr, 0);
            INFO("ws " << ws << " RATIO " << ratio << " M2_EXCL " << excl << " MIN_CANDIDATES " << minc
                       << " LR " << lr);
            const SparseMap s = support_match(cl, cr, p);
            REQUIRE(s == support_oracle(cl, cr, p));
            int n = 0;
            for (auto v : s.px) n += v != kNone;
            CHECK(n > 0);
          }
  }
}

// The check only removes points, a larger threshold removes fewer, and
// threshold 255 removes none (every accepted d1 is a candidate of its own
// right pixel x - d1, so dRs(x - d1) exists and |dRs - d1| < D <= 255).
TEST_CASE("support left-right check: removes only, monotone in the threshold, 255 removes none",
          "[properties][support]") {
  int removed_at_0 = 0, compared = 0;
  for (unsigned seed : {11u, 12u, 13u})
    for (int noise : {100, 400}) {
      const elas_test::Pair pr = noisy_pair(96, 24, 3 + static_cast<int>(seed % 5), seed, noise);
      for (int ws : {5, 9}) {
        const CensusImage cl = census_transform(pr.left, ws), cr = census_transform(pr.right, ws);
        SupportParams p;
        p.window = ws;
        p.disp_num = 32;
        p.min_candidates = 4;
        p.lr_en = false;
        const SparseMap off = support_match(cl, cr, p);
        p.lr_en = true;
        SparseMap prev(off.width, off.height, kNone);
        for (int t : {0, 1, 2, 5, 31, 255}) {
          p.lr_thresh = t;
          const SparseMap on = support_match(cl, cr, p);
          INFO("seed " << seed << " noise " << noise << " ws " << ws << " SUPPORT_LR_THRESH " << t);
          for (std::size_t i = 0; i < on.px.size(); ++i) {
            if (on.px[i] != kNone) REQUIRE(on.px[i] == off.px[i]);     // removes only
            if (prev.px[i] != kNone) REQUIRE(on.px[i] == prev.px[i]);  // monotone
            removed_at_0 += t == 0 && off.px[i] != kNone && on.px[i] == kNone;
          }
          if (t == 255) REQUIRE(on == off);
          prev = on;
          ++compared;
        }
      }
    }
  CHECK(compared == 72);
  CHECK(removed_at_0 > 50);  // the check has something to do on these frames
}

TEST_CASE("dense_match equals a literal reading of SPEC §9", "[properties][dense]") {
  const int w = 56, h = 14;
  const elas_test::Pair pr = noisy_pair(w, h, 4, 9, 200);
  FrameBuffer fb = make_frame_buffer(pr.left, pr.right);
  std::mt19937 rng(42);
  SparseMap prior(w, h, kNone);
  for (auto& v : prior.px)
    if (rng() % 3) v = static_cast<std::int16_t>(rng() % 20);
  set_prior(fb, prior);
  GridMasks g(w, h, 4, 32);
  for (auto& b : g.beats()) {
    const std::uint64_t r1 = rng(), r2 = rng();
    b = r1 & r2 & 0xFFFFFFFFu;  // about one bit in four
  }
  for (int wd : {3, 5}) {
    const CensusImage cl = census_transform(pr.left, wd), cr = census_transform(pr.right, wd);
    for (int radius : {0, 2, 4})
      for (int lr : {0, 1})
        for (int thr : {0, 1})
          for (int post : {0, 1, 2, 3}) {
          DenseParams p;
          p.window = wd;
          p.disp_num = 20;
          p.grid_size = 4;
          p.plane_radius = radius;
          p.lr_en = lr != 0;
          p.lr_thresh = thr;
          p.pen_out = 11;
          p.subpixel_en = post & 1;
          p.median = post & 2 ? 3 : 0;
          INFO("Wd " << wd << " radius " << radius << " LR " << lr << " thresh " << thr << " SUBPIXEL_EN "
                     << p.subpixel_en << " MEDIAN " << p.median);
          const DenseResult a = dense_match(cl, cr, fb, g, p);
          const DenseResult b = dense_oracle(cl, cr, fb, g, p);
          REQUIRE(a.left_raw == b.left_raw);
          REQUIRE(a.disp == b.disp);
          int valid = 0, rejected = 0;
          for (std::size_t i = 0; i < a.disp.size(); ++i) {
            valid += a.disp[i] != kDispInvalid;
            rejected += a.left_raw.px[i] != kNone && a.disp[i] == kDispInvalid;
          }
          CHECK(valid > 0);
          if (lr && !thr && !p.median) CHECK(rejected > 0);  // the check has something to do here
          int fractional = 0;
          for (auto v : a.disp) fractional += v != kDispInvalid && v % 16 != 0;
          if (p.subpixel_en) CHECK(fractional > 0);
          else CHECK(fractional == 0);
          }
  }
}

TEST_CASE("threads = 1 and threads = 2, 3 give identical results", "[properties]") {
  const int w = 64, h = 48;
  const elas_test::Pair pr = noisy_pair(w, h, 5, 3, 100);
  const CensusImage c1 = census_transform(pr.left, 9, 1), r1 = census_transform(pr.right, 9, 1);
  SupportParams sp;
  sp.disp_num = 32;
  const SparseMap s1 = support_match(c1, r1, sp, 1);
  const SparseMap f1 = consistency_filter(s1, 4, 1, sp.min_support, 1);
  FrameBuffer fb = make_frame_buffer(pr.left, pr.right);
  SparseMap prior(w, h, kNone);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w / 2; ++x) prior.at(x, y) = static_cast<std::int16_t>((x + y) % 9);
  set_prior(fb, prior);
  DenseParams dp;
  dp.disp_num = 32;
  const GridMasks g = build_grid(points_of(f1), w, h, dp.grid_size, 32, 32, false);
  const DenseResult d1 = run_dense(fb, g, dp, 1);
  for (int t : {2, 3}) {
    INFO("threads " << t);
    const CensusImage c2 = census_transform(pr.left, 9, t), r2 = census_transform(pr.right, 9, t);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int i = 0; i < c1.words(); ++i) REQUIRE(c1.at(x, y)[i] == c2.at(x, y)[i]);
    const SparseMap s2 = support_match(c2, r2, sp, t);
    CHECK(s2 == s1);
    CHECK(consistency_filter(s2, 4, 1, sp.min_support, t) == f1);
    const DenseResult d2 = run_dense(fb, g, dp, t);
    CHECK(d2.left_raw == d1.left_raw);
    CHECK(d2.disp == d1.disp);
  }
}

TEST_CASE("run_pipeline in grid-only mode: deterministic, stages consistent, shift recovered", "[properties][pipeline]") {
  const int w = 96, h = 48, k = 7;
  const elas_test::Pair pr = shifted_pair(w, h, k, 77);
  PipelineParams p;
  set_disparities(p, 32);
  p.grid_only = true;
  PipelineInputs in;
  in.left = &pr.left;
  in.right = &pr.right;
  p.threads = 1;
  const PipelineResult a = run_pipeline(in, p);
  const PipelineResult b = run_pipeline(in, p);
  p.threads = 2;
  const PipelineResult c = run_pipeline(in, p);
  for (const PipelineResult* r : {&b, &c}) {
    CHECK(r->support.support == a.support.support);
    CHECK(r->support.kept == a.support.kept);
    CHECK(r->records == a.records);
    CHECK(r->grid == a.grid);
    CHECK(r->frame.words == a.frame.words);
    CHECK(r->dense.left_raw == a.dense.left_raw);
    CHECK(r->dense.disp == a.dense.disp);
  }
  // stages fit together
  CHECK(a.kept == points_of(a.support.kept));
  CHECK(a.records == pack_records(a.kept));
  CHECK(a.grid == build_grid(a.kept, w, h, p.dense.grid_size, 32, 32, false));
  CHECK(a.used.empty());
  CHECK(a.triangles.empty());
  for (std::uint32_t word : a.frame.words) REQUIRE((word >> 16) == 0u);  // prior NONE everywhere
  REQUIRE(a.kept.size() > 1000u);
  // k, or k - 1 through an exact descriptor tie (see above), which the
  // consistency filter (INCON_THRESH 1) lets through
  std::size_t exact = 0;
  for (const SupportPoint& s : a.kept) {
    REQUIRE((s.d == k || s.d == k - 1));
    exact += s.d == k;
  }
  CHECK(exact >= a.kept.size() * 99 / 100);
  // every cell holds k - 1..k + 1, so the interior right of the shift is k
  int good = 0, total = 0;
  for (int y = 2; y < h - 2; ++y)
    for (int x = 2 + k; x < w - 2; ++x) {
      ++total;
      const std::uint16_t v = a.dense.disp[static_cast<std::size_t>(y) * w + x];
      good += v != kDispInvalid && disp16_integer(v) == k;
    }
  CHECK(good >= total * 95 / 100);

  // a prior from a file replaces H2..H4
  SparseMap prior(w, h, static_cast<std::int16_t>(k));
  in.prior_override = &prior;
  const PipelineResult o = run_pipeline(in, p);
  CHECK(prior_of(o.frame) == prior);
}

TEST_CASE("run_pipeline with the H2 bound: at most N points, from the kept ones, the prior of their triangles",
          "[properties][pipeline]") {
  const int w = 160, h = 64, k = 9;
  const elas_test::Pair pr = shifted_pair(w, h, k, 5);
  PipelineParams p;
  set_disparities(p, 32);
  p.threads = 2;
  p.host.support_max_points = 300;
  PipelineInputs in;
  in.left = &pr.left;
  in.right = &pr.right;
  in.triangulate = [](const std::vector<SupportPoint>& pts, std::vector<Triangle>& out) { delaunay_triangulate(pts, out); };
  const PipelineResult r = run_pipeline(in, p);
  REQUIRE(r.kept.size() > 2000u);
  CHECK(r.used.size() <= 300u);
  CHECK(r.used.size() > 100u);
  CHECK(r.used == subsample(r.kept, p.host, w, h));
  for (const SupportPoint& u : r.used) CHECK(std::find(r.kept.begin(), r.kept.end(), u) != r.kept.end());
  CHECK(r.triangles == delaunay_triangulate(r.used));
  FrameBuffer fb = make_frame_buffer(pr.left, pr.right);
  rasterize_prior(fb, r.used, r.triangles, 32, p.host);
  CHECK(fb.words == r.frame.words);
  CHECK(r.prior_stats.pixels > w * h / 2);
}

TEST_CASE("run_pipeline: a flat frame is the trailer alone, options and errors", "[properties][pipeline]") {
  const ImageU8 flat(40, 30, 128);
  PipelineParams p;
  set_disparities(p, 16);
  p.threads = 1;
  PipelineInputs in;
  in.left = &flat;
  in.right = &flat;
  const PipelineResult r = run_pipeline(in, p);
  // every descriptor is zero: C(d) = 0 for all d, m2 = 0, nothing is accepted
  CHECK(r.kept.empty());
  CHECK(r.records == std::vector<std::uint32_t>{0xFFF00000u});
  for (std::uint64_t b : r.grid.beats()) CHECK(b == 0u);
  REQUIRE(r.dense.disp.size() == 40u * 30u);
  for (std::uint16_t v : r.dense.disp) REQUIRE(v == kDispInvalid);

  // diffusion is applied to the grid of all kept points
  const elas_test::Pair pr = shifted_pair(64, 40, 4, 5);
  in.left = &pr.left;
  in.right = &pr.right;
  p.host.grid_diffusion = true;
  const PipelineResult d = run_pipeline(in, p);
  REQUIRE_FALSE(d.kept.empty());
  CHECK(d.grid == build_grid(d.kept, 64, 40, p.dense.grid_size, 16, 16, true));
  CHECK(d.records.size() <= max_record_words(64, 40, 9));

  // bad inputs
  const ImageU8 small(8, 30);
  in.left = &small;
  in.right = &small;
  CHECK_THROWS_AS(run_pipeline(in, p), ParamError);
  in.right = &flat;
  CHECK_THROWS_AS(run_pipeline(in, p), std::invalid_argument);
  in.left = &flat;
  p.support.m2_excl = 3;
  CHECK_THROWS_AS(run_pipeline(in, p), ParamError);
}
