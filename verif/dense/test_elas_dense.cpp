// elas_dense against the reference model (elas::run_dense / dense_match):
// bit-exact DISP16 streams on random frames and on scenes whose priors and
// masks come from the reference pipeline, under independent random gaps and
// back-pressure on all three streams, back to back with changing sizes and
// grid sizes, for every bad-frame case of SPEC §10, in a D = 64 and a
// D = 128 build; random frames and a real pair in the D = 256 build (the
// last section).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "Velas_dense128.h"
#include "Velas_dense256.h"
#include "Velas_dense64.h"
#include "dense_bench.hpp"
#include "elas/delaunay.hpp"
#include "elas/pipeline.hpp"
#include "elas/synth_scene.hpp"
#ifdef ELAS_DENSE_REAL_IMAGES
#include "image_io.hpp"
#endif

using namespace elas;
using namespace elas::verif;
namespace r = elas::regmap;

namespace {

// The D = 64 build: MaxWidth 512, MaxHeight 511, MaxGridCols 64.
constexpr int kMaxGridCols64 = 64;
constexpr int kMaxGridCols128 = 512;

std::string describe(const DenseFrame& f) {
  const DenseParams& p = f.params;
  return std::to_string(f.width) + "x" + std::to_string(f.height) + " DISP_NUM " + std::to_string(p.disp_num) +
         " G " + std::to_string(p.grid_size) + " R " + std::to_string(p.plane_radius) + " PEN_OUT " +
         std::to_string(p.pen_out) + " LR " + std::to_string(p.lr_en) + "/" + std::to_string(p.lr_thresh) +
         " SUBPIXEL_EN " + std::to_string(p.subpixel_en) + " MEDIAN " + std::to_string(p.median);
}

// First mismatch, for a readable failure.
std::string first_diff(const std::vector<std::uint16_t>& got, const std::vector<std::uint16_t>& want, int w) {
  if (got.size() != want.size())
    return "size " + std::to_string(got.size()) + " vs " + std::to_string(want.size());
  for (std::size_t i = 0; i < got.size(); ++i)
    if (got[i] != want[i])
      return "pixel (" + std::to_string(i % w) + ", " + std::to_string(i / w) + "): " + std::to_string(got[i]) +
             " vs " + std::to_string(want[i]);
  return "equal";
}

int valid_count(const std::vector<std::uint16_t>& v) {
  int n = 0;
  for (auto x : v) n += x != kDispInvalid;
  return n;
}

template <class M>
void check_frame(DenseBench<M>& tb, const DenseFrame& f, std::uint32_t expect_status = r::STATUS_DONE) {
  INFO(describe(f));
  const auto want = reference_disp(f);
  const DenseRun got = tb.run(f);
  INFO(first_diff(got.disp, want, f.width));
  REQUIRE(got.disp == want);
  CHECK(got.status == expect_status);
  CHECK(got.points == static_cast<std::uint32_t>(valid_count(want)));
}

// A frame from the reference pipeline (F1..F4, H1..H4): its prior and masks.
DenseFrame pipeline_frame(const ImageU8& left, const ImageU8& right, int d, int num_disp) {
  PipelineParams p;
  set_disparities(p, num_disp);
  p.dense.disp_num = d;
  p.support.disp_num = d;
  p.threads = 1;
  PipelineInputs in;
  in.left = &left;
  in.right = &right;
  in.triangulate = [](const std::vector<SupportPoint>& pts) { return delaunay_triangulate(pts); };
  const PipelineResult res = run_pipeline(in, p);
  DenseFrame f;
  f.width = left.width;
  f.height = left.height;
  f.params = p.dense;
  f.fb = res.frame;
  f.grid = res.grid;
  // The pipeline's own F5 must be what the frame vectors reproduce.
  REQUIRE(run_dense(f.fb, f.grid, f.params).disp == res.dense.disp);
  return f;
}

}  // namespace

