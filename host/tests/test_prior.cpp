// H2 and H4 (SPEC §8): subsampling, corners, exact planes and validity,
// round-half-up prior, the top-left fill rule, and the rasterizer checked
// pixel by pixel against the spec's formulas.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>

#include "elas/delaunay.hpp"
#include "elas/frame.hpp"
#include "elas/grid.hpp"
#include "elas/prior.hpp"

using namespace elas;

namespace {

FrameBuffer blank_frame(int w, int h, std::uint32_t fill = 0) {
  FrameBuffer fb;
  fb.width = w;
  fb.height = h;
  fb.words.assign(static_cast<std::size_t>(w) * h, fill);
  return fb;
}

Plane plane(std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t den) {
  Plane p;
  p.a = a;
  p.b = b;
  p.c = c;
  p.den = den;
  p.valid = true;
  return p;
}

// The prior of every pixel by the per-pixel rule (triangle_covers +
// plane_prior over each triangle's clipped bounding box), each pixel in at
// most one triangle; `covered` counts the pixels given a prior.
std::vector<int> expected_prior(const std::vector<SupportPoint>& pts, const std::vector<Triangle>& tris, int w, int h,
                                int disp, const HostParams& hp, long long& covered) {
  std::vector<int> want(static_cast<std::size_t>(w) * h, kNone);
  covered = 0;
  for (const auto& t : tris) {
    const SupportPoint &a = pts[t[0]], &b = pts[t[1]], &c = pts[t[2]];
    const Plane pl = fit_plane(a, b, c);
    if (!plane_slope_ok(pl, hp)) continue;
    for (int y = std::max(0, std::min({a.y, b.y, c.y})); y <= std::min(h - 1, std::max({a.y, b.y, c.y})); ++y)
      for (int x = std::max(0, std::min({a.x, b.x, c.x})); x <= std::min(w - 1, std::max({a.x, b.x, c.x})); ++x)
        if (triangle_covers(a, b, c, x, y)) {
          REQUIRE(want[static_cast<std::size_t>(y) * w + x] == kNone);
          want[static_cast<std::size_t>(y) * w + x] = plane_prior(pl, x, y, disp);
          ++covered;
        }
  }
  return want;
}

}  // namespace

TEST_CASE("subsample keeps every K-th record from the first", "[prior]") {
  std::vector<SupportPoint> pts;
  for (int i = 0; i < 10; ++i) pts.push_back({i, 0, i});
  const auto s3 = subsample(pts, 3);
  REQUIRE(s3.size() == 4);
  CHECK(s3[0].x == 0);
  CHECK(s3[1].x == 3);
  CHECK(s3[2].x == 6);
  CHECK(s3[3].x == 9);
  CHECK(subsample(pts, 1) == pts);
  CHECK(subsample(pts, 10).size() == 1);
  CHECK(subsample(pts, 11).size() == 1);
  CHECK(subsample({}, 8).empty());
}

namespace {
// SPEC-literal reading of the bounded H2 rule (docs/spec-decisions.md).
std::vector<SupportPoint> cells_reference(const std::vector<SupportPoint>& pts, int cell, int w, int h) {
  const int cols = (w + cell - 1) / cell, rows = (h + cell - 1) / cell;
  std::vector<std::vector<int>> members(static_cast<std::size_t>(cols) * rows);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) members[(pts[i].y / cell) * cols + pts[i].x / cell].push_back(i);
  std::vector<int> keep;
  for (const auto& m : members) {
    if (m.empty()) continue;
    int lo = m[0], hi = m[0];
    for (int i : m) {
      if (pts[i].d < pts[lo].d) lo = i;
      if (pts[i].d > pts[hi].d) hi = i;
    }
    if (pts[hi].d - pts[lo].d <= kSupportCellRange) {
      keep.push_back(m[0]);
    } else {
      keep.push_back(lo);
      keep.push_back(hi);
    }
  }
  std::sort(keep.begin(), keep.end());
  std::vector<SupportPoint> out;
  for (int i : keep) out.push_back(pts[i]);
  return out;
}

std::vector<SupportPoint> random_raster_points(std::mt19937& rng, int w, int h, double density) {
  std::bernoulli_distribution keep(density);
  std::uniform_int_distribution<int> d(0, 60);
  std::vector<SupportPoint> pts;
  int base = d(rng);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (keep(rng)) pts.push_back({x, y, rng() % 4 == 0 ? d(rng) : base + static_cast<int>(rng() % 3)});
  return pts;
}
}  // namespace

TEST_CASE("subsample_cells: first point of a flat block, both extremes of a block with an edge", "[prior]") {
  // 10 x 4 frame, blocks of 4: x 0..3, 4..7, 8..9, one row of blocks.
  // Block 0: d 10, 12, 11, 8 spans 4: its first lowest (3,2,8) and first
  // highest (2,0,12). Block 1: d 20, 30, 20, 30, 19: (6,3,19) and the first
  // 30, (6,0,30). Block 2: one point, kept.
  const std::vector<SupportPoint> pts{{1, 0, 10}, {2, 0, 12}, {5, 0, 20}, {6, 0, 30}, {0, 1, 11},
                                      {4, 1, 20}, {7, 1, 30}, {9, 1, 5},  {3, 2, 8},  {6, 3, 19}};
  const auto s = subsample_cells(pts, 4, 10, 4);
  CHECK(s == std::vector<SupportPoint>{{2, 0, 12}, {6, 0, 30}, {9, 1, 5}, {3, 2, 8}, {6, 3, 19}});
  CHECK(subsample_cells(pts, 4, 10, 4) == cells_reference(pts, 4, 10, 4));
  CHECK(subsample_cells({}, 4, 10, 4).empty());
  CHECK(subsample_cells(pts, 1, 10, 4) == pts);  // 1 x 1 blocks keep everything
  // A flat block (span <= kSupportCellRange) keeps its first point only.
  CHECK(subsample_cells({{1, 1, 7}, {2, 1, 9}, {0, 2, 8}}, 4, 10, 4) == std::vector<SupportPoint>{{1, 1, 7}});
}

