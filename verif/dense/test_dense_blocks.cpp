// Unit tests of the dense-specific blocks: the grid-mask ping-pong buffer
// (SPEC §7 schedule, back-pressure, bad grid frames) with D = 100 (two beats
// per cell, 28 unused bits), the sub-pixel offset against
// elas::subpixel_offset, and the streaming 3x3 median against a sort.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "Vdense_grid_buffer.h"
#include "Vdense_subpixel.h"
#include "Vmedian3x3.h"
#include "axis.hpp"
#include "elas/dense.hpp"
#include "sim.hpp"
#include "wide.hpp"

using namespace elas::verif;

namespace {

constexpr int kGridDisp = 100;   // Vdense_grid_buffer: NumDisp 100, MaxGridCols 16
constexpr int kGridWords = 2;

struct GridFrame {
  int w, h, g, cols, rows;
  std::vector<std::uint64_t> beats;  // cols * rows * kGridWords
};

GridFrame random_grid(std::mt19937_64& rng, int w, int h, int g) {
  GridFrame f{w, h, g, (w + g - 1) / g, (h + g - 1) / g, {}};
  f.beats.resize(static_cast<std::size_t>(f.cols) * f.rows * kGridWords);
  for (auto& b : f.beats) b = rng();
  return f;
}

// Reads every cell of cell row `row` and compares the D low bits.
void check_row(Sim<Vdense_grid_buffer>& sim, Vdense_grid_buffer& m, const GridFrame& f,
               const std::vector<std::uint64_t>& beats, int row) {
  for (int gx = 0; gx < f.cols; ++gx) {
    m.rd_en_i = 1;
    m.rd_bank_i = row & 1;
    m.rd_col_i = static_cast<std::uint8_t>(gx);
    sim.step();
    m.rd_en_i = 0;
    const std::size_t cell = (static_cast<std::size_t>(row) * f.cols + gx) * kGridWords;
    const std::uint64_t lo = beats[cell], hi = beats[cell + 1] & ((std::uint64_t{1} << (kGridDisp - 64)) - 1);
    const std::uint64_t got_lo = m.mask_o[0] | (std::uint64_t{m.mask_o[1]} << 32);
    const std::uint64_t got_hi = m.mask_o[2] | (std::uint64_t{m.mask_o[3]} << 32);
    INFO("cell " << gx << ", " << row);
    CHECK(got_lo == lo);
    CHECK(got_hi == hi);
  }
}

struct GridTb {
  Vdense_grid_buffer m;
  Sim<Vdense_grid_buffer> sim{m};
  AxisSource<std::uint64_t> src{m.s_axis_grid_tvalid, m.s_axis_grid_tready, m.s_axis_grid_tdata,
                                &m.s_axis_grid_tlast, 77, 0.6};
  int short_pulses = 0, long_pulses = 0;
  struct Pulses : Agent {
    GridTb* tb;
    explicit Pulses(GridTb* t) : tb(t) {}
    void sample() override {
      tb->short_pulses += tb->m.err_short_o;
      tb->long_pulses += tb->m.err_long_o;
    }
    void drive() override {}
  } pulses{this};
  GridTb() {
    sim.add(src);
    sim.add(pulses);
    m.rd_en_i = 0;
    m.read_row_i = 0;
    m.start_i = 0;
    sim.reset();
  }
  void start(const GridFrame& f) {
    m.width_i = static_cast<std::uint16_t>(f.w);
    m.height_i = static_cast<std::uint16_t>(f.h);
    m.grid_size_i = static_cast<std::uint8_t>(f.g);
    m.read_row_i = 0;
    m.start_i = 1;
    sim.step();
    m.start_i = 0;
  }
  // The reader moves row by row; while it holds row r the buffer may load
  // r+1 but not r+2, and then back-pressures the stream.
  void read_frame(const GridFrame& f, const std::vector<std::uint64_t>& expect) {
    for (int row = 0; row < f.rows; ++row) {
      m.read_row_i = static_cast<std::uint16_t>(row);
      sim.run_until([&] { return m.rows_loaded_o > row; }, 10000, "grid row loaded");
      check_row(sim, m, f, expect, row);
      for (int i = 0; i < 200; ++i) {
        sim.step();
        REQUIRE(m.rows_loaded_o <= row + 2);
      }
      if (row + 2 < f.rows && !src.idle()) {
        CHECK(m.rows_loaded_o == row + 2);
        CHECK(m.s_axis_grid_tready == 0);
      }
    }
  }
};

}  // namespace