TEST_CASE("elas_dense registers: identity, parameters, defaults, W1C", "[dense]") {
  DenseBench<Velas_dense64> tb(1);
  CHECK(tb.read(r::REG_ID) == r::ID_DENSE);
  CHECK(tb.read(r::REG_VERSION) == r::VERSION);
  CHECK(tb.read(r::REG_MAX_WIDTH) == 512);
  CHECK(tb.read(r::REG_MAX_HEIGHT) == 511);
  CHECK(tb.read(r::REG_NUM_DISP) == 64);
  CHECK(tb.read(r::REG_WINDOW) == 5);
  CHECK(tb.read(r::REG_PARAM_A) == kMaxGridCols64);
  CHECK(tb.read(r::REG_PARAM_B) == 7);
  // SPEC §11 defaults (D = 64 build: DISP_NUM = D).
  const PenaltyTable def = default_penalties(5);
  CHECK(tb.read(r::REG_DISP_NUM) == 64);
  CHECK(tb.read(r::REG_GRID_SIZE) == 8);
  CHECK(tb.read(r::REG_PLANE_RADIUS) == 4);
  CHECK(tb.read(r::REG_PEN_OUT) == static_cast<std::uint32_t>(def.pen_out));
  for (int i = 0; i < 8; ++i) CHECK(tb.read(r::REG_PEN0 + 4u * i) == static_cast<std::uint32_t>(def.pen[i]));
  CHECK(tb.read(r::REG_LR_EN) == 1);
  CHECK(tb.read(r::REG_LR_THRESH) == 0);
  const DenseParams dp;
  CHECK(tb.read(r::REG_SUBPIXEL_EN) == (dp.subpixel_en ? 1u : 0u));
  CHECK(tb.read(r::REG_MEDIAN) == static_cast<std::uint32_t>(dp.median));
  CHECK(tb.read(r::REG_STATUS) == 0);
  tb.write(r::REG_SUBPIXEL_EN, 0xFE);  // one bit stored
  CHECK(tb.read(r::REG_SUBPIXEL_EN) == 0);
  tb.write(r::REG_MEDIAN, 0x105);      // eight bits stored
  CHECK(tb.read(r::REG_MEDIAN) == 5);
  // Read back what was written; STATUS bits are W1C and drive the interrupt.
  tb.write(r::REG_PEN0 + 12, 0xA5);
  CHECK(tb.read(r::REG_PEN0 + 12) == 0xA5);
  tb.write(r::REG_WIDTH, 3);  // below the window: START is refused
  tb.write(r::REG_IRQ_EN, r::STATUS_ERR_CONFIG);
  tb.write(r::REG_CTRL, r::CTRL_START);
  tb.sim().step(2);
  CHECK(tb.read(r::REG_STATUS) == r::STATUS_ERR_CONFIG);
  CHECK(tb.model().irq_o == 1);
  tb.write(r::REG_STATUS, r::STATUS_DONE);  // other bits stay
  CHECK(tb.read(r::REG_STATUS) == r::STATUS_ERR_CONFIG);
  tb.write(r::REG_STATUS, r::STATUS_ERR_CONFIG);
  tb.sim().step(2);
  CHECK(tb.read(r::REG_STATUS) == 0);
  CHECK(tb.model().irq_o == 0);
}

TEST_CASE("elas_dense D=64: random frames back to back, bit-exact", "[dense]") {
  DenseBench<Velas_dense64> tb(2);
  FrameGen gen(20, 64);
  for (int i = 0; i < 30; ++i) {
    const int w = i < 4 ? 5 + i : gen.uniform(5, 90), h = i < 4 ? 5 + 2 * i : gen.uniform(5, 36);
    const DenseFrame f = gen.random_frame(w, h, kMaxGridCols64);
    // Some frames at full rate, the others with random rates per stream.
    if (i % 3 == 0) tb.set_rates(1, 1, 1);
    else tb.set_rates(gen.uniform(2, 10) / 10.0, gen.uniform(1, 10) / 10.0, gen.uniform(2, 10) / 10.0);
    check_frame(tb, f);
  }
}