TEST_CASE("subsample_cells equals the literal rule on random raster sets", "[prior]") {
  std::mt19937 rng(77);
  for (int iter = 0; iter < 30; ++iter) {
    const int w = std::uniform_int_distribution<int>(1, 200)(rng), h = std::uniform_int_distribution<int>(1, 120)(rng);
    const int cell = std::uniform_int_distribution<int>(1, 20)(rng);
    const auto pts = random_raster_points(rng, w, h, std::uniform_real_distribution<double>(0.01, 0.9)(rng));
    CHECK(subsample_cells(pts, cell, w, h) == cells_reference(pts, cell, w, h));
  }
}

TEST_CASE("H2 bound: at most N points, SPEC's every K-th while it keeps to N, else the smallest block size that does",
          "[prior]") {
  std::mt19937 rng(5);
  int bounded = 0, spec_rule = 0;
  for (int iter = 0; iter < 40; ++iter) {
    const int w = std::uniform_int_distribution<int>(20, 400)(rng), h = std::uniform_int_distribution<int>(20, 200)(rng);
    const auto pts = random_raster_points(rng, w, h, 0.3);
    HostParams hp;
    hp.subsample = std::uniform_int_distribution<int>(1, 12)(rng);
    hp.support_max_points = std::uniform_int_distribution<int>(2, 3000)(rng);
    INFO("iteration " << iter << ": " << w << "x" << h << ", " << pts.size() << " points, K " << hp.subsample << ", N "
                      << hp.support_max_points);
    const auto used = subsample(pts, hp, w, h);
    CHECK(used.size() <= static_cast<std::size_t>(hp.support_max_points));
    const std::vector<SupportPoint> every_kth = subsample(pts, hp.subsample);
    const bool applies = every_kth.size() > static_cast<std::size_t>(hp.support_max_points);
    CHECK(support_bound_applies(pts.size(), hp) == applies);
    if (!applies) {
      CHECK(used == every_kth);
      ++spec_rule;
      continue;
    }
    ++bounded;
    int cell = support_cell_size(hp.support_max_points, w, h);
    CHECK(static_cast<long long>((w + cell - 1) / cell) * ((h + cell - 1) / cell) <= hp.support_max_points);
    if (cell > 1)
      CHECK(static_cast<long long>((w + cell - 2) / (cell - 1)) * ((h + cell - 2) / (cell - 1)) > hp.support_max_points);
    while (subsample_cells(pts, cell, w, h).size() > static_cast<std::size_t>(hp.support_max_points)) ++cell;
    CHECK(used == subsample_cells(pts, cell, w, h));
  }
  CHECK(bounded >= 10);  // both branches drawn often
  CHECK(spec_rule >= 10);
  // The edge: N = ceil(n / K) keeps SPEC's points, one fewer takes blocks.
  const std::vector<SupportPoint> nine{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {3, 0, 1}, {4, 0, 1},
                                       {5, 0, 1}, {6, 0, 1}, {7, 0, 1}, {8, 0, 1}};
  HostParams edge;
  edge.subsample = 3;
  edge.support_max_points = 3;
  CHECK(!support_bound_applies(nine.size(), edge));
  CHECK(subsample(nine, edge, 9, 1) == subsample(nine, 3));
  edge.support_max_points = 2;
  CHECK(support_bound_applies(nine.size(), edge));
  CHECK(subsample(nine, edge, 9, 1) == subsample_cells(nine, 5, 9, 1));
  HostParams spec;  // support_max_points = 0: SPEC §8's every K-th record
  const std::vector<SupportPoint> row{{0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {3, 0, 1}, {4, 0, 1}, {5, 0, 1}, {6, 0, 1}, {7, 0, 1}, {8, 0, 1}};
  CHECK(subsample(row, spec, 9, 1) == subsample(row, 8));
  CHECK(!support_bound_applies(row.size(), spec));
}

TEST_CASE("H1 + H2 in one pass equal build_grid and subsample, and throw what they throw", "[prior][grid]") {
  std::mt19937 rng(91);
  for (int iter = 0; iter < 40; ++iter) {
    const int w = std::uniform_int_distribution<int>(16, 300)(rng), h = std::uniform_int_distribution<int>(16, 160)(rng);
    const auto pts = random_raster_points(rng, w, h, std::uniform_real_distribution<double>(0.01, 0.9)(rng));
    HostParams hp;
    hp.support_max_points = iter % 4 == 0 ? 0 : std::uniform_int_distribution<int>(2, 2000)(rng);
    hp.grid_diffusion = iter % 3 == 0;
    const int g = std::uniform_int_distribution<int>(4, 24)(rng), disp_num = std::uniform_int_distribution<int>(16, 128)(rng);
    INFO("iteration " << iter << ": " << w << "x" << h << " N " << hp.support_max_points);
    GridMasks grid;
    std::vector<SupportPoint> used{{1, 2, 3}};  // replaced, not appended to
    build_grid_and_subsample(pts, w, h, g, disp_num, 128, hp, grid, used);
    CHECK(grid == build_grid(pts, w, h, g, disp_num, 128, hp.grid_diffusion));
    CHECK(used == subsample(pts, hp, w, h));
  }
  HostParams hp;
  hp.subsample = 1;  // three points, at most two: the bound applies
  hp.support_max_points = 2;
  GridMasks grid;
  std::vector<SupportPoint> used;
  const auto same_error = [&](const std::vector<SupportPoint>& pts, const char* stage) {
    std::string sequential;
    try {
      (void)build_grid(pts, 10, 10, 4, 64, 64, false);
      (void)subsample(pts, hp, 10, 10);
    } catch (const std::invalid_argument& e) {
      sequential = e.what();
    }
    CHECK_THAT(sequential, Catch::Contains(stage));
    CHECK_THROWS_WITH(build_grid_and_subsample(pts, 10, 10, 4, 64, 64, hp, grid, used), sequential);
  };
  same_error({{0, 5, 1}, {3, 4, 1}, {5, 4, 1}}, "subsample_cells");   // rows out of order
  same_error({{5, 5, 1}, {3, 5, 1}, {7, 5, 1}}, "subsample_cells");   // columns out of order
  same_error({{0, 5, 1}, {3, 4, 1}, {12, 6, 1}}, "build_grid");       // H1 refuses a later point first
  same_error({{0, 1, 1}, {3, 4, 300}, {5, 5, 1}}, "build_grid");      // d outside 0..255
}

TEST_CASE("subsample_cells rejects bad input", "[prior]") {
  CHECK_THROWS_AS(subsample_cells({{0, 0, 1}}, 0, 10, 10), std::invalid_argument);
  CHECK_THROWS_AS(subsample_cells({{10, 0, 1}}, 4, 10, 10), std::invalid_argument);
  CHECK_THROWS_AS(subsample_cells({{0, 5, 1}, {3, 4, 1}}, 4, 10, 10), std::invalid_argument);
  CHECK_THROWS_AS(subsample_cells({{5, 5, 1}, {3, 5, 1}}, 4, 10, 10), std::invalid_argument);
  HostParams hp;
  hp.support_max_points = 1;
  CHECK_THROWS_AS(validate(hp), ParamError);
}

TEST_CASE("corners: order, nearest point's disparity, ties to the first in order", "[prior]") {
  std::vector<SupportPoint> none;
  add_corners(none, 100, 50);
  CHECK(none.empty());

  // (2,0) and (0,2) are both at squared distance 4 from (0,0): the first
  // in (raster) order, (2,0), decides. (97,49) is nearest to (99,49).
  std::vector<SupportPoint> pts{{2, 0, 7}, {0, 2, 9}, {60, 10, 20}, {97, 49, 30}};
  add_corners(pts, 100, 50);
  REQUIRE(pts.size() == 8);
  CHECK(pts[4] == SupportPoint{0, 0, 7});
  CHECK(pts[5] == SupportPoint{99, 0, 20});   // (60,10): 39^2 + 10^2 = 1621 < (97,49): 2^2 + 49^2 = 2405
  CHECK(pts[6] == SupportPoint{0, 49, 9});    // (0,2): 47^2 = 2209 < (2,0): 4+2401
  CHECK(pts[7] == SupportPoint{99, 49, 30});  // (97,49): 4
  // Reversed order of the tied pair: now (0,2) comes first and wins.
  std::vector<SupportPoint> rev{{0, 2, 9}, {2, 0, 7}};
  add_corners(rev, 10, 10);
  CHECK(rev[2] == SupportPoint{0, 0, 9});
}

TEST_CASE("plane: exact Den, A, B, C by Cramer's rule, Den > 0", "[prior]") {
  // d = 10 + x + 2y through (0,0,10), (10,0,20), (0,10,30):
  // Den = det[[0,0,1],[10,0,1],[0,10,1]] = 100, so A = 100, B = 200, C = 1000.
  const SupportPoint p0{0, 0, 10}, p1{10, 0, 20}, p2{0, 10, 30};
  for (const Plane& pl : {fit_plane(p0, p1, p2), fit_plane(p0, p2, p1), fit_plane(p2, p1, p0)}) {
    CHECK(pl.valid);
    CHECK(pl.den == 100);
    CHECK(pl.a == 100);
    CHECK(pl.b == 200);
    CHECK(pl.c == 1000);
  }
  // Collinear: no plane.
  CHECK_FALSE(fit_plane({0, 0, 1}, {5, 5, 2}, {9, 9, 3}).valid);
  // Fractional slope: (0,0,0), (3,0,1), (0,7,2): a = 1/3, b = 2/7.
  // Den = 21, A = 7, B = 6, C = 0.
  const Plane f = fit_plane({0, 0, 0}, {3, 0, 1}, {0, 7, 2});
  CHECK(f.den == 21);
  CHECK(f.a == 7);
  CHECK(f.b == 6);
  CHECK(f.c == 0);
}

TEST_CASE("validity exactly at -0.7 and 7/17", "[prior]") {
  const HostParams h;
  // Den = 170: a = -0.7 is A = -119, a = 7/17 is A = 70.
  CHECK_FALSE(plane_slope_ok(plane(-119, 0, 0, 170), h));
  CHECK(plane_slope_ok(plane(-118, 0, 0, 170), h));
  CHECK_FALSE(plane_slope_ok(plane(70, 0, 0, 170), h));
  CHECK(plane_slope_ok(plane(69, 0, 0, 170), h));
  CHECK(plane_slope_ok(plane(0, 5000, 7, 170), h));  // b does not matter
  Plane invalid = plane(0, 0, 0, 0);
  invalid.valid = false;
  CHECK_FALSE(plane_slope_ok(invalid, h));
  // From triangles: a = (d1 - d0) / 10 over (0,0) (10,0) (0,5).
  CHECK_FALSE(plane_slope_ok(fit_plane({0, 0, 50}, {10, 0, 43}, {0, 5, 50}), h));  // -0.7
  CHECK(plane_slope_ok(fit_plane({0, 0, 50}, {10, 0, 44}, {0, 5, 50}), h));        // -0.6
  // a = 7/17 over (0,0) (17,0) (0,5): d1 - d0 = 7.
  CHECK_FALSE(plane_slope_ok(fit_plane({0, 0, 50}, {17, 0, 57}, {0, 5, 50}), h));
  CHECK(plane_slope_ok(fit_plane({0, 0, 50}, {17, 0, 56}, {0, 5, 50}), h));
  // Thresholds are options: widen to -1 < a < 1.
  HostParams wide;
  wide.slope_min_num = -1;
  wide.slope_min_den = 1;
  wide.slope_max_num = 1;
  wide.slope_max_den = 1;
  CHECK(plane_slope_ok(plane(-119, 0, 0, 170), wide));
  CHECK_FALSE(plane_slope_ok(plane(170, 0, 0, 170), wide));
}

TEST_CASE("prior value: round half up, clamped to 0..DISP_NUM-1", "[prior]") {
  const Plane half = plane(1, 0, 0, 2);  // d = x / 2
  CHECK(plane_prior(half, 0, 0, 128) == 0);
  CHECK(plane_prior(half, 1, 0, 128) == 1);  // 0.5 -> 1
  CHECK(plane_prior(half, 2, 0, 128) == 1);
  CHECK(plane_prior(half, 3, 0, 128) == 2);  // 1.5 -> 2
  CHECK(plane_prior(half, 1000, 0, 128) == 127);
  const Plane third = plane(0, 1, 0, 3);  // d = y / 3
  CHECK(plane_prior(third, 0, 1, 128) == 0);  // 0.333
  CHECK(plane_prior(third, 0, 2, 128) == 1);  // 0.667
  const Plane neg = plane(-1, 0, 0, 2);       // d = -x / 2
  CHECK(plane_prior(neg, 1, 0, 128) == 0);    // -0.5 -> 0 (floor(0))
  CHECK(plane_prior(neg, 3, 0, 128) == 0);    // -1.5 -> -1 -> clamped
  const Plane big = plane(0, 0, 2 * 40 + 1, 2);  // 40.5 everywhere
  CHECK(plane_prior(big, 0, 0, 41) == 40);       // 41 clamped to DISP_NUM - 1
  CHECK(plane_prior(big, 0, 0, 64) == 41);
}

TEST_CASE("fill rule: a split square covers exactly its half-open pixel square", "[prior]") {
  // T1 = (0,0) (4,0) (4,4): top edge and left (diagonal) edge are top-left,
  // right edge x = 4 is not. T2 = (0,0) (4,4) (0,4): left edge x = 0 is
  // top-left, the diagonal (a right edge here) and the bottom edge are not.
  // So T1 gets 0 <= y <= x <= 3, T2 gets 0 <= x < y <= 3.
  const SupportPoint a{0, 0, 5}, b{4, 0, 5}, c{4, 4, 5}, d{0, 4, 9};
  for (int y = -1; y <= 5; ++y)
    for (int x = -1; x <= 5; ++x) {
      const bool in1 = triangle_covers(a, b, c, x, y), in2 = triangle_covers(a, c, d, x, y);
      CHECK(in1 == (0 <= y && y <= x && x <= 3));
      CHECK(triangle_covers(c, b, a, x, y) == in1);  // vertex order does not matter
      CHECK(in2 == (0 <= x && x < y && y <= 3));
    }
  // Rasterized with flat planes of different values: T1 = 5, T2 = 7.
  const std::vector<SupportPoint> pts{{0, 0, 5}, {4, 0, 5}, {4, 4, 5}, {0, 0, 7}, {4, 4, 7}, {0, 4, 7}};
  FrameBuffer fb = blank_frame(8, 8, 0xABCDu);
  const PriorStats st = rasterize_prior(fb, pts, {{0, 1, 2}, {3, 4, 5}}, 128, HostParams{});
  CHECK(st.triangles == 2);
  CHECK(st.valid_planes == 2);
  CHECK(st.pixels == 16);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      const int want = (x <= 3 && y <= 3) ? (y <= x ? 5 : 7) : kNone;
      CHECK(fb.prior(x, y) == want);
      CHECK((fb.words[fb.idx(x, y)] & 0xFFFF) == 0xABCDu);  // L and R bytes untouched
    }
}

