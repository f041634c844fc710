// H1 grid vectors (SPEC §7): clamped bits, cell indexing, beat layout,
// optional 3x3 diffusion.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <random>
#include <stdexcept>
#include <vector>

#include "elas/grid.hpp"

using namespace elas;

namespace {

int count_bits(const GridMasks& g) {
  int n = 0;
  for (std::uint64_t w : g.beats()) n += __builtin_popcountll(w);
  return n;
}

}  // namespace

TEST_CASE("grid bits d-1, d, d+1 clamped to 0..DISP_NUM-1", "[grid]") {
  SECTION("d = 0") {
    const GridMasks g = build_grid({{3, 3, 0}}, 20, 20, 20, 128, 128, false);
    CHECK(g.beats() == std::vector<std::uint64_t>{0x3u, 0u});
  }
  SECTION("d = DISP_NUM - 1 = D - 1") {
    const GridMasks g = build_grid({{3, 3, 127}}, 20, 20, 20, 128, 128, false);
    CHECK(g.beats() == std::vector<std::uint64_t>{0u, 0xC000000000000000ull});
  }
  SECTION("DISP_NUM = 64 < D = 128: bit 64 is never set") {
    const GridMasks g = build_grid({{3, 3, 63}}, 20, 20, 20, 64, 128, false);
    CHECK(g.beats() == std::vector<std::uint64_t>{0xC000000000000000ull, 0u});
  }
  SECTION("DISP_NUM = 100: d = 99 sets 98, 99 only") {
    const GridMasks g = build_grid({{3, 3, 99}}, 20, 20, 20, 100, 128, false);
    CHECK(g.beats() == std::vector<std::uint64_t>{0u, std::uint64_t{3} << 34});
  }
  SECTION("across a beat boundary") {
    const GridMasks g = build_grid({{3, 3, 64}}, 20, 20, 20, 128, 128, false);
    CHECK(g.beats() == std::vector<std::uint64_t>{0x8000000000000000ull, 0x3u});
  }
}

TEST_CASE("grid words per cell = ceil(D / 64)", "[grid]") {
  const int d_of[6] = {16, 64, 65, 128, 129, 256};
  const int words_of[6] = {1, 1, 2, 2, 3, 4};
  for (int i = 0; i < 6; ++i) {
    const GridMasks g(45, 30, 20, d_of[i]);
    CHECK(g.words_per_cell() == words_of[i]);
    CHECK(g.beats().size() == static_cast<std::size_t>(3 * 2 * words_of[i]));
  }
}

TEST_CASE("grid cells: (x / G, y / G), partial cells at the right and bottom", "[grid]") {
  // 45 x 30 with G = 20: GW = 3 (last cell 5 wide), GH = 2 (last cell 10 high)
  const GridMasks g = build_grid({{44, 29, 10}, {19, 19, 20}, {20, 20, 30}, {40, 0, 40}}, 45, 30, 20, 128, 128, false);
  REQUIRE(g.cols() == 3);
  REQUIRE(g.rows() == 2);
  REQUIRE(g.words_per_cell() == 2);
  // beat index (gy * GW + gx) * 2 + b; bit i of beat b = disparity 64 b + i
  std::vector<std::uint64_t> expect(12, 0);
  expect[(1 * 3 + 2) * 2 + 0] |= std::uint64_t{7} << 9;   // (44,29) -> cell (2,1), d 9..11
  expect[(0 * 3 + 0) * 2 + 0] |= std::uint64_t{7} << 19;  // (19,19) -> cell (0,0)
  expect[(1 * 3 + 1) * 2 + 0] |= std::uint64_t{7} << 29;  // (20,20) -> cell (1,1)
  expect[(0 * 3 + 2) * 2 + 0] |= std::uint64_t{7} << 39;  // (40,0)  -> cell (2,0)
  CHECK(g.beats() == expect);
  CHECK(g.cell_of_pixel(44, 29) == g.cell(2, 1));
  CHECK(g.cell_of_pixel(20, 19) == g.cell(1, 0));
  CHECK(g.test(2, 1, 10));
  CHECK_FALSE(g.test(2, 1, 12));
}