TEST_CASE("elas_dense D=64: START while busy is queued and takes the new registers", "[dense]") {
  DenseBench<Velas_dense64> tb(11);
  FrameGen gen(110, 64);
  const DenseFrame a = gen.random_frame(60, 20, kMaxGridCols64);
  const DenseFrame b = gen.random_frame(33, 14, kMaxGridCols64);
  for (const DenseFrame* f : {&a, &b}) {
    for (const auto& x : DenseBench<Velas_dense64>::beats_of(f->fb.words)) tb.pix().push(x.data, x.last);
    for (const auto& x : DenseBench<Velas_dense64>::beats_of(f->grid.beats())) tb.grid().push(x.data, x.last);
  }
  tb.configure(a.width, a.height, a.params);
  tb.write(r::REG_CTRL, r::CTRL_START);
  CHECK((tb.read(r::REG_STATUS) & r::STATUS_BUSY) != 0);
  tb.configure(b.width, b.height, b.params);  // sampled when b starts
  tb.write(r::REG_CTRL, r::CTRL_START);
  CHECK(tb.read(r::REG_CTRL) == 1);            // queued
  tb.sim().run_until([&] { return tb.out().frames() == 2; }, 100000, "two frames");
  CHECK(tb.out().take_frame() == reference_disp(a));
  CHECK(tb.out().take_frame() == reference_disp(b));
  CHECK(tb.read(r::REG_CTRL) == 0);
  CHECK(tb.read(r::REG_FRAMES) == 2);
  CHECK(tb.read(r::REG_STATUS) == r::STATUS_DONE);
}

TEST_CASE("elas_dense D=64: throughput and cycle bound without stalls", "[dense]") {
  DenseBench<Velas_dense64> tb(3);
  FrameGen gen(30, 64);
  int k = 0;
  for (const auto& wh : {std::pair<int, int>{96, 40}, {300, 12}, {17, 60}, {96, 40}, {300, 12}, {17, 60}}) {
    DenseFrame f = gen.random_frame(wh.first, wh.second, kMaxGridCols64);
    f.params.median = k++ < 3 ? 3 : 0;  // the median stays inside the SPEC §10 bound
    const auto want = reference_disp(f);
    // The grid stream at a third of the pixel rate still keeps up.
    tb.set_rates(1, 0.35, 1);
    const DenseRun got = tb.run(f);
    INFO(describe(f));
    REQUIRE(got.disp == want);
    const int w = f.width, n = f.width * f.height, rd = 2, d = 64;
    CHECK(got.cycles <= static_cast<std::uint32_t>(n + (rd + 2) * w + d + 64));
    CHECK(got.cycles >= static_cast<std::uint32_t>(n));
    CHECK(got.in_stalls == 0);
    CHECK(got.out_stalls == 0);
  }
}

TEST_CASE("elas_dense D=64: back-pressure on each stream alone", "[dense]") {
  DenseBench<Velas_dense64> tb(4);
  FrameGen gen(40, 64);
  const double rates[][3] = {{0.2, 1, 1}, {1, 0.02, 1}, {1, 1, 0.2}, {0.5, 0.1, 0.3}};
  for (const auto& rt : rates) {
    tb.set_rates(rt[0], rt[1], rt[2]);
    const DenseFrame f = gen.random_frame(gen.uniform(30, 70), gen.uniform(10, 24), kMaxGridCols64);
    INFO("rates " << rt[0] << " " << rt[1] << " " << rt[2]);
    check_frame(tb, f);
  }
}