TEST_CASE("dense_grid_buffer: ping-pong schedule and back-pressure", "[dense][block]") {
  GridTb tb;
  std::mt19937_64 rng(5);
  for (const auto& dims : {std::array<int, 3>{37, 23, 5}, {64, 64, 4}, {9, 70, 64}, {50, 30, 7}}) {
    const GridFrame f = random_grid(rng, dims[0], dims[1], dims[2]);
    tb.src.push_frame(f.beats);
    tb.start(f);
    tb.read_frame(f, f.beats);
    CHECK(tb.src.idle());
  }
  CHECK(tb.short_pulses == 0);
  CHECK(tb.long_pulses == 0);
}

TEST_CASE("dense_grid_buffer: short and long grid frames", "[dense][block]") {
  GridTb tb;
  std::mt19937_64 rng(6);
  // Short: TLAST after 13 of 2 * 8 * 5 beats; the rest read as zeros.
  GridFrame f = random_grid(rng, 37, 23, 5);
  std::vector<std::uint64_t> expect = f.beats;
  std::fill(expect.begin() + 13, expect.end(), 0u);
  for (int i = 0; i < 13; ++i) tb.src.push(f.beats[i], i == 12);
  tb.start(f);
  tb.read_frame(f, expect);
  CHECK(tb.short_pulses == 1);
  // Long: 5 extra beats, the last with TLAST, all dropped — even though the
  // next frame starts before the drop ends (its beats follow in the queue).
  GridFrame g = random_grid(rng, 20, 12, 6);
  tb.src.push_frame(g.beats, false);
  for (int i = 0; i < 5; ++i) tb.src.push(~0ull, i == 4);
  GridFrame h = random_grid(rng, 31, 9, 4);
  tb.src.push_frame(h.beats);
  tb.start(g);
  tb.read_frame(g, g.beats);
  CHECK(tb.long_pulses == 1);
  tb.start(h);
  tb.read_frame(h, h.beats);
  CHECK(tb.src.idle());
  CHECK(tb.short_pulses == 1);
  CHECK(tb.long_pulses == 1);
}