TEST_CASE("rasterize_prior clears old priors and skips invalid planes", "[prior]") {
  FrameBuffer fb = blank_frame(20, 10, 0x01FF0000u);  // prior 0xFF present everywhere
  // Steep plane a = 1 (invalid) and a flat one.
  const std::vector<SupportPoint> pts{{0, 0, 0}, {10, 0, 10}, {0, 9, 0}, {19, 0, 3}, {19, 9, 3}, {10, 9, 3}};
  const PriorStats st = rasterize_prior(fb, pts, {{0, 1, 2}, {3, 4, 5}}, 128, HostParams{});
  CHECK(st.valid_planes == 1);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 20; ++x) {
      const bool in2 = triangle_covers(pts[3], pts[4], pts[5], x, y);
      CHECK(fb.prior(x, y) == (in2 ? 3 : kNone));
    }
}

TEST_CASE("random triangulations: each pixel in at most one triangle, prior = formula", "[prior]") {
  for (unsigned seed = 0; seed < 24; ++seed) {
    std::mt19937 rng(seed);
    const int w = 40 + static_cast<int>(rng() % 90), h = 20 + static_cast<int>(rng() % 60);
    const int n = 4 + static_cast<int>(rng() % 120);
    const bool lattice = seed % 4 == 0;
    // Points may overshoot the frame (clipping) on some seeds.
    const int over = seed % 3 == 0 ? 6 : 0;
    std::vector<SupportPoint> pts;
    for (int i = 0; i < n; ++i) {
      int x = static_cast<int>(rng() % (w + over)), y = static_cast<int>(rng() % (h + over));
      if (lattice) x -= x % 4, y -= y % 4;
      // Disparities spread enough to make some planes invalid and some values clamp.
      pts.push_back({x, y, static_cast<int>(rng() % 48)});
    }
    const auto tris = delaunay_triangulate(pts);
    const int disp = 40;
    const HostParams hp;
    FrameBuffer fb = blank_frame(w, h);
    const PriorStats st = rasterize_prior(fb, pts, tris, disp, hp);
    long long covered_valid = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int count = 0, owner = -1;
        for (int t = 0; t < static_cast<int>(tris.size()); ++t)
          if (triangle_covers(pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]], x, y)) ++count, owner = t;
        REQUIRE(count <= 1);
        // Strictly inside the hull (all 8 neighbours' triangles aside): a
        // pixel inside some triangle's interior, or on an interior edge, is
        // covered; checked via the winding of the hull below.
        int want = kNone;
        if (owner >= 0) {
          const auto& tr = tris[owner];
          const Plane pl = fit_plane(pts[tr[0]], pts[tr[1]], pts[tr[2]]);
          if (plane_slope_ok(pl, hp)) {
            want = plane_prior(pl, x, y, disp);
            ++covered_valid;
          }
        }
        REQUIRE(fb.prior(x, y) == want);
      }
    CHECK(st.pixels == covered_valid);
  }
}