TEST_CASE("elas_dense D=64: bad frames set their bit, still emit W*H beats, next frame exact", "[dense]") {
  DenseBench<Velas_dense64> tb(5);
  FrameGen gen(50, 64);
  for (int round = 0; round < 2; ++round) {
    tb.set_rates(round ? 0.6 : 1, round ? 0.5 : 1, round ? 0.7 : 1);
    for (int kind = 0; kind < 5; ++kind) {
      DenseFrame f = gen.random_frame(gen.uniform(20, 60), gen.uniform(8, 24), kMaxGridCols64);
      auto pix = DenseBench<Velas_dense64>::beats_of(f.fb.words);
      auto grid = DenseBench<Velas_dense64>::beats_of(f.grid.beats());
      DenseFrame expect = f;
      std::uint32_t status = r::STATUS_DONE;
      const std::size_t n = pix.size(), g = grid.size();
      if (kind == 0) {  // short pixel frame: the rest are zeros
        const std::size_t k = static_cast<std::size_t>(gen.uniform(1, static_cast<int>(n) - 1));
        pix.resize(k);
        pix.back().last = true;
        std::fill(expect.fb.words.begin() + static_cast<std::ptrdiff_t>(k), expect.fb.words.end(), 0u);
        status |= r::STATUS_ERR_SHORT;
      } else if (kind == 1) {  // long pixel frame: dropped up to TLAST
        pix.back().last = false;
        for (int e = gen.uniform(1, 50); e > 0; --e) pix.push_back({0xDEADBEEFu, false});
        pix.back().last = true;
        status |= r::STATUS_ERR_LONG;
      } else if (kind == 2) {  // short grid: missing masks are empty
        const std::size_t k = static_cast<std::size_t>(gen.uniform(1, static_cast<int>(g) - 1 + (g == 1)));
        if (k < g) {
          grid.resize(k);
          grid.back().last = true;
          std::fill(expect.grid.beats().begin() + static_cast<std::ptrdiff_t>(k), expect.grid.beats().end(), 0u);
          status |= r::STATUS_ERR_SHORT_GRID;
        }
      } else if (kind == 3) {  // long grid
        grid.back().last = false;
        for (int e = gen.uniform(1, 20); e > 0; --e) grid.push_back({~0ull, false});
        grid.back().last = true;
        status |= r::STATUS_ERR_LONG_GRID;
      } else {  // both streams bad at once: short pixels, long grid
        const std::size_t k = n / 2;
        pix.resize(k);
        pix.back().last = true;
        std::fill(expect.fb.words.begin() + static_cast<std::ptrdiff_t>(k), expect.fb.words.end(), 0u);
        grid.back().last = false;
        grid.push_back({~0ull, true});
        status |= r::STATUS_ERR_SHORT | r::STATUS_ERR_LONG_GRID;
      }
      INFO("kind " << kind << " " << describe(f));
      const auto want = reference_disp(expect);
      const DenseRun got = tb.run(f.width, f.height, f.params, pix, grid);
      INFO(first_diff(got.disp, want, f.width));
      REQUIRE(got.disp == want);
      CHECK(got.status == status);
      // The next frame is exact.
      check_frame(tb, gen.random_frame(gen.uniform(10, 50), gen.uniform(6, 20), kMaxGridCols64));
    }
  }
}

