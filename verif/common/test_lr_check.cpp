// lr_check (rtl/common) against a direct evaluation of the one-pass
// left-right check (SPEC §4 support, §9 dense) over random cost vectors, in
// the two shapes the cores use: the dense one (costs 9 bits up to MaxCost
// 279, "none" anywhere in [480, 511]) and the support one (costs up to 80,
// "none" = the top bit of 8 set over any count).
#include <catch2/catch.hpp>

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "Vlr_check_dense16.h"
#include "Vlr_check_support32.h"
#include "sim.hpp"
#include "wide.hpp"

using namespace elas::verif;

namespace {

struct Shape {
  int num_disp, cost_width, max_cost;
  int none_lo, none_hi;  // "none" lanes carry any value in [none_lo, none_hi]
};

// A row of random costs with "none" lanes (d > x - r, and random
// non-candidates); dL of each pixel from its costs; the verdict must match
// the right-view argmin computed directly: dR(xr) = smallest d minimizing
// cost[xr + d][d].
template <class M>
void check_lr(const Shape& s) {
  const int kD = s.num_disp, w = 300, r = 2, kInf = INT_MAX;
  M m;
  Sim<M> sim(m);
  std::mt19937_64 rng(9);
  for (int trial = 0; trial < 6; ++trial) {
    const int thresh = trial == 4 ? 200 : trial % 3;  // 200: above D, every dR passes
    const bool lr_en = trial != 5;
    m.lr_en_i = lr_en;
    m.lr_thresh_i = static_cast<std::uint8_t>(thresh);
    std::vector<std::vector<int>> cost(w, std::vector<int>(kD, kInf));
    std::vector<int> dl(w, -1);
    // 3: many ties; max_cost + 1: up to MaxCost
    const int range = trial == 3 ? 3 : trial == 1 ? s.max_cost + 1 : 40;
    for (int x = r; x < w - r; ++x) {
      int best = INT_MAX;
      for (int d = 0; d <= std::min(kD - 1, x - r); ++d) {
        if (rng() % 4 == 0) continue;  // not a candidate
        cost[x][d] = static_cast<int>(rng() % range);
        if (cost[x][d] < best) {
          best = cost[x][d];
          dl[x] = d;
        }
      }
    }
    std::vector<int> dr(w, -1), drc(w, INT_MAX);
    for (int x = 0; x < w; ++x)
      for (int d = 0; d < kD; ++d)
        if (cost[x][d] != kInf && x - d >= 0 && cost[x][d] < drc[x - d]) {
          drc[x - d] = cost[x][d];
          dr[x - d] = d;
        }
    // Step k: costs of pixel k (k < w), left result of pixel k - D - 1;
    // after it, the verdict on pixel k - D - 2.
    std::vector<int> got;
    for (int k = 0; k < w + kD + 3; ++k) {
      for (int d = 0; d < kD; ++d) {
        int c = k < w ? cost[k][d] : kInf;
        if (c == kInf) c = s.none_lo + static_cast<int>(rng() % static_cast<unsigned>(s.none_hi - s.none_lo + 1));
        set_bits(m.cost_i, d * s.cost_width, s.cost_width, static_cast<std::uint64_t>(c));
      }
      const int p = k - kD - 1;
      m.dl_valid_i = p >= 0 && p < w && dl[p] >= 0;
      m.dl_i = static_cast<std::uint8_t>(p >= 0 && p < w && dl[p] >= 0 ? dl[p] : 0);
      m.user_i = 1;
      m.en_i = 1;
      sim.step();
      if (p - 1 >= 0 && p - 1 < w) got.push_back(m.ok_o ? static_cast<int>(m.disp_o) : -1);
    }
    int passed = 0, rejected = 0;
    for (int x = 0; x < w; ++x) {
      const bool ok = dl[x] >= 0 && (!lr_en || (dr[x - dl[x]] >= 0 && std::abs(dr[x - dl[x]] - dl[x]) <= thresh));
      INFO("D " << kD << " trial " << trial << " x " << x);
      CHECK(got[x] == (ok ? dl[x] : -1));
      passed += ok;
      rejected += dl[x] >= 0 && !ok;
    }
    CHECK(passed > 0);
    if (lr_en && thresh == 0) CHECK(rejected > 0);
  }
}

}  // namespace

TEST_CASE("lr_check: shift array of D accumulators vs a direct evaluation", "[common][block]") {
  SECTION("dense shape: NumDisp 16, CostWidth 9, MaxCost 279") { check_lr<Vlr_check_dense16>({16, 9, 279, 480, 511}); }
  SECTION("support shape: NumDisp 32, CostWidth 8, MaxCost 80") { check_lr<Vlr_check_support32>({32, 8, 80, 128, 255}); }
}