TEST_CASE("coverage: hull interior pixels exactly once, bottom/right hull edges never", "[prior]") {
  for (unsigned seed = 0; seed < 16; ++seed) {
    std::mt19937 rng(100 + seed);
    const int w = 60, h = 40;
    std::vector<SupportPoint> pts;
    const int n = 5 + static_cast<int>(rng() % 60);
    for (int i = 0; i < n; ++i) pts.push_back({static_cast<int>(rng() % w), static_cast<int>(rng() % h), 1});
    if (seed % 2) {  // a rectangle hull: axis-aligned bottom and right edges
      pts.push_back({3, 2, 1});
      pts.push_back({w - 4, 2, 1});
      pts.push_back({3, h - 3, 1});
      pts.push_back({w - 4, h - 3, 1});
    }
    DelaunayStats ds;
    const auto tris = delaunay_triangulate(pts, &ds);
    if (ds.degenerate) continue;
    // The hull's edges from the triangulation's boundary (directed edges
    // without a twin), orient > 0 like the triangles.
    std::vector<std::pair<int, int>> hull_edges;
    for (const auto& t : tris)
      for (int k = 0; k < 3; ++k) {
        const int a = t[k], b = t[(k + 1) % 3];
        bool twin = false;
        for (const auto& u : tris)
          for (int j = 0; j < 3; ++j) twin |= (u[j] == b && u[(j + 1) % 3] == a);
        if (!twin) hull_edges.push_back({a, b});
      }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int count = 0;
        for (const auto& t : tris) count += triangle_covers(pts[t[0]], pts[t[1]], pts[t[2]], x, y);
        bool strictly_inside = true, on_boundary = false, on_vertex = false, outside = false;
        bool on_bottom_right = false;
        const SupportPoint q{x, y, 0};
        for (const auto& [a, b] : hull_edges) {
          const std::int64_t o = orient2d(pts[a], pts[b], q);
          if (o < 0) outside = true;
          if (o <= 0) strictly_inside = false;
          if (o == 0 && std::min(pts[a].x, pts[b].x) <= x && x <= std::max(pts[a].x, pts[b].x) &&
              std::min(pts[a].y, pts[b].y) <= y && y <= std::max(pts[a].y, pts[b].y)) {
            on_boundary = true;
            if ((pts[a].x == x && pts[a].y == y) || (pts[b].x == x && pts[b].y == y)) on_vertex = true;
            const int ex = pts[b].x - pts[a].x, ey = pts[b].y - pts[a].y;
            if (!((ey == 0 && ex > 0) || ey < 0)) on_bottom_right = true;
          }
        }
        if (strictly_inside) REQUIRE(count == 1);
        if (outside && !on_boundary) REQUIRE(count == 0);
        if (on_bottom_right) REQUIRE(count == 0);
        if (on_boundary && !on_vertex && !on_bottom_right) REQUIRE(count == 1);
      }
  }
}