TEST_CASE("elas_dense D=64: invalid configurations are refused", "[dense]") {
  DenseBench<Velas_dense64> tb(6);
  FrameGen gen(60, 64);
  struct Bad {
    const char* what;
    int w, h, disp_num, grid_size, radius, median;
  };
  const Bad bad[] = {{"W below window", 4, 20, 64, 20, 4, 3},    {"H below window", 30, 4, 64, 20, 4, 0},
                     {"W above max", 513, 20, 64, 20, 4, 3},     {"H above max", 30, 512, 64, 20, 4, 3},
                     {"DISP_NUM < 16", 30, 20, 15, 20, 4, 3},    {"DISP_NUM > D", 30, 20, 65, 20, 4, 3},
                     {"GRID_SIZE < 4", 30, 20, 64, 3, 4, 3},     {"GRID_SIZE > 64", 30, 20, 64, 65, 4, 0},
                     {"PLANE_RADIUS > 7", 30, 20, 64, 20, 8, 3}, {"65 cells > MaxGridCols", 257, 20, 64, 4, 4, 3},
                     {"MEDIAN 1", 30, 20, 64, 20, 4, 1},         {"MEDIAN 5", 30, 20, 64, 20, 4, 5}};
  for (const Bad& b : bad) {
    INFO(b.what);
    DenseParams p;
    p.disp_num = b.disp_num;
    p.grid_size = b.grid_size;
    p.plane_radius = b.radius;
    p.median = b.median;
    tb.configure(b.w, b.h, p);
    tb.write(r::REG_CTRL, r::CTRL_START);
    tb.sim().step(50);
    CHECK(tb.read(r::REG_STATUS) == r::STATUS_ERR_CONFIG);
    CHECK(tb.model().m_axis_disp_tvalid == 0);
    CHECK(tb.model().s_axis_grid_tready == 0);
    tb.write(r::REG_STATUS, r::STATUS_W1C_MASK);
  }
  // The limits themselves are accepted: 64 cells of 4 columns, the smallest
  // frame, DISP_NUM = D with PLANE_RADIUS 7. Then an ordinary frame.
  DenseFrame f = gen.random_frame(256, 6, kMaxGridCols64);
  f.params.grid_size = 4;
  f.grid = gen.random_grid(256, 6, 4);
  check_frame(tb, f);
  DenseFrame g = gen.random_frame(5, 5, kMaxGridCols64);
  g.params.disp_num = 64;
  g.params.plane_radius = 7;
  check_frame(tb, g);
  check_frame(tb, gen.random_frame(40, 16, kMaxGridCols64));
}

// Sub-pixel refinement and the median off: the words are SPEC §9's 16 dL (the
// model's dense_oracle test shows that this model path is the literal SPEC),
// and the frame takes exactly the cycles it took before the two stages.
TEST_CASE("elas_dense D=64: SUBPIXEL_EN = 0, MEDIAN = 0 give integer words as before", "[dense]") {
  DenseBench<Velas_dense64> tb(12);
  FrameGen gen(120, 64);
  for (int i = 0; i < 6; ++i) {
    DenseFrame f = gen.random_frame(gen.uniform(20, 80), gen.uniform(6, 24), kMaxGridCols64);
    f.params.subpixel_en = false;
    f.params.median = 0;
    tb.set_rates(1, 1, 1);
    const auto want = reference_disp(f);
    const DenseRun got = tb.run(f);
    INFO(describe(f));
    REQUIRE(got.disp == want);
    for (auto v : got.disp) REQUIRE((v == kDispInvalid || v % 16 == 0));
    // W*H + rd*W + rd + Sr + 3 cycles, Sr = Se + D + 1, Se = 10 (Wd 5): docs/rtl-dense.md
    CHECK(got.cycles == static_cast<std::uint32_t>(f.width * f.height + 2 * f.width + 2 + (10 + 64 + 1) + 3));
    // Both stages on: the words of the model, the median's output W + 12 steps later.
    f.params.subpixel_en = true;
    f.params.median = 3;
    const DenseRun on = tb.run(f);
    REQUIRE(on.disp == reference_disp(f));
    CHECK(on.cycles == got.cycles + static_cast<std::uint32_t>(f.width) + 12);
  }
}

TEST_CASE("elas_dense D=64: synthetic scene with the reference pipeline's prior and masks", "[dense]") {
  DenseBench<Velas_dense64> tb(7);
  const SynthScene s = make_synth_scene(160, 96, 11);
  const DenseFrame f = pipeline_frame(s.left, s.right, std::max(16, std::min(64, s.max_disparity + 4)), 64);
  tb.set_rates(0.9, 0.5, 0.8);
  check_frame(tb, f);
}