TEST_CASE("dense_subpixel: neighbour costs of the argmin and the parabola offset", "[dense][block]") {
  // Vdense_subpixel: NumDisp 32 (two blocks of 16), CostWidth 9, MaxCost 279,
  // CostDelay 5, UserWidth 2. Costs of pixel k at step k, its argmin at step
  // k + 5, the word 16 d + f ten steps later.
  constexpr int kD = 32, kDelay = 5, kLatency = 10, kMaxCost = 279;
  Vdense_subpixel m;
  Sim<Vdense_subpixel> sim(m);
  std::mt19937_64 rng(21);
  const int n = 3000;
  for (int enable = 0; enable < 2; ++enable) {
    m.enable_i = enable;
    std::vector<std::vector<int>> cost(n, std::vector<int>(kD));
    std::vector<int> dmin(n, 0), cmin(n, 511);
    for (int k = 0; k < n; ++k) {
      const int range = k % 3 == 0 ? 4 : k % 3 == 1 ? 40 : kMaxCost + 1;  // ties, typical, extremes
      const int none_share = static_cast<int>(rng() % 3);                // 0: all candidates
      for (int d = 0; d < kD; ++d) {
        const bool none = none_share && rng() % (none_share == 1 ? 5 : 2) == 0;
        cost[k][d] = none ? 480 + static_cast<int>(rng() % 32) : static_cast<int>(rng() % range);
        if (cost[k][d] < cmin[k]) {
          cmin[k] = cost[k][d];
          dmin[k] = d;
        }
      }
      if (k % 97 == 5) {  // no candidate at all
        for (int& c : cost[k]) c = 500;
        cmin[k] = 500;
        dmin[k] = 0;
      }
    }
    int fractional = 0;
    for (int k = 0; k < n + kDelay + kLatency; ++k) {
      for (int d = 0; d < kD; ++d) set_bits(m.cost_i, d * 9, 9, k < n ? static_cast<std::uint64_t>(cost[k][d]) : 511);
      const int a = k - kDelay;  // the pixel whose argmin is presented now
      m.min_i = static_cast<std::uint16_t>(a >= 0 && a < n ? cmin[a] : 511);
      m.idx_i = static_cast<std::uint8_t>(a >= 0 && a < n ? dmin[a] : 0);
      m.user_i = static_cast<std::uint8_t>(a & 3);
      m.en_i = 1;
      sim.step();
      const int p = k - kDelay - (kLatency - 1);  // the pixel at the outputs now
      if (p < 0 || p >= n) continue;
      const int d = dmin[p];
      auto nb = [&](int e) { return e < 0 || e >= kD || cost[p][e] > kMaxCost ? elas::kNoCost : cost[p][e]; };
      const int f = enable && cmin[p] <= kMaxCost ? elas::subpixel_offset(nb(d - 1), cmin[p], nb(d + 1)) : 0;
      INFO("enable " << enable << " pixel " << p << " d " << d);
      REQUIRE(static_cast<int>(m.value_o) == 16 * d + f);
      REQUIRE(static_cast<int>(m.idx_o) == d);
      REQUIRE(static_cast<int>(m.min_o) == cmin[p]);
      REQUIRE(static_cast<int>(m.user_o) == (p & 3));
      fractional += f != 0;
    }
    if (enable) CHECK(fractional > n / 4);
    else CHECK(fractional == 0);
  }
}

TEST_CASE("median3x3: streaming 3x3 median with missing columns at the row ends", "[dense][block]") {
  // Vmedian3x3: DataWidth 8, Fill 0, UserWidth 16. Column x of row y holds
  // rows y-2..y (Fill above and below the frame); the median of centre
  // (x-1, y-1) leaves 10 steps after its newest column, with that column's user.
  Vmedian3x3 m;
  Sim<Vmedian3x3> sim(m);
  std::mt19937_64 rng(31);
  for (const auto& wh : {std::array<int, 3>{5, 5, 256}, {17, 9, 3}, {40, 12, 256}, {3, 4, 2}}) {
    const int w = wh[0], h = wh[1], range = wh[2];
    std::vector<int> img(static_cast<std::size_t>(w) * h);
    for (int& v : img) v = static_cast<int>(rng() % static_cast<std::uint64_t>(range));
    auto at = [&](int x, int y) { return x < 0 || y < 0 || x >= w || y >= h ? 0 : img[static_cast<std::size_t>(y) * w + x]; };
    const int steps = w * (h + 1) + 1 + 10;  // through row h (Fill) and one more column, then the latency
    int checked = 0;
    for (int t = 0; t < steps; ++t) {
      const int x = t % w, y = t / w;
      m.col_i = static_cast<std::uint32_t>(at(x, y - 2) | at(x, y - 1) << 8 | at(x, y) << 16);
      m.first_i = x == 0;
      m.last_i = x == w - 1;
      m.user_i = static_cast<std::uint16_t>(t);
      m.en_i = 1;
      sim.step();
      const int src = t - 9;  // the input step whose window is at the output now
      const int c = src - w - 1;
      if (src < 0 || c < 0 || c >= w * h) continue;
      const int cx = c % w, cy = c / w;
      std::vector<int> v;
      for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) v.push_back(at(cx + i, cy + j));
      std::sort(v.begin(), v.end());
      INFO(w << "x" << h << " centre " << cx << "," << cy);
      REQUIRE(static_cast<int>(m.user_o) == src);
      REQUIRE(static_cast<int>(m.med_o) == v[4]);
      ++checked;
    }
    CHECK(checked == w * h);
  }
}