TEST_CASE("large triangles: the multiply-shift division at its bound and the general path", "[prior]") {
  // (0,0) (s-1,1) (3,s-2): Den = (s-1)(s-2) - 3, not a power of two, so the
  // quotients' fractional parts come arbitrarily close to 1. s = 2048:
  // 2 Den = 8376318 <= 2^23, the multiply-shift path near its bound;
  // s = 2200: 2 Den > 2^23, the general quotient/remainder path. d up to 255
  // with DISP_NUM 256 gives the largest numerators N (< 256 * 2 Den).
  for (const int s : {2048, 2200}) {
    const std::vector<SupportPoint> pts{{0, 0, 255}, {s - 1, 1, 100}, {3, s - 2, 3}, {s + 1, s, 200}};
    const std::vector<Triangle> tris{{0, 1, 2}, {1, 3, 2}};
    REQUIRE(fit_plane(pts[0], pts[1], pts[2]).den == static_cast<std::int64_t>(s - 1) * (s - 2) - 3);
    HostParams wide;  // the slopes are not what is being tested
    wide.slope_min_num = -1;
    wide.slope_min_den = 1;
    wide.slope_max_num = 1;
    wide.slope_max_den = 1;
    FrameBuffer fb = blank_frame(s + 2, s + 1);
    const PriorStats st = rasterize_prior(fb, pts, tris, 256, wide);
    REQUIRE(st.valid_planes == 2);
    const Plane pl[2] = {fit_plane(pts[0], pts[1], pts[2]), fit_plane(pts[1], pts[3], pts[2])};
    long long mismatches = 0, covered = 0;
    for (int y = 0; y < fb.height; ++y)
      for (int x = 0; x < fb.width; ++x) {
        int want = kNone;
        for (int t = 0; t < 2; ++t)
          if (triangle_covers(pts[tris[t][0]], pts[tris[t][1]], pts[tris[t][2]], x, y))
            want = plane_prior(pl[t], x, y, 256);
        covered += want != kNone;
        mismatches += fb.prior(x, y) != want;
      }
    CHECK(mismatches == 0);
    CHECK(st.pixels == covered);
  }
}