#ifdef ELAS_DENSE_REAL_IMAGES
TEST_CASE("elas_dense: Middlebury pairs with the reference pipeline's prior and masks", "[dense][real]") {
  const std::string root = ELAS_SHARED_DIR "/datasets/";
  {
    DenseBench<Velas_dense64> tb(8);
    const ImageU8 l = read_gray(root + "middlebury2001_tsukuba/im3.png");
    const ImageU8 rr = read_gray(root + "middlebury2001_tsukuba/im4.png");
    check_frame(tb, pipeline_frame(l, rr, 16, 64));
    const ImageU8 vl = read_gray(root + "middlebury2001_venus/im2.png");
    const ImageU8 vr = read_gray(root + "middlebury2001_venus/im6.png");
    check_frame(tb, pipeline_frame(vl, vr, 32, 64));
  }
  {
    DenseBench<Velas_dense128> tb(9);
    const ImageU8 l = read_gray(root + "middlebury2003_cones/im2.png");
    const ImageU8 rr = read_gray(root + "middlebury2003_cones/im6.png");
    tb.set_rates(1, 1, 0.9);
    check_frame(tb, pipeline_frame(l, rr, 64, 128));
  }
}
#endif

TEST_CASE("elas_dense D=128: random frames back to back, bit-exact", "[dense]") {
  DenseBench<Velas_dense128> tb(10);
  FrameGen gen(100, 128);
  for (int i = 0; i < 6; ++i) {
    const DenseFrame f = gen.random_frame(gen.uniform(130, 200), gen.uniform(6, 16), kMaxGridCols128);
    tb.set_rates(i % 2 ? 0.7 : 1, i % 2 ? 0.3 : 1, i % 2 ? 0.6 : 1);
    check_frame(tb, f);
  }
  // Cycle bound at D = 128, full rate.
  tb.set_rates(1, 1, 1);
  const DenseFrame f = gen.random_frame(256, 10, kMaxGridCols128);
  const auto want = reference_disp(f);
  const DenseRun got = tb.run(f);
  REQUIRE(got.disp == want);
  CHECK(got.cycles <= static_cast<std::uint32_t>(256 * 10 + 4 * 256 + 128 + 64));
  CHECK(got.in_stalls == 0);
}

TEST_CASE("elas_dense D=64: a reset (system or CTRL.SOFT_RESET) in the middle of a frame recovers", "[dense][reset]") {
  for (const bool soft : {false, true}) {
    DenseBench<Velas_dense64> tb(soft ? 12 : 13);
    FrameGen gen(soft ? 120 : 121, 64);
    for (int cut : {40, 600, 2000}) {
      INFO((soft ? "SOFT_RESET" : "rst_ni") << " after " << cut << " cycles");
      const DenseFrame f = gen.random_frame(60, 40, kMaxGridCols64);
      tb.configure(f.width, f.height, f.params);
      for (auto w : f.fb.words) tb.pix().push(w, false);
      for (auto g : f.grid.beats()) tb.grid().push(g, false);
      tb.write(r::REG_CTRL, r::CTRL_START);
      tb.sim().step(static_cast<std::uint64_t>(cut));
      tb.pix().clear();  // the DMAs are reset too
      tb.grid().clear();
      if (soft) {
        // Everything but the AXI-Lite front end, which answers throughout.
        tb.write(r::REG_CTRL, r::CTRL_SOFT_RESET);
        REQUIRE(tb.read(r::REG_ID) == r::ID_DENSE);
      } else {
        tb.sim().reset();
      }
      tb.sim().run_until([&] { return (tb.read(r::REG_STATUS) & r::STATUS_BUSY) == 0; }, 2000, "BUSY low after reset");
      tb.out().clear();  // a partial output frame
      CHECK(tb.read(r::REG_STATUS) == 0);
      CHECK(tb.read(r::REG_WIDTH) == 0);  // registers back to their reset values
      CHECK(tb.read(r::REG_PLANE_RADIUS) == 4);
      check_frame(tb, gen.random_frame(33, 21, kMaxGridCols64));
    }
  }
}

