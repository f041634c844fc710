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
#include "power_up.hpp"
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
  INFO(first_diff(got.beats, want, f.width));
  REQUIRE(got.beats == want);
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
  in.triangulate = [](const std::vector<SupportPoint>& pts, std::vector<Triangle>& out) { delaunay_triangulate(pts, out); };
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

TEST_CASE("elas_dense registers: identity, parameters, defaults, W1C, with AW/W skew and B/R back-pressure", "[dense][regs]") {
  DenseBench<Velas_dense64> tb(1);
  // W before, with or after AW; BREADY / RREADY low half the time.
  tb.axil().set_timing(skewed_axil_timing(4));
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
  CHECK(tb.axil().response_stalls() > 20);  // the back-pressure happened
  CHECK(tb.axil().violations().empty());
}

TEST_CASE("elas_dense D=64: random frames back to back, bit-exact", "[dense][frames]") {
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

TEST_CASE("elas_dense D=64: START while busy is queued and takes the new registers", "[dense][b2b]") {
  DenseBench<Velas_dense64> tb(11);
  FrameGen gen(110, 64);
  const DenseFrame a = gen.random_frame(60, 20, kMaxGridCols64);
  const DenseFrame b = gen.random_frame(33, 14, kMaxGridCols64);
  for (const DenseFrame* f : {&a, &b}) {
    for (const auto& x : frame_beats(f->fb.words)) tb.pix().push(x.data, x.last);
    for (const auto& x : frame_beats(f->grid.beats())) tb.grid().push(x.data, x.last);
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
  tb.check_monitors();
}

TEST_CASE("elas_dense D=64: throughput and cycle bound without stalls", "[dense][perf]") {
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
    REQUIRE(got.beats == want);
    const int w = f.width, n = f.width * f.height, rd = 2, d = 64;
    CHECK(got.cycles <= static_cast<std::uint32_t>(n + (rd + 2) * w + d + 64));
    CHECK(got.cycles >= static_cast<std::uint32_t>(n));
    CHECK(got.in_stalls == 0);
    CHECK(got.out_stalls == 0);
  }
}

TEST_CASE("elas_dense D=64: WIDTH = MaxWidth, HEIGHT = MaxHeight, bit-exact", "[dense][sizes]") {
  // Every line-buffer and grid-buffer address is written 511 times and the
  // row counters reach their largest value.
  DenseBench<Velas_dense64> tb(14);
  FrameGen gen(140, 64);
  DenseFrame f = gen.random_frame(512, 511, kMaxGridCols64);
  f.params.median = 3;
  tb.set_rates(0.95, 0.9, 0.95);
  check_frame(tb, f);
  CHECK(tb.read(r::REG_FRAMES) == 1);
}

TEST_CASE("elas_dense D=64: back-pressure on each stream alone", "[dense][backpressure]") {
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

TEST_CASE("elas_dense D=64: bad frames set their bit, still emit W*H beats, next frame exact", "[dense][bad]") {
  DenseBench<Velas_dense64> tb(5);
  FrameGen gen(50, 64);
  for (int round = 0; round < 2; ++round) {
    tb.set_rates(round ? 0.6 : 1, round ? 0.5 : 1, round ? 0.7 : 1);
    for (int kind = FrameGen::kShortPix; kind < FrameGen::kStreamKinds; ++kind) {
      const DenseFrame f = gen.random_frame(gen.uniform(20, 60), gen.uniform(8, 24), kMaxGridCols64);
      const FrameGen::Streams st = gen.streams(f, kind);
      INFO("kind " << kind << " " << describe(f));
      const auto want = reference_disp(st.expect);
      const DenseRun got = tb.run(f.width, f.height, f.params, st.pix, st.grid);
      INFO(first_diff(got.beats, want, f.width));
      REQUIRE(got.beats == want);
      CHECK(got.status == st.status);
      // The next frame is exact.
      check_frame(tb, gen.random_frame(gen.uniform(10, 50), gen.uniform(6, 20), kMaxGridCols64));
    }
  }
}

TEST_CASE("elas_dense D=64: invalid configurations are refused", "[dense][bad]") {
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
TEST_CASE("elas_dense D=64: SUBPIXEL_EN = 0, MEDIAN = 0 give integer words as before", "[dense][params][perf]") {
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
    REQUIRE(got.beats == want);
    for (auto v : got.beats) REQUIRE((v == kDispInvalid || v % 16 == 0));
    // W*H + rd*W + rd + Sr + 3 cycles, Sr = Se + D + 1, Se = 10 (Wd 5): docs/rtl-dense.md
    CHECK(got.cycles == static_cast<std::uint32_t>(f.width * f.height + 2 * f.width + 2 + (10 + 64 + 1) + 3));
    // Both stages on: the words of the model, the median's output W + 12 steps later.
    f.params.subpixel_en = true;
    f.params.median = 3;
    const DenseRun on = tb.run(f);
    REQUIRE(on.beats == reference_disp(f));
    CHECK(on.cycles == got.cycles + static_cast<std::uint32_t>(f.width) + 12);
  }
}

TEST_CASE("elas_dense D=64: synthetic scene with the reference pipeline's prior and masks", "[dense][frames]") {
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

TEST_CASE("elas_dense D=128: random frames back to back, bit-exact", "[dense][frames][perf]") {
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
  REQUIRE(got.beats == want);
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
      tb.abort_frame(soft);
      // CTRL.SOFT_RESET resets everything but the AXI-Lite front end.
      REQUIRE(tb.read(r::REG_ID) == r::ID_DENSE);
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
  elas::verif::RandomPowerUp power_up;
  for (int seed = 1; seed <= 3; ++seed) {
    power_up.seed(seed);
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
}

// ---- D = 256: the largest NumDisp (SPEC §10), as it fits one pair on the
// XC7Z045: the first adder level of lanes 0..191 in LUTs, of lanes 192..255
// in DSP slices (LutLanes = 192; docs/hardware-resources.md). MaxWidth 2048,
// MaxGridCols 512.

TEST_CASE("elas_dense D=256: registers, random frames back to back, cycle bound", "[dense][frames]") {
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
          "[dense][frames][real]") {
  const std::string root = ELAS_SHARED_DIR "/datasets/";
  DenseBench<Velas_dense256> tb(21);
  const ImageU8 l = read_gray(root + "middlebury2003_cones/im2.png");
  const ImageU8 rr = read_gray(root + "middlebury2003_cones/im6.png");
  tb.set_rates(1, 1, 0.9);
  check_frame(tb, pipeline_frame(l, rr, 256, 256));
}
#endif

// ---- random stress ----------------------------------------------------------

namespace {

struct StressCounts {
  int frames = 0, bad_streams = 0, refused = 0, resets = 0;
  long long valid_pixels = 0;
};

// A START the D = 64 build must refuse (SPEC §10): one register out of range.
void make_invalid(FrameGen& gen, int& w, int& h, DenseParams& p) {
  switch (gen.uniform(0, 7)) {
    case 0: w = gen.uniform(0, 4); break;
    case 1: w = gen.uniform(513, 4095); break;
    case 2: h = gen.uniform(0, 4); break;
    case 3: h = gen.uniform(512, 4095); break;
    case 4: p.disp_num = gen.coin(0.5) ? gen.uniform(0, 15) : gen.uniform(65, 255); break;
    case 5: p.grid_size = gen.coin(0.5) ? gen.uniform(0, 3) : gen.uniform(65, 255); break;
    case 6: p.plane_radius = 8; break;
    default: p.median = gen.coin(0.5) ? 1 : gen.uniform(4, 255); break;
  }
}

// `frames` random frames back to back on one D = 64 core: random sizes
// (WIDTH = MaxWidth among them), random registers, independent duty cycles
// on the three streams, random AXI-Lite timing, one frame in eight bad
// (short/long pixel or grid stream, or refused at START) and one in 24 cut
// by a reset (rst_ni or CTRL.SOFT_RESET). Every output beat, STATUS and
// POINTS / FRAMES checked.
StressCounts dense_stress(int frames, std::uint64_t seed) {
  namespace rm = elas::regmap;
  DenseBench<Velas_dense64> tb(seed);
  FrameGen gen(seed * 7 + 1, 64);
  const double rates[] = {1.0, 1.0, 0.9, 0.7, 0.5, 0.3};
  StressCounts n;
  std::uint32_t done = 0;  // FRAMES so far
  for (int f = 0; f < frames; ++f) {
    tb.set_rates(rates[gen.uniform(0, 5)], rates[gen.uniform(0, 5)] / (gen.coin(0.2) ? 5 : 1), rates[gen.uniform(0, 5)]);
    tb.axil().set_timing(gen.coin(0.5) ? AxilTiming{} : skewed_axil_timing(seed * 1000003 + static_cast<std::uint64_t>(f)));
    const bool wide = gen.uniform(0, 31) == 0;
    int w = wide ? 512 : gen.uniform(5, 72), h = wide ? gen.uniform(5, 8) : gen.uniform(5, gen.coin(0.1) ? 40 : 20);
    DenseFrame fr = gen.random_frame(w, h, kMaxGridCols64);
    const int pick = gen.uniform(0, 23);  // 0..2 bad streams, 3 refused, 4 reset mid-frame, else well-formed
    const int kind = pick <= 2 ? gen.uniform(FrameGen::kShortPix, FrameGen::kStreamKinds - 1) : FrameGen::kGood;
    INFO("stress frame " << f << " (seed " << seed << "): " << describe(fr) << ", stream kind " << kind
                         << (pick == 3 ? ", refused" : ""));
    if (pick == 4) {  // rst_ni or CTRL.SOFT_RESET somewhere in the frame: registers and counters reset
      tb.configure(w, h, fr.params);
      for (auto x : fr.fb.words) tb.pix().push(x, false);
      for (auto x : fr.grid.beats()) tb.grid().push(x, false);
      tb.write(rm::REG_CTRL, rm::CTRL_START);
      tb.sim().step(static_cast<std::uint64_t>(gen.uniform(0, w * h + 200)));
      tb.abort_frame(gen.coin(0.5));
      REQUIRE(tb.read(rm::REG_STATUS) == 0);
      REQUIRE(tb.read(rm::REG_FRAMES) == 0);
      done = 0;
      ++n.resets;
    } else if (pick == 3) {
      DenseParams p = fr.params;
      make_invalid(gen, w, h, p);
      tb.configure(w, h, p);
      tb.write(rm::REG_CTRL, rm::CTRL_START);
      tb.sim().step(20);
      REQUIRE(tb.read(rm::REG_STATUS) == rm::STATUS_ERR_CONFIG);
      REQUIRE(tb.read(rm::REG_FRAMES) == done);
      // (s_axis_pix_tready may be high: the input skid buffer takes beats
      // ahead of START, as for a frame whose pixels wait for it.)
      REQUIRE(tb.model().s_axis_grid_tready == 0);
      REQUIRE(tb.model().m_axis_disp_tvalid == 0);
      REQUIRE(tb.out().beats().empty());
      tb.write(rm::REG_STATUS, rm::STATUS_W1C_MASK);
      ++n.refused;
    } else {
      const FrameGen::Streams st = gen.streams(fr, kind);
      const auto want = reference_disp(st.expect);
      const DenseRun got = tb.run(w, h, fr.params, st.pix, st.grid);
      INFO(first_diff(got.beats, want, w));
      REQUIRE(got.beats == want);
      REQUIRE(got.status == st.status);
      REQUIRE(got.points == static_cast<std::uint32_t>(valid_count(want)));
      REQUIRE(got.frames == ++done);
      REQUIRE(got.cycles >= static_cast<std::uint32_t>(w * h));
      // Extra beats of a long stream are dropped up to TLAST.
      tb.sim().run_until([&] { return tb.pix().idle() && tb.grid().idle(); }, 20000, "drop of the extra beats");
      n.bad_streams += kind != FrameGen::kGood;
      n.valid_pixels += got.points;
    }
    ++n.frames;
  }
  return n;
}

}  // namespace

TEST_CASE("elas_dense D=64: 1,000 random frames, duty cycles, AXI-Lite skew, bad frames mixed in", "[dense][stress]") {
  const StressCounts n = dense_stress(1000, 31);
  CHECK(n.frames == 1000);
  CHECK(n.bad_streams > 60);  // the mix really has bad frames
  CHECK(n.refused > 20);
  CHECK(n.resets > 20);
  CHECK(n.valid_pixels > 100000);
}

TEST_CASE("elas_dense D=64: 20,000 random frames, duty cycles, AXI-Lite skew, bad frames mixed in",
          "[dense][stress][long]") {
  const StressCounts n = dense_stress(20000, 37);
  CHECK(n.frames == 20000);
  CHECK(n.bad_streams > 1200);
  CHECK(n.refused > 400);
  CHECK(n.resets > 400);
}
