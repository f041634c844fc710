// F3 support filter (SPEC §5): consistency counts at borders and corners,
// backward-only redundancy recursion.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <vector>

#include "elas/support.hpp"

using namespace elas;

namespace {

// A map from rows of characters: '.' = none, a digit = that disparity.
SparseMap map_of(const std::vector<std::string>& rows) {
  SparseMap m(static_cast<int>(rows[0].size()), static_cast<int>(rows.size()), kNone);
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x)
      if (rows[y][x] != '.') m.at(x, y) = static_cast<std::int16_t>(rows[y][x] - '0');
  return m;
}

}  // namespace

TEST_CASE("consistency: window clipped at borders and corners, the pixel itself counts", "[filter]") {
  const int w = 12, h = 11, q = 4;
  const SparseMap s(w, h, 5);
  for (int ms : {1, 25, 26, 30, 35, 36, 45, 54, 81, 82}) {
    const SparseMap c = consistency_filter(s, q, 1, ms);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        // clipped window: columns max(0, x-q)..min(w-1, x+q), same for rows
        const int nx = std::min(w - 1, x + q) - std::max(0, x - q) + 1;
        const int ny = std::min(h - 1, y + q) - std::max(0, y - q) + 1;
        INFO("MIN_SUPPORT " << ms << " at " << x << "," << y);
        REQUIRE(c.at(x, y) == (nx * ny >= ms ? 5 : kNone));
      }
  }
  // hand values: a corner sees 5x5, the pixel next to it 6x5
  CHECK(consistency_filter(s, q, 1, 25).at(0, 0) == 5);
  CHECK(consistency_filter(s, q, 1, 26).at(0, 0) == kNone);
  CHECK(consistency_filter(s, q, 1, 30).at(1, 0) == 5);
  CHECK(consistency_filter(s, q, 1, 31).at(1, 0) == kNone);
  CHECK(consistency_filter(s, q, 1, 81).at(5, 5) == 5);  // full 9x9 fits at (5,5) in 12x11
  CHECK(consistency_filter(s, q, 1, 82).at(5, 5) == kNone);
}

TEST_CASE("consistency: the window never wraps across a row end", "[filter]") {
  // (9, 0) and (0, 1) are neighbours in memory, 9 columns apart in the image.
  SparseMap s(10, 3, kNone);
  s.at(9, 0) = 3;
  s.at(0, 1) = 3;
  CHECK(consistency_filter(s, 4, 1, 2).at(0, 1) == kNone);
  CHECK(consistency_filter(s, 4, 1, 2).at(9, 0) == kNone);
  CHECK(consistency_filter(s, 4, 1, 1).at(0, 1) == 3);  // itself
  CHECK(consistency_filter(s, 4, 1, 1).at(9, 0) == 3);
  // a real neighbour 4 columns away does count
  s.at(4, 2) = 3;
  CHECK(consistency_filter(s, 4, 1, 2).at(0, 1) == 3);
}

TEST_CASE("consistency: INCON_THRESH", "[filter]") {
  // centre 5 with neighbours 3, 4, 6, 7, 8 in a 3x3 window (q = 1)
  const SparseMap s = map_of({"34.",
                              "6.7",
                              ".8."});
  SparseMap t = s;
  t.at(1, 1) = 5;
  // |v - 5| <= thr: thr 0 -> {5}: n = 1; thr 1 -> {4,5,6}: 3; thr 2 -> {3,4,5,6,7}: 5; thr 3 -> 6
  const int n_of_thr[4] = {1, 3, 5, 6};
  for (int thr = 0; thr < 4; ++thr) {
    INFO("INCON_THRESH " << thr);
    CHECK(consistency_filter(t, 1, thr, n_of_thr[thr]).at(1, 1) == 5);
    CHECK(consistency_filter(t, 1, thr, n_of_thr[thr] + 1).at(1, 1) == kNone);
  }
  // absent pixels stay absent; values are passed through unchanged
  const SparseMap c = consistency_filter(t, 1, 9, 1);
  CHECK(c == t);
}

TEST_CASE("redundancy: REDUN_DIST 0 is off", "[filter]") {
  const SparseMap c = map_of({"5555", "5555"});
  CHECK(redundancy_filter(c, 0, 0) == c);
  CHECK(redundancy_filter(c, 0, 9) == c);
}

TEST_CASE("redundancy along a row: k depends on earlier k", "[filter]") {
  const SparseMap c = map_of({"5555555"});
  // dist 1: x1 is redundant to kept x0, so x2 has no kept left neighbour
  CHECK(redundancy_filter(c, 1, 0) == map_of({"5.5.5.5"}));
  CHECK(redundancy_filter(c, 2, 0) == map_of({"5..5..5"}));
  CHECK(redundancy_filter(c, 3, 0) == map_of({"5...5.."}));
  // gaps in c: only present, kept neighbours within REDUN_DIST matter
  const SparseMap g = map_of({"5.5..5"});
  CHECK(redundancy_filter(g, 1, 0) == g);
  CHECK(redundancy_filter(g, 2, 0) == map_of({"5....5"}));
  CHECK(redundancy_filter(g, 3, 0) == map_of({"5....5"}));  // x5: x2 not kept, x3, x4 absent
  CHECK(redundancy_filter(g, 8, 0) == map_of({"5....."}));
}

TEST_CASE("redundancy: REDUN_THRESH", "[filter]") {
  const SparseMap c = map_of({"5678"});
  CHECK(redundancy_filter(c, 1, 0) == c);  // neighbours differ by 1
  CHECK(redundancy_filter(c, 1, 1) == map_of({"5.7."}));
  CHECK(redundancy_filter(c, 2, 1) == map_of({"5.7."}));  // x2: x0 kept but |7-5| = 2 > 1
  CHECK(redundancy_filter(c, 2, 2) == map_of({"5..8"}));  // x3: |8-5| = 3 > 2, x1, x2 not kept
  CHECK(redundancy_filter(c, 3, 3) == map_of({"5..."}));
}

TEST_CASE("redundancy along a column and in 2D", "[filter]") {
  const SparseMap col = map_of({"5", "5", "5", "5", "5"});
  CHECK(redundancy_filter(col, 1, 0) == map_of({"5", ".", "5", ".", "5"}));
  CHECK(redundancy_filter(col, 2, 0) == map_of({"5", ".", ".", "5", "."}));
  // 3x3 of equal values, dist 1: a checkerboard
  //   row 0: K . K ; row 1: (0,1) below kept (0,0): no; (1,1): left and up not
  //   kept: K; (2,1): left kept: no; row 2 likewise
  const SparseMap sq = map_of({"555", "555", "555"});
  CHECK(redundancy_filter(sq, 1, 0) == map_of({"5.5", ".5.", "5.5"}));
  // only the row and the column count, not diagonals
  const SparseMap diag = map_of({"5.", ".5"});
  CHECK(redundancy_filter(diag, 2, 0) == diag);
  // a different disparity is not redundant to a kept one
  const SparseMap mixed = map_of({"52", "25"});
  CHECK(redundancy_filter(mixed, 1, 0) == mixed);
  CHECK(redundancy_filter(mixed, 1, 3) == map_of({"5.", ".5"}));
}