TEST_CASE("elas_dense: the first frame after reset is exact at narrow widths, with random power-up state", "[dense][reset]") {
  // Random initial values in every un-reset flop and RAM (Verilator's
  // --x-initial unique with randReset 2): stale pipeline contents must
  // never reach the output, and no real pixel may be masked.
  Verilated::randReset(2);
  for (int seed = 1; seed <= 3; ++seed) {
    Verilated::randSeed(seed);
    for (int w : {5, 7, 12, 24, 40, 64, 70}) {
      INFO("seed " << seed << ", width " << w);
      {
        DenseBench<Velas_dense128> tb(static_cast<std::uint64_t>(seed));
        FrameGen gen(static_cast<std::uint64_t>(seed * 1000 + w), 128);
        check_frame(tb, gen.random_frame(w, 9, kMaxGridCols128));
      }
      {
        DenseBench<Velas_dense64> tb(static_cast<std::uint64_t>(seed));
        FrameGen gen(static_cast<std::uint64_t>(seed * 1000 + w + 1), 64);
        check_frame(tb, gen.random_frame(w, 9, kMaxGridCols64));
      }
    }
  }
  Verilated::randReset(0);
}

// ---- D = 256: the largest NumDisp (SPEC §10), as it fits one pair on the
// XC7Z045: the first adder level of lanes 0..191 in LUTs, of lanes 192..255
// in DSP slices (LutLanes = 192; docs/hardware-resources.md). MaxWidth 2048,
// MaxGridCols 512.

TEST_CASE("elas_dense D=256: registers, random frames back to back, cycle bound", "[dense][d256]") {
  DenseBench<Velas_dense256> tb(20);
  REQUIRE(tb.read(r::REG_NUM_DISP) == 256);
  FrameGen gen(200, 256);
  for (int i = 0; i < 4; ++i) {
    // widths past D, so that lanes 128..255 see real candidates
    const DenseFrame f = gen.random_frame(gen.uniform(260, 330), gen.uniform(6, 10), kMaxGridCols128);
    tb.set_rates(i % 2 ? 0.7 : 1, i % 2 ? 0.3 : 1, i % 2 ? 0.6 : 1);
    check_frame(tb, f);
  }
  // DISP_NUM = 256 with a prior everywhere and full masks: every lane competes.
  DenseFrame f = gen.random_frame(300, 8, kMaxGridCols128);
  f.params.disp_num = 256;
  f.grid = GridMasks(f.width, f.height, f.params.grid_size, 256);
  for (int gy = 0; gy < f.grid.rows(); ++gy)
    for (int gx = 0; gx < f.grid.cols(); ++gx)
      for (int d = 0; d < 256; d += 3) f.grid.set(gx, gy, d);
  tb.set_rates(1, 1, 1);
  check_frame(tb, f);
  const DenseRun got = tb.run(gen.random_frame(512, 8, kMaxGridCols128));
  CHECK(got.cycles <= static_cast<std::uint32_t>(512 * 8 + 4 * 512 + 256 + 64));
  CHECK(got.in_stalls == 0);
}

#ifdef ELAS_DENSE_REAL_IMAGES
TEST_CASE("elas_dense D=256: Middlebury cones at DISP_NUM 256 with the reference pipeline's prior and masks",
          "[dense][d256][real]") {
  const std::string root = ELAS_SHARED_DIR "/datasets/";
  DenseBench<Velas_dense256> tb(21);
  const ImageU8 l = read_gray(root + "middlebury2003_cones/im2.png");
  const ImageU8 rr = read_gray(root + "middlebury2003_cones/im6.png");
  tb.set_rates(1, 1, 0.9);
  check_frame(tb, pipeline_frame(l, rr, 256, 256));
}
#endif