TEST_CASE("grid beat layout for D = 256: disparity 64 b + i", "[grid]") {
  const GridMasks g = build_grid({{0, 0, 100}, {0, 0, 200}}, 8, 8, 4, 256, 256, false);
  REQUIRE(g.words_per_cell() == 4);
  REQUIRE(g.beats().size() == 16u);
  // cell (0,0): 99..101 -> beat 1 bits 35..37; 199..201 -> beat 3 bits 7..9
  CHECK(g.beats()[0] == 0u);
  CHECK(g.beats()[1] == std::uint64_t{7} << 35);
  CHECK(g.beats()[2] == 0u);
  CHECK(g.beats()[3] == std::uint64_t{7} << 7);
  for (std::size_t i = 4; i < 16; ++i) CHECK(g.beats()[i] == 0u);
}

TEST_CASE("grid diffusion: 3x3 OR over existing cells, no wrap, one step", "[grid]") {
  // 4 x 3 cells of G = 4 (16 x 12 pixels), D = 64
  SECTION("off: only the point's own cell") {
    const GridMasks g = build_grid({{0, 0, 10}}, 16, 12, 4, 64, 64, false);
    CHECK(count_bits(g) == 3);
  }
  SECTION("corner cell") {
    const GridMasks g = build_grid({{0, 0, 10}}, 16, 12, 4, 64, 64, true);
    for (int gy = 0; gy < 3; ++gy)
      for (int gx = 0; gx < 4; ++gx) {
        const bool near = gx <= 1 && gy <= 1;
        INFO("cell " << gx << "," << gy);
        CHECK(g.cell(gx, gy)[0] == (near ? std::uint64_t{7} << 9 : 0u));
      }
  }
  SECTION("right edge cell does not wrap into the next cell row") {
    // cell (3,0) is next to (0,1) in raster order
    const GridMasks g = build_grid({{15, 0, 5}}, 16, 12, 4, 64, 64, true);
    const std::uint64_t m = std::uint64_t{7} << 4;
    CHECK(g.cell(2, 0)[0] == m);
    CHECK(g.cell(3, 0)[0] == m);
    CHECK(g.cell(2, 1)[0] == m);
    CHECK(g.cell(3, 1)[0] == m);
    CHECK(count_bits(g) == 4 * 3);
    CHECK(g.cell(0, 1)[0] == 0u);
  }
  SECTION("interior cell, masks OR together") {
    const GridMasks g = build_grid({{5, 5, 20}, {13, 9, 40}}, 16, 12, 4, 64, 64, true);
    // (5,5) -> cell (1,1): spreads to gx 0..2, gy 0..2; (13,9) -> cell (3,2): gx 2..3, gy 1..2
    const std::uint64_t a = std::uint64_t{7} << 19, b = std::uint64_t{7} << 39;
    for (int gy = 0; gy < 3; ++gy)
      for (int gx = 0; gx < 4; ++gx) {
        const std::uint64_t expect = (gx <= 2 ? a : 0) | (gx >= 2 && gy >= 1 ? b : 0);
        INFO("cell " << gx << "," << gy);
        CHECK(g.cell(gx, gy)[0] == expect);
      }
  }
  SECTION("diffuse() of a grid equals the diffusion option") {
    const std::vector<SupportPoint> pts{{1, 1, 3}, {9, 10, 30}, {15, 11, 63}};
    CHECK(diffuse(build_grid(pts, 16, 12, 4, 64, 64, false)) == build_grid(pts, 16, 12, 4, 64, 64, true));
  }
}

