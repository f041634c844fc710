// F2 support matching (SPEC §4): ratio test and shift-sum, minimum search,
// M2_EXCL, MIN_CANDIDATES at the left border, DISP_NUM < D, the support
// left-right check.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "elas/support.hpp"
#include "test_helpers.hpp"

using namespace elas;

TEST_CASE("RATIO test for m2 = 0..200 against exact fractions", "[support]") {
  // 256 m1 < RATIO m2  <=>  m1 < m2 * RATIO / 256; the right side is a dyadic
  // rational, exact in a double.
  for (int ratio : {1, 64, 128, 204, 205, 206, 255}) {
    for (int m2 = 0; m2 <= 200; ++m2)
      for (int m1 = 0; m1 <= m2 + 2; ++m1) {
        const bool expect = static_cast<double>(m1) < static_cast<double>(m2) * ratio / 256.0;
        INFO("ratio " << ratio << " m1 " << m1 << " m2 " << m2);
        REQUIRE(support_accept(m1, m2, ratio) == expect);
      }
  }
}

TEST_CASE("RATIO 205 boundary: m1 = 0.8 m2 is accepted", "[support]") {
  for (int m2 = 5; m2 <= 200; m2 += 5) {
    CHECK(support_accept(4 * m2 / 5, m2, 205));     // 256*0.8 m2 = 204.8 m2 < 205 m2
    CHECK_FALSE(support_accept(m2, m2, 205));
  }
  CHECK(support_accept(4, 5, 205));        // 1024 < 1025
  CHECK_FALSE(support_accept(9, 10, 205)); // 2304 >= 2050
  CHECK(support_accept(204, 256, 205));
  CHECK_FALSE(support_accept(205, 256, 205));  // 52480 < 52480 is false
  CHECK_FALSE(support_accept(0, 0, 205));  // m2 = 0: nothing is strictly below 0
  CHECK(support_accept(0, 1, 205));
}

TEST_CASE("shift-sum test (RATIO = 0) for m2 = 0..200", "[support]") {
  for (int m2 = 0; m2 <= 200; ++m2) {
    // floor(m2/2) + floor(m2/4) + floor(m2/8) + floor(m2/32), by division
    const int t = m2 / 2 + m2 / 4 + m2 / 8 + m2 / 32;
    for (int m1 = 0; m1 <= m2 + 2; ++m1) {
      INFO("m1 " << m1 << " m2 " << m2);
      REQUIRE(support_accept(m1, m2, 0) == (m1 < t));
    }
  }
  // hand values: T(10) = 5+2+1+0 = 8, T(32) = 16+8+4+1 = 29, T(200) = 100+50+25+6 = 181
  CHECK(support_accept(7, 10, 0));
  CHECK_FALSE(support_accept(8, 10, 0));
  CHECK(support_accept(28, 32, 0));
  CHECK_FALSE(support_accept(29, 32, 0));
  CHECK(support_accept(180, 200, 0));
  CHECK_FALSE(support_accept(181, 200, 0));
  CHECK_FALSE(support_accept(0, 1, 0));  // T(1) = 0
  CHECK(support_accept(0, 2, 0));        // T(2) = 1
}

TEST_CASE("min_pair: smallest d of the minimum, M2_EXCL band", "[support]") {
  SECTION("ties go to the smallest d") {
    const int c[5] = {5, 3, 7, 3, 9};
    MinPair m = min_pair(c, 5, 0);
    CHECK(m.d1 == 1);
    CHECK(m.m1 == 3);
    CHECK(m.m2 == 3);  // d = 3 competes
    m = min_pair(c, 5, 1);
    CHECK(m.m2 == 3);  // d = 3 is outside 0..2
    m = min_pair(c, 5, 2);
    CHECK(m.m2 == 9);  // 0..3 excluded
  }
  SECTION("M2_EXCL 0/1/2 give three different m2") {
    const int c[6] = {9, 1, 2, 3, 5, 7};
    CHECK(min_pair(c, 6, 0).m2 == 2);
    CHECK(min_pair(c, 6, 1).m2 == 3);
    CHECK(min_pair(c, 6, 2).m2 == 5);
    CHECK(min_pair(c, 6, 2).d1 == 1);
  }
  SECTION("no competitor") {
    const int c2[2] = {1, 2};
    CHECK(min_pair(c2, 2, 1).m2 < 0);
    CHECK(min_pair(c2, 2, 0).m2 == 2);
    const int c3[3] = {0, 4, 4};
    CHECK(min_pair(c3, 3, 2).m2 < 0);
    CHECK(min_pair(c3, 3, 1).m2 == 4);
    CHECK(min_pair(c3, 0, 0).d1 < 0);
  }
}

