// F5 dense matching (SPEC §9): candidate set with and without prior, PEN /
// PEN_OUT, ties, invalid pixels, the one-pass left-right check, DISP16.
#include <catch2/catch.hpp>

#include <vector>

#include "elas/dense.hpp"
#include "test_helpers.hpp"

using namespace elas;
using elas_test::set_bits;

namespace {

constexpr int kY = 2;  // the one interior row of a 5-row frame with Wd = 5

// Crafted census images (Wd = 5, rd = 2) over a w x 5 frame, prior NONE,
// empty grid masks. Left descriptors default to all ones, right ones to 0.
struct Frame {
  CensusImage cl, cr;
  FrameBuffer fb;
  GridMasks grid;
  Frame(int w, int g, int num_disp = 64)
      : cl(w, 5, 5), cr(w, 5, 5), fb(make_frame_buffer(ImageU8(w, 5), ImageU8(w, 5))), grid(w, 5, g, num_disp) {
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < w; ++x) set_bits(cl, x, y, 0, 24);
  }
  // Left pixel x0 gets the zero descriptor; right pixel x0 - d has cost[d]
  // one-bits, so C(x0, d) = cost[d].
  void costs(int x0, const std::vector<int>& cost) {
    set_bits(cl, x0, kY, 0, 0);
    for (int d = 0; d < static_cast<int>(cost.size()); ++d) set_bits(cr, x0 - d, kY, 0, cost[d]);
  }
  DenseResult run(const DenseParams& p) const { return dense_match(cl, cr, fb, grid, p); }
};

// SPEC §9 alone: sub-pixel refinement and the median off.
DenseParams params(bool lr, int grid_size = 20) {
  DenseParams p;
  p.disp_num = 64;
  p.grid_size = grid_size;
  p.lr_en = lr;
  p.subpixel_en = false;
  p.median = 0;
  return p;
}

}  // namespace

TEST_CASE("dense: candidates from the grid mask only (no prior)", "[dense]") {
  Frame f(40, 20);
  std::vector<int> c(30, 20);
  c[3] = 5;
  c[7] = 2;
  c[5] = 0;  // cheapest, but not a candidate
  f.costs(30, c);
  f.grid.set(1, 0, 3);
  f.grid.set(1, 0, 7);
  const DenseResult r = f.run(params(false));
  CHECK(r.left_raw.at(30, kY) == 7);  // E = C + PEN_OUT: 21 vs 18
  CHECK(r.disp[kY * 40 + 30] == 7 * 16);
  // the mask of cell 0 is empty: no candidate, no output
  CHECK(r.left_raw.at(10, kY) == kNone);
  CHECK(r.disp[kY * 40 + 10] == kDispInvalid);
}

TEST_CASE("dense: prior band |d - mu| <= PLANE_RADIUS with PEN[|d - mu|]", "[dense]") {
  Frame f(40, 20);
  std::vector<int> c(30, 20);
  SECTION("band only") {
    c[5] = 0;
    c[4] = 0;
    c[7] = 0;
    f.costs(30, c);
    f.fb.set_prior(30, kY, 5);
    DenseParams p = params(false);
    p.plane_radius = 1;
    CHECK(f.run(p).left_raw.at(30, kY) == 5);  // E(4) = 5, E(5) = 0, d = 7 outside the band
    p.pen[0] = 6;
    CHECK(f.run(p).left_raw.at(30, kY) == 4);  // E(4) = 0 + PEN[1] = 5 < E(5) = 6
  }
  // mu(30) = 10 with C(9) = 1, C(10) = 6, C(11) = 0 around it
  c[9] = 1;
  c[10] = 6;
  c[11] = 0;
  SECTION("penalty index and ties") {
    f.costs(30, c);
    f.fb.set_prior(30, kY, 10);
    const DenseParams p = params(false);  // PEN = {0, 5, 9, 13, 15, ...}, radius 4
    // E(9) = 1 + 5, E(10) = 6 + 0, E(11) = 0 + 5, E(6..8, 12..14) >= 20
    CHECK(f.run(p).left_raw.at(30, kY) == 11);
    c[11] = 2;  // E(11) = 7: E(9) = E(10) = 6, ties go to the smaller d
    f.costs(30, c);
    CHECK(f.run(p).left_raw.at(30, kY) == 9);
  }
  SECTION("union with the mask, PEN_OUT outside the band") {
    c[20] = 0;
    f.costs(30, c);
    f.fb.set_prior(30, kY, 10);
    f.grid.set(1, 0, 20);
    f.grid.set(1, 0, 11);  // in the band as well: still PEN[1], not PEN_OUT
    DenseParams p = params(false);
    CHECK(f.run(p).left_raw.at(30, kY) == 11);  // E(11) = 5 < E(20) = 16
    p.pen_out = 5;
    CHECK(f.run(p).left_raw.at(30, kY) == 11);  // tie 5 = 5: smaller d
    p.pen_out = 4;
    CHECK(f.run(p).left_raw.at(30, kY) == 20);
    p.plane_radius = 0;  // band {10}: E(10) = 6, E(11) = 0 + PEN_OUT (mask) = 4, E(20) = 4
    CHECK(f.run(p).left_raw.at(30, kY) == 11);
  }
}