TEST_CASE("dense raster sets (the span kernel's case): prior = formula at every pixel", "[prior]") {
  // Many small triangles with every vertex d in range (the multiply-shift
  // path), lattices with horizontal edges among them, vertices beyond the
  // right and bottom borders (clipping).
  for (unsigned seed = 0; seed < 12; ++seed) {
    std::mt19937 rng(100 + seed);
    const int w = 60 + static_cast<int>(rng() % 200), h = 30 + static_cast<int>(rng() % 90);
    const int disp = 16 + static_cast<int>(rng() % 241), step = 1 + static_cast<int>(seed % 4);
    std::vector<SupportPoint> pts;
    for (int y = -2; y < h + 2; y += step)
      for (int x = -2; x < w + 2; x += step)
        if (x >= 0 && y >= 0 && rng() % 3 == 0) pts.push_back({x, y, static_cast<int>(rng() % disp)});
    const auto tris = delaunay_triangulate(pts);
    const HostParams hp;
    FrameBuffer fb = blank_frame(w, h, 0x0000BEEFu);
    const PriorStats st = rasterize_prior(fb, pts, tris, disp, hp);
    long long covered = 0;
    const std::vector<int> want = expected_prior(pts, tris, w, h, disp, hp, covered);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        REQUIRE(fb.prior(x, y) == want[static_cast<std::size_t>(y) * w + x]);
        REQUIRE((fb.words[fb.idx(x, y)] & 0xFFFFu) == 0xBEEFu);
      }
    CHECK(st.pixels == covered);
  }
}

TEST_CASE("rasterize_prior in bands of rows on 2..5 threads equals one thread", "[prior]") {
  std::mt19937 rng(31);
  for (int iter = 0; iter < 8; ++iter) {
    const int w = 50 + static_cast<int>(rng() % 300), h = 20 + static_cast<int>(rng() % 200);
    std::vector<SupportPoint> pts;
    const int n = 3 + static_cast<int>(rng() % 2000);
    for (int i = 0; i < n; ++i)  // some beyond the frame (clipping), some d out of range (clamped path)
      pts.push_back({static_cast<int>(rng() % (w + 10)), static_cast<int>(rng() % (h + 10)), static_cast<int>(rng() % 80)});
    const auto tris = delaunay_triangulate(pts);
    const HostParams hp;
    FrameBuffer one = blank_frame(w, h);
    for (auto& word : one.words) word = rng();
    const FrameBuffer start = one;
    const PriorStats s1 = rasterize_prior(one, pts, tris, 64, hp, 1);
    for (int threads = 2; threads <= 5; ++threads) {
      FrameBuffer many = start;
      const PriorStats sn = rasterize_prior(many, pts, tris, 64, hp, threads);
      REQUIRE(many.words == one.words);
      CHECK(sn.pixels == s1.pixels);
      CHECK(sn.valid_planes == s1.valid_planes);
      CHECK(sn.triangles == s1.triangles);
    }
  }
}