namespace {

// One left pixel (x0, 4) of a 9-row frame with support window 9: its left
// descriptor is zero and right pixel x0 - d has cost[d] one-bits, so
// C(d) = cost[d]. Every other descriptor is zero.
struct Crafted {
  CensusImage cl, cr;
  int x0;
  Crafted(int width, int x, const std::vector<int>& cost) : cl(width, 9, 9), cr(width, 9, 9), x0(x) {
    for (int d = 0; d < static_cast<int>(cost.size()) && x0 - d >= 0; ++d) elas_test::set_bits(cr, x0 - d, 4, 0, cost[d]);
  }
  int match(const SupportParams& p) const { return support_match(cl, cr, p).at(x0, 4); }
};

// The left-side tests: every other left descriptor is zero, so each right
// pixel's costs are all equal and its winner is d = 0; the support
// left-right check is tested on its own below.
SupportParams crafted_params(int disp_num) {
  SupportParams p;
  p.disp_num = disp_num;
  p.min_candidates = 2;
  p.lr_en = false;
  return p;
}

}  // namespace

TEST_CASE("support_match on crafted costs", "[support]") {
  SupportParams p = crafted_params(16);
  SECTION("tie to the smallest d, neighbour excluded by M2_EXCL") {
    std::vector<int> c(16, 10);
    c[3] = 2;
    c[4] = 2;
    const Crafted k(40, 30, c);
    p.m2_excl = 1;
    CHECK(k.match(p) == 3);  // m1 = 2 at d = 3, d = 4 excluded, m2 = 10
    p.m2_excl = 0;
    CHECK(k.match(p) == kNone);  // m2 = 2: 512 < 410 fails
  }
  SECTION("M2_EXCL 0/1/2") {
    std::vector<int> c(16, 40);
    c[5] = 8;
    c[6] = 9;
    c[7] = 9;
    const Crafted k(40, 30, c);
    p.m2_excl = 0;
    CHECK(k.match(p) == kNone);  // m2 = 9: 2048 < 1845 fails
    p.m2_excl = 1;
    CHECK(k.match(p) == kNone);  // m2 = C(7) = 9
    p.m2_excl = 2;
    CHECK(k.match(p) == 5);      // m2 = 40
    c[7] = 40;
    const Crafted k2(40, 30, c);
    p.m2_excl = 0;
    CHECK(k2.match(p) == kNone);
    p.m2_excl = 1;
    CHECK(k2.match(p) == 5);
  }
  SECTION("ratio boundary and shift-sum through the matcher") {
    std::vector<int> c(16, 5);
    c[9] = 4;  // m1 = 4, m2 = 5: 1024 < 1025
    CHECK(Crafted(40, 30, c).match(p) == 9);
    p.ratio = 204;  // 1024 < 1020 fails
    CHECK(Crafted(40, 30, c).match(p) == kNone);
    std::vector<int> s(16, 32);
    s[2] = 28;  // shift-sum T(32) = 29: accepted; 256*28 = 7168 >= 205*32 = 6560
    p.ratio = 0;
    CHECK(Crafted(40, 30, s).match(p) == 2);
    p.ratio = 205;
    CHECK(Crafted(40, 30, s).match(p) == kNone);
    s[2] = 29;
    p.ratio = 0;
    CHECK(Crafted(40, 30, s).match(p) == kNone);
  }
  SECTION("DISP_NUM < D limits the candidates") {
    std::vector<int> c(32, 30);
    c[20] = 0;
    c[2] = 10;
    const Crafted k(48, 40, c);
    CHECK(k.match(crafted_params(16)) == 2);   // d = 20 is not searched
    CHECK(k.match(crafted_params(32)) == 20);
    SupportParams q = crafted_params(16);
    q.min_candidates = 17;  // more than DISP_NUM candidates can never exist
    CHECK(k.match(q) == kNone);
  }
}

TEST_CASE("support_match uses the census of its own window Ws", "[support]") {
  const CensusImage c5(20, 9, 5), c9(20, 9, 9);
  SupportParams p;
  p.disp_num = 16;
  CHECK_NOTHROW(support_match(c9, c9, p));
  CHECK_THROWS_AS(support_match(c5, c5, p), std::invalid_argument);
  CHECK_THROWS_AS(support_match(c9, c5, p), std::invalid_argument);
}