TEST_CASE("dense: dmax(x) = min(DISP_NUM - 1, x - rd)", "[dense]") {
  SECTION("left border") {
    Frame f(40, 20);
    // x0 = 5: dmax = 3. Right pixels 1 and 0 (d = 4, 5) cost 0 but are not searched.
    f.costs(5, {10, 10, 10, 10, 0, 0});
    f.fb.set_prior(5, kY, 5);  // band 1..9 -> candidates 1..3; d = 0 is outside the band
    const DenseResult r = f.run(params(false));
    CHECK(r.left_raw.at(5, kY) == 3);  // E(3) = 10 + PEN[2] = 19
  }
  SECTION("band reaching dmax from above") {
    Frame f(40, 20);
    f.costs(10, std::vector<int>(9, 3));
    f.fb.set_prior(10, kY, 12);  // band 8..16, dmax = 8
    CHECK(f.run(params(false)).left_raw.at(10, kY) == 8);
    f.fb.set_prior(10, kY, 13);  // band 9..17: empty
    CHECK(f.run(params(false)).left_raw.at(10, kY) == kNone);
  }
  SECTION("DISP_NUM < D ignores higher mask bits") {
    Frame f(40, 20);
    std::vector<int> c(21, 20);
    c[3] = 10;
    c[20] = 0;
    f.costs(30, c);
    f.grid.set(1, 0, 3);
    f.grid.set(1, 0, 20);
    DenseParams p = params(false);
    p.disp_num = 16;
    CHECK(f.run(p).left_raw.at(30, kY) == 3);
    p.disp_num = 32;
    CHECK(f.run(p).left_raw.at(30, kY) == 20);
  }
}

TEST_CASE("dense: empty candidate set and non-interior pixels are invalid", "[dense]") {
  Frame f(24, 4);
  SECTION("nothing in range") {
    for (int gx = 0; gx < f.grid.cols(); ++gx) f.grid.set(gx, 0, 50);  // above every dmax (<= 21)
    for (int x = 0; x < 24; ++x) f.fb.set_prior(x, kY, 60);
    const DenseResult r = f.run(params(true, 4));
    for (int x = 0; x < 24; ++x) {
      CHECK(r.left_raw.at(x, kY) == kNone);
      CHECK(r.disp[kY * 24 + x] == kDispInvalid);
    }
  }
  SECTION("full mask and prior everywhere") {
    for (auto& w : f.grid.beats()) w = ~std::uint64_t{0};
    SparseMap prior(24, 5, 0);
    set_prior(f.fb, prior);
    const DenseResult r = f.run(params(false, 4));
    REQUIRE(r.disp.size() == 24u * 5u);
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 24; ++x) {
        const bool interior = x >= 2 && x < 22 && y == kY;
        INFO(x << "," << y);
        CHECK((r.left_raw.at(x, y) != kNone) == interior);
        CHECK((r.disp[y * 24 + x] != kDispInvalid) == interior);
      }
  }
}

TEST_CASE("dense: DISP16 words", "[dense]") {
  CHECK(disp16(0) == 0);
  CHECK(disp16(1) == 16);
  CHECK(disp16(255) == 4080);
  CHECK(disp16(-1) == 0xFFFF);
  CHECK(disp16(kNone) == kDispInvalid);
}

// Left-right check on a crafted row (W = 20, G = 4, PEN = PEN_OUT = 0, so E = C):
//   cell 2 (x 8..11) has mask bit 4; prior radius 0: mu(10) = 2, mu(11) = 3.
//   Candidates: x8 {4}, x9 {4}, x10 {2, 4}, x11 {3, 4}; no other pixel has any.
//   Right descriptors 0 except R7; left: L8 = L9 = 10 ones, L10 = 5 ones.
namespace {

struct LrRow {
  Frame f{20, 4};
  DenseParams p = params(true, 4);
  LrRow(int l11_bits, int r7_bits) {
    f.grid.set(2, 0, 4);
    f.fb.set_prior(10, kY, 2);
    f.fb.set_prior(11, kY, 3);
    for (int x = 0; x < 20; ++x) set_bits(f.cr, x, kY, 0, 0);
    set_bits(f.cr, 7, kY, 0, r7_bits);
    set_bits(f.cl, 8, kY, 0, 10);
    set_bits(f.cl, 9, kY, 0, 10);
    set_bits(f.cl, 10, kY, 0, 5);
    set_bits(f.cl, 11, kY, 0, l11_bits);
    p.plane_radius = 0;
    p.pen.fill(0);
    p.pen_out = 0;
  }
  std::vector<std::uint16_t> out() const {
    const DenseResult r = f.run(p);
    return {r.disp.begin() + kY * 20 + 8, r.disp.begin() + kY * 20 + 12};
  }
};

}  // namespace