TEST_CASE("PriorInit::kAlreadyClear on a cleared frame equals kClearFirst on a dirty one, on 1 and 3 threads", "[prior]") {
  std::mt19937 rng(53);
  for (int iter = 0; iter < 8; ++iter) {
    const int w = 40 + static_cast<int>(rng() % 300), h = 20 + static_cast<int>(rng() % 200);
    std::vector<SupportPoint> pts;
    const int n = 3 + static_cast<int>(rng() % 1500);
    for (int i = 0; i < n; ++i)  // some beyond the frame, some d out of range, steep planes among them
      pts.push_back({static_cast<int>(rng() % (w + 10)), static_cast<int>(rng() % (h + 10)), static_cast<int>(rng() % 80)});
    const auto tris = delaunay_triangulate(pts);
    const HostParams hp;
    FrameBuffer dirty = blank_frame(w, h);
    for (auto& word : dirty.words) word = rng();
    FrameBuffer clean = dirty;
    clean.clear_prior();
    for (const int threads : {1, 3}) {
      FrameBuffer a = dirty, b = clean;
      const PriorStats sa = rasterize_prior(a, pts, tris, 64, hp, threads, PriorInit::kClearFirst);
      const PriorStats sb = rasterize_prior(b, pts, tris, 64, hp, threads, PriorInit::kAlreadyClear);
      REQUIRE(a.words == b.words);  // pixel bytes kept, prior bytes the same (NONE outside every valid plane)
      CHECK(sa.pixels == sb.pixels);
      CHECK(sa.valid_planes == sb.valid_planes);
    }
    // kAlreadyClear trusts its caller: on a dirty frame it writes exactly
    // the pixels of valid planes and leaves every other word as it was.
    FrameBuffer stale = dirty;
    rasterize_prior(stale, pts, tris, 64, hp, 1, PriorInit::kAlreadyClear);
    FrameBuffer fresh = dirty;
    rasterize_prior(fresh, pts, tris, 64, hp, 1, PriorInit::kClearFirst);
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < fresh.words.size(); ++i)
      mismatches += stale.words[i] != ((fresh.words[i] >> 16) == 0 ? dirty.words[i] : fresh.words[i]);
    CHECK(mismatches == 0);
  }
}

