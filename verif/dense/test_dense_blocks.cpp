// Unit tests of the dense-specific block: the grid-mask ping-pong buffer
// (SPEC §7 schedule, back-pressure, bad grid frames) with D = 100 (two beats
// per cell, 28 unused bits).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "Vdense_grid_buffer.h"
#include "axis.hpp"
#include "sim.hpp"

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

TEST_CASE("dense_grid_buffer: ping-pong schedule and back-pressure", "[dense][grid]") {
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

TEST_CASE("dense_grid_buffer: short and long grid frames", "[dense][grid]") {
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