TEST_CASE("MIN_CANDIDATES at the left border: dmax(x) = min(DISP_NUM-1, x - rs)", "[support]") {
  // left = right census with a distinct descriptor per column: C(0) = 0 and
  // C(d) > 0 for d > 0, so every pixel with enough candidates and a
  // competitor matches d = 0.
  const int w = 60, h = 13;
  for (int ws : {5, 9}) {
    const int rs = (ws - 1) / 2;
    CensusImage c(w, h, ws);
    for (int y = rs; y < h - rs; ++y)
      for (int x = rs; x < w - rs; ++x) c.at(x, y)[0] = static_cast<std::uint64_t>(x + 1);
    for (int minc : {2, 3, 10, 16}) {
      for (int excl : {0, 1, 2}) {
        SupportParams p;
        p.window = ws;
        p.disp_num = 16;
        p.min_candidates = minc;
        p.m2_excl = excl;
        const SparseMap s = support_match(c, c, p);
        // first column: dmax + 1 = x - rs + 1 >= MIN_CANDIDATES and a
        // candidate beyond 0 + excl exists: x - rs >= excl + 1
        const int first = rs + std::max(minc - 1, excl + 1);
        INFO("ws " << ws << " MIN_CANDIDATES " << minc << " M2_EXCL " << excl);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            const bool interior = x >= rs && x < w - rs && y >= rs && y < h - rs;
            REQUIRE(s.at(x, y) == (interior && x >= first ? 0 : kNone));
          }
      }
    }
  }
}

namespace {

// Support left-right check: a 40 x 9 frame (Ws 9, rs 4, only row 4
// interior). Left pixel 14 and right pixel 6 carry the same descriptor
// bits(0, 20), everything else is zero: C(14, 8) = 0 and C(14, d) = 20
// otherwise, so 14 is accepted with d1 = 8 (m2 = 20), and right pixel 6 has
// C(6 + d, d) = 20 except C(14, 8) = 0, so dRs(6) = 8. A "rival" left
// pixel 6 + d' with the descriptor of right pixel 6 (or closer to it)
// competes for dRs(6).
struct LrScene {
  CensusImage cl{40, 9, 9}, cr{40, 9, 9};
  LrScene() {
    elas_test::set_bits(cr, 6, 4, 0, 20);
    elas_test::set_bits(cl, 14, 4, 0, 20);
  }
  LrScene& rival(int d, int bits = 20) {
    elas_test::set_bits(cl, 6 + d, 4, 0, bits);
    return *this;
  }
  int match(int thresh, bool lr_en = true, int disp_num = 16) const {
    SupportParams p;
    p.disp_num = disp_num;
    p.min_candidates = 10;  // pixel 14 has 11 candidates
    p.lr_en = lr_en;
    p.lr_thresh = thresh;
    return support_match(cl, cr, p).at(14, 4);
  }
};

}  // namespace

TEST_CASE("support left-right check on crafted costs (SPEC §4)", "[support]") {
  SECTION("confirmed by the right view: kept at every threshold") {
    for (int t : {0, 1, 255}) CHECK(LrScene().match(t) == 8);
    CHECK(LrScene().match(0, false) == 8);
  }
  SECTION("|dRs - d1| against SUPPORT_LR_THRESH") {
    CHECK(LrScene().rival(7).match(0) == kNone);  // tie C = 0 at d = 7 and 8: dRs = 7
    CHECK(LrScene().rival(7).match(1) == 8);
    CHECK(LrScene().rival(5).match(2) == kNone);   // dRs = 5
    CHECK(LrScene().rival(5).match(3) == 8);
    CHECK(LrScene().rival(5).match(3, false) == 8);
    CHECK(LrScene().rival(0).match(7) == kNone);  // dRs = 0
    CHECK(LrScene().rival(0).match(8) == 8);
  }
  SECTION("ties go to the smallest d: a rival at a larger d never wins on equal cost") {
    CHECK(LrScene().rival(9).match(0) == 8);
    CHECK(LrScene().rival(13).match(0) == 8);
  }
  SECTION("no MIN_CANDIDATES rule on the right") {
    // left pixel 12 has 9 < MIN_CANDIDATES candidates, no support match of
    // its own, but its C(12, 6) = 0 still makes dRs(6) = 6
    CHECK(LrScene().rival(6).match(1) == kNone);
    CHECK(LrScene().rival(6).match(2) == 8);
  }
  SECTION("the right view only counts candidates of the left pixel: d <= DISP_NUM - 1, interior") {
    // right pixel 6 gets bits(0, 21): C(14, 8) = 1, and a rival with 21 bits
    // costs 0, so it wins wherever it is a candidate
    auto scene = [](int rival_d) {
      LrScene s;
      elas_test::set_bits(s.cr, 6, 4, 0, 21);
      s.rival(rival_d, 21);
      return s;
    };
    CHECK(scene(16).match(1, true, 16) == 8);        // d = 16 > DISP_NUM - 1
    CHECK(scene(16).match(1, true, 32) == kNone);    // now a candidate: dRs = 16
    CHECK(scene(16).match(8, true, 32) == 8);
    CHECK(scene(30).match(1, true, 32) == 8);        // left pixel 36 is not interior (W - rs = 36)
    CHECK(scene(29).match(1, true, 32) == kNone);    // left pixel 35 is
  }
}