TEST_CASE("LR check: dR takes every candidate, not only the left winners", "[dense][lr]") {
  // L11 = 2 ones, R7 = the same 2 ones:
  //   C(8,4) = C(9,4) = 10; C(10,2) = C(10,4) = 5 -> dL(10) = 2 (tie);
  //   C(11,3) = 2, C(11,4) = 0 -> dL(11) = 4.
  //   dR(4) = dR(5) = dR(6) = dR(7) = 4; dR(8) = argmin{E(10,2) = 5, E(11,3) = 2} = 3,
  //   although d = 3 is not pixel 11's winner.
  LrRow row(2, 2);
  const DenseResult r = row.f.run(row.p);
  for (int x = 0; x < 20; ++x) {
    const int expect = x == 8 || x == 9 || x == 11 ? 4 : x == 10 ? 2 : kNone;
    CHECK(r.left_raw.at(x, kY) == expect);
  }
  const std::uint16_t inv = kDispInvalid;
  CHECK(row.out() == std::vector<std::uint16_t>{64, 64, inv, 64});  // |dR(8) - 2| = 1 > 0
  for (int x = 0; x < 20; ++x)
    if (x < 8 || x > 11) CHECK(r.disp[kY * 20 + x] == inv);
  row.p.lr_thresh = 1;
  CHECK(row.out() == std::vector<std::uint16_t>{64, 64, 32, 64});
  row.p.lr_thresh = 0;
  row.p.lr_en = false;
  CHECK(row.out() == std::vector<std::uint16_t>{64, 64, 32, 64});
}

TEST_CASE("LR check: ties in dR go to the smallest d", "[dense][lr]") {
  // L11 = 5 ones, R7 = 0: C(11,3) = C(11,4) = 5 -> dL(11) = 3, xr = 8.
  // dR(8) = argmin{E(10,2) = 5, E(11,3) = 5} = 2: pixel 10 passes, 11 fails.
  LrRow row(5, 0);
  const std::uint16_t inv = kDispInvalid;
  CHECK(row.out() == std::vector<std::uint16_t>{64, 64, 32, inv});
  row.p.lr_thresh = 1;
  CHECK(row.out() == std::vector<std::uint16_t>{64, 64, 32, 48});
}

TEST_CASE("dense: size mismatches are rejected", "[dense]") {
  Frame f(24, 4);
  const CensusImage other(23, 5, 5);
  CHECK_THROWS_AS(dense_match(f.cl, other, f.fb, f.grid, params(true, 4)), std::invalid_argument);
  const GridMasks wrong(24, 5, 8, 64);
  CHECK_THROWS_AS(dense_match(f.cl, f.cr, f.fb, wrong, params(true, 4)), std::invalid_argument);
  DenseParams p = params(true, 4);
  p.disp_num = 65;  // masks of D = 64 hold one beat
  CHECK_THROWS_AS(dense_match(f.cl, f.cr, f.fb, f.grid, p), std::invalid_argument);
  // the stage's explicit GRID_SIZE and Wd must be the ones the inputs were built with
  // (G = 12 and G = 20 both give 2 x 1 cells for 24 x 5, but index pixels differently)
  const GridMasks g12(24, 5, 12, 64);
  p = params(true, 12);
  CHECK_NOTHROW(dense_match(f.cl, f.cr, f.fb, g12, p));
  p.grid_size = 20;
  CHECK_THROWS_AS(dense_match(f.cl, f.cr, f.fb, g12, p), std::invalid_argument);
  p = params(true, 4);
  p.window = 7;
  CHECK_THROWS_AS(dense_match(f.cl, f.cr, f.fb, f.grid, p), std::invalid_argument);
}

