// The Vivado wrappers (rtl/wrap/*_wrap.v) around the SystemVerilog cores,
// verilated with non-default parameters: every parameter reaches its core
// (the read-only synthesis registers), and pixels, records, disparities,
// grid masks, registers, TKEEP and the interrupt pass through — frames are
// bit-exact with the reference model, also under TVALID gaps and TREADY
// back-pressure.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "Vdense_wrap.h"
#include "Vsupport_wrap.h"
#include "dense_bench.hpp"
#include "support_tb.hpp"

using namespace elas;
using namespace elas::verif;
namespace r = elas::regmap;

namespace {

// The -G parameters of verif/wrap/CMakeLists.txt.
constexpr int kSupMaxWidth = 64, kSupMaxHeight = 40, kSupD = 32, kSupWindow = 7, kSupIncon = 3, kSupRedun = 5;
constexpr int kDenMaxWidth = 128, kDenMaxHeight = 50, kDenD = 32, kDenWindow = 3, kDenGridCols = 20, kDenRadius = 5;

SynthParams support_synth() {
  SynthParams s;
  s.max_width = kSupMaxWidth;
  s.max_height = kSupMaxHeight;
  s.num_disp = kSupD;
  s.incon_win = kSupIncon;
  s.redun_dist_max = kSupRedun;
  return s;
}

// Random texture; the right image is the left one shifted by a few
// region-wise disparities, so that the support stage finds points.
FrameBuffer textured(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  ImageU8 left(w, h), right(w, h);
  for (auto& p : left.px) p = static_cast<std::uint8_t>(rng() % 256);
  for (auto& p : right.px) p = static_cast<std::uint8_t>(rng() % 256);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = 2 + ((x / 9 + y / 5) % 3) * 5;
      if (x - d >= 0) right.at(x - d, y) = left.at(x, y);
    }
  return make_frame_buffer(left, right);
}

}  // namespace

TEST_CASE("elas_support_wrap: every parameter reaches the core", "[wrap][support][regs]") {
  SupportBench<Vsupport_wrap> tb;
  CHECK(tb.read(r::REG_ID) == r::ID_SUPPORT);
  CHECK(tb.read(r::REG_VERSION) == r::VERSION);
  CHECK(tb.read(r::REG_MAX_WIDTH) == kSupMaxWidth);
  CHECK(tb.read(r::REG_MAX_HEIGHT) == kSupMaxHeight);
  CHECK(tb.read(r::REG_NUM_DISP) == kSupD);
  CHECK(tb.read(r::REG_WINDOW) == kSupWindow);
  CHECK(tb.read(r::REG_PARAM_A) == kSupIncon);
  CHECK(tb.read(r::REG_PARAM_B) == kSupRedun);
  CHECK(tb.read(r::REG_DISP_NUM) == kSupD);  // reset value: D
}

TEST_CASE("elas_support_wrap: frames bit-exact through the wrapper, TKEEP and the interrupt", "[wrap][support][frames]") {
  const SynthParams s = support_synth();
  SupportParams p;
  p.window = kSupWindow;
  p.disp_num = kSupD;
  p.redun_dist = 2;  // a run-time register that needs RedunDistMax >= 2
  for (const double rate : {1.0, 0.6}) {
    SupportBench<Vsupport_wrap> tb(7, rate, rate);
    tb.write(r::REG_IRQ_EN, r::STATUS_DONE);
    std::size_t points = 0;
    for (int i = 0; i < 3; ++i) {
      const int w = i == 0 ? kSupMaxWidth : 20 + 9 * i, h = i == 0 ? kSupMaxHeight : 12 + 5 * i;
      INFO(w << "x" << h << " rate " << rate);
      const FrameBuffer fb = textured(w, h, 11 + i);
      const std::vector<std::uint32_t> want = expected_records(fb, p, s);
      CHECK(tb.model().irq_o == 0);
      // Not run(): the interrupt is checked before STATUS is cleared.
      tb.configure(fb.width, fb.height, p);
      tb.start();
      tb.src().push_frame(fb.words);
      REQUIRE(tb.wait_frame(100ull * w * h + 100000) == want);  // monitors checked
      points += want.size() - 1;
      CHECK(tb.model().m_axis_sup_tkeep == 0xF);
      tb.sim().step(4);
      CHECK((tb.status() & r::STATUS_DONE) != 0);
      CHECK(tb.model().irq_o == 1);
      tb.clear_status();
      tb.sim().step(2);
      CHECK(tb.model().irq_o == 0);
      CHECK(tb.read(r::REG_FRAMES) == static_cast<std::uint32_t>(i + 1));
    }
    CHECK(points > 30);  // the frames exercise the record path, not only the trailer
  }
}