TEST_CASE("build_grid equals a literal reading of SPEC §7 on random sets, any order", "[grid]") {
  std::mt19937 rng(12);
  for (int iter = 0; iter < 40; ++iter) {
    const int num_disp = std::uniform_int_distribution<int>(16, 256)(rng);
    const int disp_num = std::uniform_int_distribution<int>(16, num_disp)(rng);
    const int w = std::uniform_int_distribution<int>(9, 300)(rng), h = std::uniform_int_distribution<int>(9, 200)(rng);
    const int gs = std::uniform_int_distribution<int>(4, 64)(rng);
    std::vector<SupportPoint> pts;
    const int n = std::uniform_int_distribution<int>(0, 3000)(rng);
    for (int i = 0; i < n; ++i)
      pts.push_back({std::uniform_int_distribution<int>(0, w - 1)(rng), std::uniform_int_distribution<int>(0, h - 1)(rng),
                     std::uniform_int_distribution<int>(0, std::min(255, disp_num + 1))(rng)});
    if (iter % 2) std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    GridMasks ref(w, h, gs, num_disp);
    for (const auto& p : pts)
      for (int d = p.d - 1; d <= p.d + 1; ++d)
        if (d >= 0 && d <= disp_num - 1) ref.set(p.x / gs, p.y / gs, d);
    CHECK(build_grid(pts, w, h, gs, disp_num, num_disp, false) == ref);
  }
}

TEST_CASE("build_grid rejects a point outside the frame or d outside 0..255", "[grid]") {
  CHECK_THROWS_AS(build_grid({{20, 3, 5}}, 20, 20, 4, 64, 64, false), std::invalid_argument);
  CHECK_THROWS_AS(build_grid({{3, -1, 5}}, 20, 20, 4, 64, 64, false), std::invalid_argument);
  CHECK_THROWS_AS(build_grid({{3, 3, 256}}, 20, 20, 4, 64, 256, false), std::invalid_argument);
}

TEST_CASE("build_grid with runs of points in one cell, after grid_reserve and after a larger frame", "[grid]") {
  // H1 spreads the points of a row over several copies of the grid and ORs
  // them at the end: every point of a long run in one cell must still set
  // its bits, and a smaller frame after a larger one must not see the
  // larger frame's bits.
  std::mt19937 rng(31);
  const auto literal = [](const std::vector<SupportPoint>& pts, int w, int h, int gs, int disp_num, int num_disp) {
    GridMasks ref(w, h, gs, num_disp);
    for (const auto& p : pts)
      for (int d = p.d - 1; d <= p.d + 1; ++d)
        if (d >= 0 && d <= disp_num - 1) ref.set(p.x / gs, p.y / gs, d);
    return ref;
  };
  grid_reserve(0, 0, 1, 16);
  grid_reserve(2000, 1000, 4, 256);
  CHECK_THROWS_AS(grid_reserve(100, 100, 0, 64), std::invalid_argument);
  for (const auto& [w, h, gs, num_disp] :
       {std::array<int, 4>{1242, 375, 20, 128}, {40, 30, 8, 64}, {300, 200, 4, 256}, {17, 9, 20, 16}}) {
    std::vector<SupportPoint> pts;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (rng() % 3 == 0) pts.push_back({x, y, static_cast<int>(rng() % static_cast<unsigned>(num_disp))});
    INFO(w << "x" << h << " G " << gs << " D " << num_disp << ", " << pts.size() << " points");
    CHECK(build_grid(pts, w, h, gs, num_disp, num_disp, false) == literal(pts, w, h, gs, num_disp, num_disp));
    // One point per cell and row only (no run), and a single point.
    std::vector<SupportPoint> sparse;
    for (const auto& p : pts)
      if (p.x % gs == 0) sparse.push_back(p);
    CHECK(build_grid(sparse, w, h, gs, num_disp, num_disp, false) == literal(sparse, w, h, gs, num_disp, num_disp));
    const std::vector<SupportPoint> one{{w - 1, h - 1, num_disp / 2}};
    CHECK(build_grid(one, w, h, gs, num_disp, num_disp, false) == literal(one, w, h, gs, num_disp, num_disp));
  }
}