TEST_CASE("sub-pixel offset: the parabola vertex in sixteenths, rounded half up, clamped", "[dense][subpixel]") {
  CHECK(subpixel_offset(kNoCost, 3, 7) == 0);
  CHECK(subpixel_offset(7, 3, kNoCost) == 0);
  CHECK(subpixel_offset(7, 3, 7) == 0);          // symmetric
  CHECK(subpixel_offset(13, 3, 5) == 5);         // a 10, b 2: 8 * 8 / 12 = 5.33
  CHECK(subpixel_offset(5, 3, 13) == -5);
  CHECK(subpixel_offset(4, 3, 3 + 1) == 0);      // a = b = 1
  CHECK(subpixel_offset(6, 3, 3) == 7);          // b = 0: +8 clamped to +7
  CHECK(subpixel_offset(4, 3, 303) == -8);       // 8 * -299 / 301 = -7.95
  // ties: 8 (a - b) / (a + b) = k + 1/2 rounds up: a 17, b 15 -> 0.5 -> 1;
  // a 15, b 17 -> -0.5 -> 0; not ties: a 9, b 7 -> 1.0; a 3, b 13 -> -5.0.
  CHECK(subpixel_offset(20, 3, 18) == 1);
  CHECK(subpixel_offset(18, 3, 20) == 0);
  CHECK(subpixel_offset(12, 3, 10) == 1);
  CHECK(subpixel_offset(6, 3, 16) == -5);
  // every case: the integer disparity stays (16 d + f + 8) >> 4 = d
  for (int a = 1; a < 300; a += 7)
    for (int b = 0; b < 300; b += 5) {
      const int f = subpixel_offset(10 + a, 10, 10 + b);
      REQUIRE(f >= -8);
      REQUIRE(f <= 7);
      REQUIRE(disp16_integer(static_cast<std::uint16_t>(16 * 20 + f)) == 20);
    }
}

TEST_CASE("dense: sub-pixel refinement needs both neighbours as candidates, SUBPIXEL_EN", "[dense][subpixel]") {
  Frame f(40, 20);
  std::vector<int> c(30, 20);
  c[6] = 12;
  c[7] = 2;
  c[8] = 4;  // a = 10, b = 2: offset 5
  f.costs(30, c);
  DenseParams p = params(false);
  SECTION("mask holds 6..8") {
    for (int d = 6; d <= 8; ++d) f.grid.set(1, 0, d);
    CHECK(f.run(p).disp[kY * 40 + 30] == 7 * 16);  // SUBPIXEL_EN = 0
    p.subpixel_en = true;
    const DenseResult r = f.run(p);
    CHECK(r.disp[kY * 40 + 30] == 7 * 16 + 5);
    CHECK(r.left_raw.at(30, kY) == 7);  // dL stays the integer
  }
  SECTION("one neighbour missing: offset 0") {
    f.grid.set(1, 0, 7);
    f.grid.set(1, 0, 8);
    p.subpixel_en = true;
    CHECK(f.run(p).disp[kY * 40 + 30] == 7 * 16);
  }
  SECTION("d + 1 beyond DISP_NUM - 1: offset 0") {
    for (int d = 6; d <= 8; ++d) f.grid.set(1, 0, d);
    p.subpixel_en = true;
    p.disp_num = 16;
    c.assign(30, 20);
    c[14] = 9;
    c[15] = 1;
    f.costs(30, c);
    for (int d = 14; d <= 15; ++d) f.grid.set(1, 0, d);
    CHECK(f.run(p).disp[kY * 40 + 30] == 15 * 16);
  }
}

TEST_CASE("median: 3x3, invalid and outside pixels count as the lowest value", "[dense][median]") {
  const std::uint16_t n = kDispInvalid;
  // 4 x 3 frame
  const std::vector<std::uint16_t> in = {
      10, 20, 30, n,   //
      40, 50, n,  n,   //
      70, 80, 90, 100  //
  };
  const std::vector<std::uint16_t> out = median_filter(in, 4, 3, 3);
  // (1, 1): {10, 20, 30, 40, 50, n, 70, 80, 90} -> sorted n,10,20,30,40,... -> 40
  CHECK(out[1 * 4 + 1] == 40);
  // (0, 0): 5 outside + {10, 20, 40, 50} -> 5th lowest is the 5th invalid: invalid
  CHECK(out[0] == n);
  // (2, 1): {20, 30, n, 50, n, n, 80, 90, 100} -> n,n,n,20,30,... -> 30
  CHECK(out[1 * 4 + 2] == 30);
  // (3, 2): outside 5 + {n, n, 90, 100} -> invalid
  CHECK(out[2 * 4 + 3] == n);
  // an invalid centre with enough valid neighbours is filled
  CHECK(out[1 * 4 + 2] != n);
  // d = 0 (word 0) is a valid value above invalid
  const std::vector<std::uint16_t> zeros(9, 0);
  CHECK(median_filter(zeros, 3, 3, 3)[4] == 0);
  CHECK_THROWS_AS(median_filter(in, 4, 3, 5), std::invalid_argument);
  CHECK_THROWS_AS(median_filter(in, 3, 3, 3), std::invalid_argument);
}