TEST_CASE("elas_dense_wrap: every parameter reaches the core", "[wrap][dense][regs]") {
  DenseBench<Vdense_wrap> tb(3);
  CHECK(tb.read(r::REG_ID) == r::ID_DENSE);
  CHECK(tb.read(r::REG_VERSION) == r::VERSION);
  CHECK(tb.read(r::REG_MAX_WIDTH) == kDenMaxWidth);
  CHECK(tb.read(r::REG_MAX_HEIGHT) == kDenMaxHeight);
  CHECK(tb.read(r::REG_NUM_DISP) == kDenD);
  CHECK(tb.read(r::REG_WINDOW) == kDenWindow);
  CHECK(tb.read(r::REG_PARAM_A) == kDenGridCols);
  CHECK(tb.read(r::REG_PARAM_B) == kDenRadius);
  // the default penalties follow DenseWindow (SPEC §9)
  const PenaltyTable def = default_penalties(kDenWindow);
  CHECK(tb.read(r::REG_PEN_OUT) == static_cast<std::uint32_t>(def.pen_out));
  for (int i = 0; i < 8; ++i) CHECK(tb.read(r::REG_PEN0 + 4u * i) == static_cast<std::uint32_t>(def.pen[i]));
}

TEST_CASE("elas_dense_wrap: frames bit-exact through the wrapper, TKEEP and the interrupt", "[wrap][dense][frames]") {
  DenseBench<Vdense_wrap> tb(5);
  FrameGen gen(9, kDenD);
  tb.write(r::REG_IRQ_EN, r::STATUS_DONE);
  for (int i = 0; i < 6; ++i) {
    const int w = i == 0 ? kDenMaxWidth : gen.uniform(kDenWindow, 80), h = i == 0 ? kDenMaxHeight : gen.uniform(kDenWindow, 30);
    DenseFrame f = gen.random_frame(w, h, kDenGridCols);
    f.params.window = kDenWindow;
    f.params.plane_radius = std::min(f.params.plane_radius, kDenRadius);
    if (i % 2) tb.set_rates(0.7, 0.5, 0.6);
    else tb.set_rates(1, 1, 1);
    INFO(w << "x" << h << " G " << f.params.grid_size);
    const std::vector<std::uint16_t> want = reference_disp(f);
    tb.configure(f.width, f.height, f.params);
    for (const auto& b : frame_beats(f.fb.words)) tb.pix().push(b.data, b.last);
    for (const auto& b : frame_beats(f.grid.beats())) tb.grid().push(b.data, b.last);
    CHECK(tb.model().irq_o == 0);
    tb.write(r::REG_CTRL, r::CTRL_START);
    tb.sim().run_until([&] { return tb.out().has_frame(); }, 60ull * w * h + 200000, "dense output frame");
    REQUIRE(tb.out().take_frame() == want);
    CHECK(tb.out().violations().empty());
    CHECK(tb.model().m_axis_disp_tkeep == 0x3);
    tb.sim().run_until([&] { return (tb.read(r::REG_STATUS) & r::STATUS_BUSY) == 0; }, 1000, "BUSY low");
    CHECK(tb.read(r::REG_STATUS) == r::STATUS_DONE);
    CHECK(tb.model().irq_o == 1);
    tb.write(r::REG_STATUS, r::STATUS_W1C_MASK);
    tb.sim().step(2);
    CHECK(tb.model().irq_o == 0);
  }
}