TEST_CASE("triangle soups: slivers, degenerate, edge-sharing and large triangles equal the per-pixel rule", "[prior]") {
  // Not Delaunay output: single triangles, quads split along a diagonal and
  // fans around a vertex, in either vertex order, each rasterized alone and
  // compared word by word with triangle_covers + plane_prior. Shapes: one-row
  // slivers (the SPEC rule's lattice), collinear (no plane), horizontal and
  // vertical edges, vertices on and beyond the frame's border, Den just below
  // and above the reciprocal table's end (1024), vertex d out of 0..DISP_NUM-1
  // (the clamped path).
  std::mt19937 rng(77);
  const int w = 72, h = 48;
  const auto coord = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1)); };
  long long sharing_checked = 0, wrong_owners = 0;
  for (int iter = 0; iter < 3000; ++iter) {
    const int kind = iter % 6;
    const int disp = (iter % 7 == 0) ? 40 : 128;
    const auto dval = [&] { return iter % 11 == 0 ? coord(0, 60) : coord(20, 30); };
    std::vector<SupportPoint> pts;
    std::vector<Triangle> tris;
    if (kind == 0) {  // a sliver one row high
      const int y = coord(-1, h), x = coord(-4, w);
      pts = {{x, y, dval()}, {x + coord(1, 16), y, dval()}, {x + coord(-8, 20), y + (rng() % 2 ? 1 : -1), dval()}};
      tris = {{0, 1, 2}};
    } else if (kind == 1) {  // collinear or nearly so
      const int x = coord(0, w - 1), y = coord(0, h - 1), dx = coord(-9, 9), dy = coord(-5, 5), k = coord(1, 4);
      pts = {{x, y, dval()}, {x + dx, y + dy, dval()}, {x + k * dx + static_cast<int>(rng() % 2), y + k * dy, dval()}};
      tris = {{0, 1, 2}};
    } else if (kind == 2) {  // a quad split along a diagonal: the shared edge's pixels once
      const int x = coord(-3, w - 10), y = coord(-3, h - 8);
      pts = {{x, y, dval()}, {x + coord(2, 30), y + coord(-2, 2), dval()}, {x + coord(2, 30), y + coord(3, 20), dval()},
             {x + coord(-2, 2), y + coord(3, 20), dval()}};
      tris = {{0, 1, 2}, {0, 2, 3}};
    } else if (kind == 3) {  // a fan of 6 around a centre
      const int cx = coord(8, w - 9), cy = coord(8, h - 9);
      pts.push_back({cx, cy, dval()});
      const int ring[6][2] = {{-7, -6}, {1, -8}, {8, -2}, {6, 7}, {-2, 8}, {-8, 1}};
      for (const auto& r : ring) pts.push_back({cx + r[0] + coord(-1, 1), cy + r[1] + coord(-1, 1), dval()});
      for (int k = 0; k < 6; ++k) tris.push_back({0, 1 + k, 1 + (k + 1) % 6});
    } else if (kind == 4) {  // Den around 1024 (the table's end) and larger
      const int bx = coord(30, 50), by = 2048 / bx + coord(-2, 2);
      const int x = coord(0, w - bx - 1), y = coord(0, 3);
      pts = {{x, y, dval()}, {x + bx, y + coord(0, 1), dval()}, {x + coord(0, 3), y + by, dval()}};
      tris = {{0, 1, 2}};
    } else {  // anything small
      for (int k = 0; k < 3; ++k) pts.push_back({coord(-2, w + 1), coord(-2, h + 1), dval()});
      tris = {{0, 1, 2}};
    }
    // The quad's two halves and the fan's triangles must not overlap (the
    // diagonal separates 1 from 3; every fan triangle turns the same way).
    if (kind == 2 && !(orient2d(pts[0], pts[2], pts[1]) < 0 && orient2d(pts[0], pts[2], pts[3]) > 0)) continue;
    if (kind == 3 && std::any_of(tris.begin(), tris.end(), [&](const Triangle& t) {
          return orient2d(pts[t[0]], pts[t[1]], pts[t[2]]) <= 0;
        }))
      continue;
    if (rng() % 2)  // the other vertex order
      for (auto& t : tris) std::swap(t[1], t[2]);
    HostParams hp;
    if (iter % 3 == 0) {  // wide slopes: more triangles rasterized
      hp.slope_min_num = -1;
      hp.slope_min_den = 1;
      hp.slope_max_num = 1;
      hp.slope_max_den = 1;
    }
    FrameBuffer fb = blank_frame(w, h, 0x0155ABCDu);  // an old prior everywhere
    const PriorStats st = rasterize_prior(fb, pts, tris, disp, hp);
    long long covered = 0, shared = 0, wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int owners = 0, want = kNone;
        for (const auto& t : tris) {
          const SupportPoint &a = pts[t[0]], &b = pts[t[1]], &c = pts[t[2]];
          if (!triangle_covers(a, b, c, x, y)) continue;
          ++owners;
          const Plane pl = fit_plane(a, b, c);
          if (plane_slope_ok(pl, hp)) want = plane_prior(pl, x, y, disp);
        }
        shared += owners > 1;
        covered += want != kNone;
        wrong += fb.prior(x, y) != want || (fb.words[fb.idx(x, y)] & 0xFFFFu) != 0xABCDu;
      }
    INFO("iter " << iter << " kind " << kind);
    REQUIRE(shared == 0);
    REQUIRE(wrong == 0);
    CHECK(st.pixels == covered);
    if (kind == 2) {
      // Strictly inside the quad, and on its diagonal away from the corners:
      // covered exactly once (convex quads only: both diagonals split it).
      const SupportPoint &p0 = pts[0], &p1 = pts[1], &p2 = pts[2], &p3 = pts[3];
      const bool convex = orient2d(p0, p1, p2) > 0 && orient2d(p1, p2, p3) > 0 && orient2d(p2, p3, p0) > 0 &&
                          orient2d(p3, p0, p1) > 0;
      if (!convex) continue;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
          const SupportPoint q{x, y, 0};
          const bool inside = orient2d(p0, p1, q) > 0 && orient2d(p1, p2, q) > 0 && orient2d(p2, p3, q) > 0 &&
                              orient2d(p3, p0, q) > 0;
          if (!inside) continue;
          int owners = 0;
          for (const auto& t : tris) owners += triangle_covers(pts[t[0]], pts[t[1]], pts[t[2]], x, y);
          wrong_owners += owners != 1;
          ++sharing_checked;
        }
    }
  }
  CHECK(wrong_owners == 0);
  CHECK(sharing_checked > 10000);
}

TEST_CASE("rasterize_prior reuses its scratch: a smaller frame after a larger one equals the per-pixel rule", "[prior]") {
  // The counting sort keeps each triangle's top row in thread-local scratch
  // sized by the largest call so far; a later call with fewer triangles and
  // fewer rows must not read the earlier call's entries.
  std::mt19937 rng(5);
  const HostParams hp;
  for (const auto& [w, h, n] : {std::array<int, 3>{300, 200, 3000}, {40, 25, 30}, {120, 60, 400}, {17, 9, 6}}) {
    std::vector<SupportPoint> pts;
    for (int i = 0; i < n; ++i)
      pts.push_back({static_cast<int>(rng() % (w + 4)), static_cast<int>(rng() % (h + 4)), static_cast<int>(rng() % 40)});
    add_corners(pts, w, h);
    const auto tris = delaunay_triangulate(pts);
    FrameBuffer fb = blank_frame(w, h, 0x01FF1234u);
    const PriorStats st = rasterize_prior(fb, pts, tris, 48, hp);
    long long covered = 0, wrong = 0;
    const std::vector<int> want = expected_prior(pts, tris, w, h, 48, hp, covered);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        wrong += fb.prior(x, y) != want[static_cast<std::size_t>(y) * w + x] ||
                 (fb.words[fb.idx(x, y)] & 0xFFFFu) != 0x1234u;
    INFO(w << "x" << h << ", " << n << " points");
    CHECK(wrong == 0);
    CHECK(st.pixels == covered);
    CHECK(covered > 0);
  }
}
