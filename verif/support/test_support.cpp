// elas_support (verilated) against the reference model's F1..F4, beat by
// beat: random and synthetic frames of many sizes, run-time parameters (the
// support left-right check on, off and at thresholds 0/1/2 among them),
// TVALID gaps and TREADY back-pressure, back-to-back frames, bad frames,
// reset in the middle of a frame, registers, counters and the interrupt;
// random frames and a real pair in a D = 256 build (the last section).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "Vsupport128.h"
#include "Vsupport16.h"
#include "Vsupport256.h"
#include "Vsupport64.h"
#include "elas/synth_scene.hpp"
#include "power_up.hpp"
#include "support_tb.hpp"

using namespace elas::verif;
namespace r = elas::regmap;

namespace {

// D = 64 model: MaxWidth 128, MaxHeight 128. D = 128 model: the defaults.
elas::SynthParams synth_of(int d, int max_w, int max_h) {
  elas::SynthParams s;
  s.num_disp = d;
  s.max_width = max_w;
  s.max_height = max_h;
  return s;
}
const elas::SynthParams kSynth64 = synth_of(64, 128, 128);
const elas::SynthParams kSynth128 = synth_of(128, 2048, 2047);
const elas::SynthParams kSynth256 = synth_of(256, 2048, 2047);

elas::SupportParams params_for(int d) {
  elas::SupportParams p;
  p.disp_num = d;
  return p;
}

// Random texture (with flat patches); the right image holds the left one
// shifted by a disparity that changes by region, plus noise, so that there
// are many matches and some ambiguous pixels.
elas::FrameBuffer textured_frame(int w, int h, std::uint32_t seed, int dmax) {
  std::mt19937 rng(seed);
  elas::ImageU8 left(w, h), right(w, h);
  for (auto& p : left.px) p = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() % 8 : rng() % 256);
  for (auto& p : right.px) p = static_cast<std::uint8_t>(rng() % 256);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int d = ((x / 11 + y / 7) % 4) * (dmax / 4) + static_cast<int>(seed % 3);
      if (x - d >= 0) right.at(x - d, y) = rng() % 16 == 0 ? static_cast<std::uint8_t>(rng() % 256) : left.at(x, y);
    }
  return elas::make_frame_buffer(left, right);
}

// make_synth_scene needs 32x32 at least: smaller frames are crops.
elas::FrameBuffer synth_frame(int w, int h, std::uint32_t seed) {
  const elas::SynthScene sc = elas::make_synth_scene(std::max(w, 32), std::max(h, 32), seed);
  elas::ImageU8 l(w, h), rt(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      l.at(x, y) = sc.left.at(x, y);
      rt.at(x, y) = sc.right.at(x, y);
    }
  return elas::make_frame_buffer(l, rt);
}

// One frame through SupportBench::run: the records beat for beat, DONE
// alone in STATUS, POINTS = the records (the monitors are checked by run).
template <class M>
SupportRun check_frame(SupportBench<M>& tb, const elas::FrameBuffer& fb, const elas::SupportParams& p,
                       const elas::SynthParams& s) {
  const std::vector<std::uint32_t> want = expected_records(fb, p, s);
  const SupportRun got = tb.run(fb, p);
  INFO("frame " << fb.width << "x" << fb.height << ", " << want.size() - 1 << " expected records");
  REQUIRE(got.beats.size() == want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    INFO("beat " << i);
    REQUIRE(got.beats[i] == want[i]);
  }
  CHECK(got.status == r::STATUS_DONE);
  CHECK(got.points == want.size() - 1);
  return got;
}

}  // namespace

TEST_CASE("support D=64: registers read back over AXI-Lite, AW/W skew and B/R back-pressure", "[support][regs]") {
  SupportBench<Vsupport64> tb;
  // W before, with or after AW; BREADY / RREADY low half the time.
  tb.axil().set_timing(skewed_axil_timing(3));
  REQUIRE(tb.read(r::REG_ID) == r::ID_SUPPORT);
  REQUIRE(tb.read(r::REG_VERSION) == r::VERSION);
  REQUIRE(tb.read(r::REG_MAX_WIDTH) == 128);
  REQUIRE(tb.read(r::REG_MAX_HEIGHT) == 128);
  REQUIRE(tb.read(r::REG_NUM_DISP) == 64);
  REQUIRE(tb.read(r::REG_WINDOW) == 9);
  REQUIRE(tb.read(r::REG_PARAM_A) == 4);
  REQUIRE(tb.read(r::REG_PARAM_B) == 8);
  // SPEC §11 defaults
  REQUIRE(tb.read(r::REG_DISP_NUM) == 64);
  REQUIRE(tb.read(r::REG_MIN_CANDIDATES) == 10);
  REQUIRE(tb.read(r::REG_M2_EXCL) == 1);
  REQUIRE(tb.read(r::REG_RATIO) == 205);
  REQUIRE(tb.read(r::REG_INCON_THRESH) == 1);
  REQUIRE(tb.read(r::REG_MIN_SUPPORT) == 12);
  REQUIRE(tb.read(r::REG_REDUN_DIST) == 0);
  REQUIRE(tb.read(r::REG_REDUN_THRESH) == 0);
  REQUIRE(tb.read(r::REG_SUPPORT_LR_EN) == 1);
  REQUIRE(tb.read(r::REG_SUPPORT_LR_THRESH) == 1);
  REQUIRE(tb.read(r::REG_STATUS) == 0);
  REQUIRE(tb.read(r::REG_FRAMES) == 0);
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> rw = {
      {r::REG_WIDTH, 77},        {r::REG_HEIGHT, 33},      {r::REG_DISP_NUM, 40},      {r::REG_MIN_CANDIDATES, 7},
      {r::REG_M2_EXCL, 2},       {r::REG_RATIO, 0},        {r::REG_INCON_THRESH, 200}, {r::REG_MIN_SUPPORT, 81},
      {r::REG_REDUN_DIST, 5},    {r::REG_REDUN_THRESH, 9}, {r::REG_IRQ_EN, 0x7E},
      {r::REG_SUPPORT_LR_EN, 0}, {r::REG_SUPPORT_LR_THRESH, 200}};
  for (const auto& [a, v] : rw) tb.write(a, v);
  for (const auto& [a, v] : rw) {
    INFO("register 0x" << std::hex << a);
    REQUIRE(tb.read(a) == v);
  }
  tb.write(r::REG_ID, 0);  // read-only
  REQUIRE(tb.read(r::REG_ID) == r::ID_SUPPORT);
  tb.write(r::REG_SUPPORT_LR_EN, 0xFFFFFFFFu);  // one bit stored
  REQUIRE(tb.read(r::REG_SUPPORT_LR_EN) == 1);
  tb.write(r::REG_SUPPORT_LR_THRESH, 0x1FFu);  // eight bits stored
  REQUIRE(tb.read(r::REG_SUPPORT_LR_THRESH) == 0xFF);
  // STATUS is W1C: a refused START sets ERR_CONFIG, writing other bits keeps it.
  tb.write(r::REG_WIDTH, 3);
  tb.start();
  REQUIRE(tb.wait_frame(1000) == std::vector<std::uint32_t>{elas::make_trailer(0)});
  REQUIRE(tb.status() == r::STATUS_ERR_CONFIG);
  tb.write(r::REG_STATUS, r::STATUS_DONE);
  REQUIRE(tb.status() == r::STATUS_ERR_CONFIG);
  tb.write(r::REG_STATUS, r::STATUS_ERR_CONFIG);
  REQUIRE(tb.status() == 0);
  REQUIRE(tb.axil().response_stalls() > 20);  // the back-pressure happened
  REQUIRE(tb.axil().violations().empty());
}

TEST_CASE("support D=64: frames of many sizes, bit-exact with F1..F4", "[support][sizes]") {
  SupportBench<Vsupport64> tb;
  const std::vector<std::pair<int, int>> sizes = {{9, 9},   {10, 9},  {17, 13}, {33, 21},
                                                  {64, 16}, {127, 12}, {128, 10}};
  std::uint32_t seed = 1;
  for (const auto& [w, h] : sizes) {
    const elas::FrameBuffer fb = textured_frame(w, h, seed++, 32);
    check_frame(tb, fb, params_for(64), kSynth64);
  }
  REQUIRE(tb.read(r::REG_FRAMES) == sizes.size());
  // WIDTH = MaxWidth with a structured scene and many points
  const elas::FrameBuffer fb = synth_frame(128, 24, 3);
  elas::SupportParams p = params_for(64);
  const auto want = expected_records(fb, p, kSynth64);
  REQUIRE(want.size() > 50);  // the test must see points
  check_frame(tb, fb, p, kSynth64);
  REQUIRE(tb.read(r::REG_POINTS) == want.size() - 1);
}

TEST_CASE("support D=64: WIDTH = MaxWidth, HEIGHT = MaxHeight, bit-exact", "[support][sizes]") {
  SupportBench<Vsupport64> tb(3, 0.9, 0.9);
  check_frame(tb, synth_frame(128, 128, 41), params_for(64), kSynth64);
  check_frame(tb, textured_frame(128, 128, 42, 48), params_for(64), kSynth64);
}

namespace {
// Every interior position a support point: noise texture, the right view
// the left one shifted by 3 pixels, the consistency filter open.
elas::FrameBuffer dense_points_frame(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  elas::ImageU8 left(w, h), right(w, h);
  for (auto& p : left.px) p = static_cast<std::uint8_t>(rng());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) right.at(x, y) = x + 3 < w ? left.at(x + 3, y) : static_cast<std::uint8_t>(rng());
  return elas::make_frame_buffer(left, right);
}
}  // namespace

TEST_CASE("support D=16 (MaxWidth 512, MaxHeight 4095): the largest frame, the trailer saturated at 0xFFFFF",
          "[support][sizes][saturation]") {
  // WIDTH = MaxWidth, HEIGHT = MaxHeight: every line-buffer address is
  // written 4095 times, the row counters reach their largest value, and
  // more than 0xFFFFF records come out: the trailer carries 0xFFFFF (SPEC
  // §6), POINTS the true count.
  const elas::SynthParams s = synth_of(16, 512, 4095);
  SupportBench<Vsupport16> tb(5);
  REQUIRE(tb.read(r::REG_MAX_WIDTH) == 512);
  REQUIRE(tb.read(r::REG_MAX_HEIGHT) == 4095);
  elas::SupportParams p = params_for(16);
  p.min_support = 0;
  p.incon_thresh = 255;
  const elas::FrameBuffer fb = dense_points_frame(512, 4095, 51);
  const std::vector<std::uint32_t> want = expected_records(fb, p, s);
  REQUIRE(want.size() - 1 > 0xFFFFFu);
  REQUIRE(want.back() == 0xFFFFFFFFu);
  const SupportRun got = tb.run(fb, p);
  REQUIRE(got.beats.size() == want.size());
  REQUIRE(got.beats == want);
  CHECK(got.status == r::STATUS_DONE);
  CHECK(got.points == want.size() - 1);
  CHECK(got.frames == 1);
  // The next frame starts from a zero count.
  const elas::FrameBuffer small = synth_frame(100, 40, 52);
  check_frame(tb, small, params_for(16), s);
}

TEST_CASE("support D=64: run-time parameters (ratio, shift-sum, M2_EXCL, filters, DISP_NUM)", "[support][params]") {
  SupportBench<Vsupport64> tb;
  struct Variant {
    const char* name;
    void (*set)(elas::SupportParams&);
  };
  const Variant variants[] = {
      {"shift-sum", [](elas::SupportParams& p) { p.ratio = 0; }},
      {"M2_EXCL 0", [](elas::SupportParams& p) { p.m2_excl = 0; }},
      {"M2_EXCL 2, ratio 240", [](elas::SupportParams& p) { p.m2_excl = 2; p.ratio = 240; }},
      {"redundancy 3/1", [](elas::SupportParams& p) { p.redun_dist = 3; p.redun_thresh = 1; }},
      {"redundancy 8/0", [](elas::SupportParams& p) { p.redun_dist = 8; p.redun_thresh = 0; }},
      {"redundancy 8/255", [](elas::SupportParams& p) { p.redun_dist = 8; p.redun_thresh = 255; }},
      {"DISP_NUM 16, MIN_CAND 2", [](elas::SupportParams& p) { p.disp_num = 16; p.min_candidates = 2; }},
      {"DISP_NUM 40, MIN_CAND 40", [](elas::SupportParams& p) { p.disp_num = 40; p.min_candidates = 40; }},
      {"MIN_CAND above DISP_NUM", [](elas::SupportParams& p) { p.disp_num = 20; p.min_candidates = 30; }},
      {"INCON_THRESH 0, MIN_SUPPORT 5", [](elas::SupportParams& p) { p.incon_thresh = 0; p.min_support = 5; }},
      {"INCON_THRESH 255, MIN_SUPPORT 1", [](elas::SupportParams& p) { p.incon_thresh = 255; p.min_support = 1; }},
      {"MIN_SUPPORT 81", [](elas::SupportParams& p) { p.min_support = 81; p.incon_thresh = 3; }},
      {"ratio 255", [](elas::SupportParams& p) { p.ratio = 255; }},
      {"SUPPORT_LR off", [](elas::SupportParams& p) { p.lr_en = false; }},
      {"SUPPORT_LR_THRESH 0", [](elas::SupportParams& p) { p.lr_thresh = 0; }},
      {"SUPPORT_LR_THRESH 2", [](elas::SupportParams& p) { p.lr_thresh = 2; }},
      {"SUPPORT_LR_THRESH 0, MIN_CAND 2, DISP_NUM 16",
       [](elas::SupportParams& p) { p.lr_thresh = 0; p.min_candidates = 2; p.disp_num = 16; }},
      {"SUPPORT_LR_THRESH 255 (= off)", [](elas::SupportParams& p) { p.lr_thresh = 255; }},
  };
  std::uint32_t seed = 100;
  for (const auto& v : variants) {
    INFO(v.name);
    elas::SupportParams p = params_for(64);
    v.set(p);
    check_frame(tb, synth_frame(61, 27, seed), p, kSynth64);
    check_frame(tb, textured_frame(45, 19, seed++, 40), p, kSynth64);
  }
}

TEST_CASE("support D=64: TVALID gaps and TREADY back-pressure", "[support][backpressure]") {
  const std::pair<double, double> duty[] = {{0.5, 1.0}, {1.0, 0.3}, {0.7, 0.6}, {0.2, 0.9}};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (const auto& [pv, pr] : duty) {
      SupportBench<Vsupport64> tb(seed, pv, pr);
      elas::SupportParams p = params_for(64);
      p.redun_dist = static_cast<int>(seed) - 1;
      p.lr_en = seed != 2;                        // seeds 1, 3: check on, thresholds 0 and 2
      p.lr_thresh = static_cast<int>(seed) - 1;
      check_frame(tb, synth_frame(50, 22, static_cast<std::uint32_t>(seed)), p, kSynth64);
      if (pv < 1.0) REQUIRE(tb.read(r::REG_IN_STALLS) > 0);
      if (pr < 1.0) REQUIRE(tb.read(r::REG_OUT_STALLS) > 0);
    }
  }
}

TEST_CASE("support D=64: back-to-back frames of different sizes, START queued while busy", "[support][b2b]") {
  SupportBench<Vsupport64> tb;
  const elas::FrameBuffer a = synth_frame(40, 20, 5), b = textured_frame(23, 31, 6, 24), c = synth_frame(128, 12, 7);
  elas::SupportParams pa = params_for(64), pb = params_for(64), pc = params_for(64);
  pb.ratio = 0;
  pb.lr_en = false;  // latched at START: frames a and c keep the check
  pc.disp_num = 48;
  pc.lr_thresh = 0;
  const auto wa = expected_records(a, pa, kSynth64), wb = expected_records(b, pb, kSynth64),
             wc = expected_records(c, pc, kSynth64);
  // All pixels queued at once: the stream has no gap between frames.
  tb.src().push_frame(a.words);
  tb.src().push_frame(b.words);
  tb.src().push_frame(c.words);
  tb.configure(a.width, a.height, pa);
  tb.start();
  tb.configure(b.width, b.height, pb);  // latched at START: frame a is unaffected
  tb.start();                           // queued
  REQUIRE(tb.read(r::REG_CTRL) == 1);   // pending
  REQUIRE(tb.wait_frame(100000) == wa);
  tb.configure(c.width, c.height, pc);
  tb.start();
  REQUIRE(tb.wait_frame(100000) == wb);
  REQUIRE(tb.wait_frame(100000) == wc);
  REQUIRE(tb.read(r::REG_FRAMES) == 3);
  REQUIRE((tb.status() & ~r::STATUS_DONE) == 0);
}

TEST_CASE("support D=64: bad frames set their STATUS bit, end with TLAST, next frame exact", "[support][bad]") {
  SupportBench<Vsupport64> tb;
  const elas::SupportParams p = params_for(64);
  const elas::FrameBuffer good = synth_frame(37, 19, 11);
  const auto want_good = expected_records(good, p, kSynth64);

  SECTION("short frame: early TLAST, missing pixels are 0") {
    elas::FrameBuffer fb = synth_frame(37, 19, 12);
    const std::size_t n = fb.words.size() * 2 / 3;
    std::vector<std::uint32_t> beats(fb.words.begin(), fb.words.begin() + static_cast<std::ptrdiff_t>(n));
    for (std::size_t i = n; i < fb.words.size(); ++i) fb.words[i] = 0;
    tb.configure(fb.width, fb.height, p);
    tb.start();
    tb.src().push_frame(beats);
    REQUIRE(tb.wait_frame(100000) == expected_records(fb, p, kSynth64));
    REQUIRE((tb.status() & r::STATUS_ERR_SHORT) != 0);
    REQUIRE((tb.status() & r::STATUS_ERR_LONG) == 0);
  }
  SECTION("long frame: no TLAST on the last pixel, extra beats dropped up to TLAST") {
    const elas::FrameBuffer fb = synth_frame(37, 19, 13);
    std::vector<std::uint32_t> beats = fb.words;
    for (int i = 0; i < 57; ++i) beats.push_back(0xDEAD0000u + static_cast<std::uint32_t>(i));
    tb.configure(fb.width, fb.height, p);
    tb.start();
    tb.src().push_frame(beats);
    REQUIRE(tb.wait_frame(100000) == expected_records(fb, p, kSynth64));
    REQUIRE((tb.status() & r::STATUS_ERR_LONG) != 0);
    tb.sim().run_until([&] { return tb.src().idle(); }, 10000, "drop of the extra beats");
  }
  SECTION("START with an invalid configuration") {
    struct Bad {
      int w, h;
      void (*set)(elas::SupportParams&);
    };
    const Bad bad[] = {{8, 19, [](elas::SupportParams&) {}},
                       {129, 19, [](elas::SupportParams&) {}},
                       {37, 8, [](elas::SupportParams&) {}},
                       {37, 129, [](elas::SupportParams&) {}},
                       {37, 19, [](elas::SupportParams& q) { q.disp_num = 15; }},
                       {37, 19, [](elas::SupportParams& q) { q.disp_num = 65; }},
                       {37, 19, [](elas::SupportParams& q) { q.min_candidates = 1; }},
                       {37, 19, [](elas::SupportParams& q) { q.min_candidates = 65; }},
                       {37, 19, [](elas::SupportParams& q) { q.m2_excl = 3; }},
                       {37, 19, [](elas::SupportParams& q) { q.redun_dist = 9; }}};
    for (const auto& b : bad) {
      elas::SupportParams q = p;
      b.set(q);
      tb.configure(b.w, b.h, q);
      tb.start();
      // The output frame is the trailer alone; nothing is consumed.
      REQUIRE(tb.wait_frame(1000) == std::vector<std::uint32_t>{elas::make_trailer(0)});
      REQUIRE((tb.status() & (r::STATUS_ERR_CONFIG | r::STATUS_BUSY | r::STATUS_DONE)) == r::STATUS_ERR_CONFIG);
      tb.clear_status();
    }
    REQUIRE(tb.read(r::REG_FRAMES) == 0);
  }
  tb.clear_status();
  REQUIRE(tb.status() == 0);
  const SupportRun next = tb.run(good, p);
  REQUIRE(next.beats == want_good);
  REQUIRE(next.status == r::STATUS_DONE);
}

TEST_CASE("support D=64: a reset (system or CTRL.SOFT_RESET) in the middle of a frame recovers", "[support][reset]") {
  for (const bool soft : {false, true}) {
    SupportBench<Vsupport64> tb(soft ? 5 : 4, 0.8, 0.7);
    const elas::SupportParams p = params_for(64);
    for (int cut : {50, 900, 1500}) {
      INFO((soft ? "SOFT_RESET" : "rst_ni") << " after " << cut << " cycles");
      const elas::FrameBuffer fb = synth_frame(45, 33, static_cast<std::uint32_t>(cut));
      tb.configure(fb.width, fb.height, p);
      tb.start();
      tb.src().push_frame(fb.words);
      tb.sim().step(static_cast<std::uint64_t>(cut));
      tb.abort_frame(soft);
      // CTRL.SOFT_RESET resets everything but the AXI-Lite front end.
      REQUIRE(tb.read(r::REG_ID) == r::ID_SUPPORT);
      REQUIRE(tb.read(r::REG_STATUS) == 0);
      REQUIRE(tb.read(r::REG_WIDTH) == 0);  // registers are reset too
      REQUIRE(tb.read(r::REG_MIN_CANDIDATES) == 10);
      const elas::FrameBuffer good = synth_frame(41, 17, static_cast<std::uint32_t>(cut + 1));
      check_frame(tb, good, p, kSynth64);
    }
  }
}

TEST_CASE("support D=64: cycle budget, counters and the level interrupt", "[support][perf]") {
  SupportBench<Vsupport64> tb;
  const elas::SupportParams p = params_for(64);
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{9, 9}, {40, 30}, {128, 64}}) {
    const elas::FrameBuffer fb = synth_frame(w, h, 21);
    tb.configure(w, h, p);
    tb.write(r::REG_IRQ_EN, r::STATUS_DONE);
    REQUIRE(tb.model().irq_o == 0);
    tb.src().push_frame(fb.words);
    tb.sim().step(3);  // the pixels are waiting when START arrives
    const std::uint64_t t0 = tb.sim().cycles();
    tb.start();
    const auto got = tb.wait_frame(1000000);
    const std::uint64_t elapsed = tb.sim().cycles() - t0;
    REQUIRE(got == expected_records(fb, p, kSynth64));
    const std::uint32_t cycles = tb.read(r::REG_CYCLES);
    INFO(w << "x" << h << ": CYCLES " << cycles << ", elapsed " << elapsed << ", budget "
           << tb.budget(w, h));
    REQUIRE(cycles <= tb.budget(w, h));
    REQUIRE(elapsed <= tb.budget(w, h) + 8);  // + AXI-Lite write and skid buffers
    REQUIRE(cycles >= static_cast<std::uint32_t>(w * h));
    REQUIRE(tb.read(r::REG_IN_STALLS) == 0);
    REQUIRE(tb.read(r::REG_OUT_STALLS) == 0);
    REQUIRE(tb.read(r::REG_POINTS) == got.size() - 1);
    tb.sim().step(2);
    REQUIRE(tb.model().irq_o == 1);
    tb.clear_status();
    tb.sim().step(2);
    REQUIRE(tb.model().irq_o == 0);
  }
}

TEST_CASE("support D=128 (MaxWidth 2048): synthetic scene, defaults", "[support][frames]") {
  SupportBench<Vsupport128> tb(9, 0.9, 0.8);
  REQUIRE(tb.read(r::REG_NUM_DISP) == 128);
  REQUIRE(tb.read(r::REG_MAX_WIDTH) == 2048);
  const elas::FrameBuffer fb = synth_frame(200, 40, 31);
  const elas::SupportParams p = params_for(128);
  REQUIRE(expected_records(fb, p, kSynth128).size() > 50);
  check_frame(tb, fb, p, kSynth128);
  elas::SupportParams q = params_for(128);
  q.disp_num = 100;
  q.m2_excl = 2;
  q.redun_dist = 4;
  q.lr_thresh = 0;
  check_frame(tb, textured_frame(150, 25, 32, 100), q, kSynth128);
  q.lr_en = false;
  check_frame(tb, textured_frame(150, 25, 33, 100), q, kSynth128);
  elas::SupportParams t2 = params_for(128);
  t2.lr_thresh = 2;
  check_frame(tb, synth_frame(130, 30, 34), t2, kSynth128);
}

#ifdef ELAS_HAVE_CV
#include "image_io.hpp"

TEST_CASE("support D=128: real images (Middlebury tsukuba, cones)", "[support][real]") {
  SupportBench<Vsupport128> tb;
  const std::string root = std::string(ELAS_SHARED_DIR) + "/datasets/";
  struct Pair {
    const char *l, *r;
    int d;
  };
  const Pair pairs[] = {{"middlebury2001_tsukuba/im3.png", "middlebury2001_tsukuba/im4.png", 16},
                        {"middlebury2003_cones/im2.png", "middlebury2003_cones/im6.png", 64}};
  for (const auto& pr : pairs) {
    const elas::ImageU8 l = elas::read_gray(root + pr.l), rt = elas::read_gray(root + pr.r);
    const elas::FrameBuffer fb = elas::make_frame_buffer(l, rt);
    const elas::SupportParams p = params_for(pr.d);
    const auto want = expected_records(fb, p, kSynth128);
    INFO(pr.l << ": " << want.size() - 1 << " records");
    REQUIRE(want.size() > 1000);
    check_frame(tb, fb, p, kSynth128);
    if (pr.d != 16) continue;
    // tsukuba with the support left-right check off and at thresholds 0 and 2
    for (int t : {-1, 0, 2}) {
      elas::SupportParams q = p;
      q.lr_en = t >= 0;
      q.lr_thresh = std::max(t, 0);
      INFO("SUPPORT_LR " << t);
      check_frame(tb, fb, q, kSynth128);
    }
  }
}
#endif

TEST_CASE("support: the first frame after reset is exact with random power-up state", "[support][reset]") {
  // Random initial values in every un-reset flop and RAM (--x-initial
  // unique with randReset 2): the warm-up gate must mask every stale
  // position (a_warm_depth checks that it opens exactly at the depth).
  elas::verif::RandomPowerUp power_up;
  for (int seed = 1; seed <= 3; ++seed) {
    power_up.seed(seed);
    for (const auto& [w, h] : std::vector<std::pair<int, int>>{{9, 9}, {16, 12}, {40, 20}}) {
      INFO("seed " << seed << ", " << w << "x" << h);
      SupportBench<Vsupport64> tb(static_cast<std::uint64_t>(seed));
      check_frame(tb, synth_frame(w, h, static_cast<std::uint32_t>(seed * 100 + w)), params_for(64), kSynth64);
    }
  }
}

// ---- D = 256: the largest NumDisp (SPEC §10), MaxWidth 2048.

TEST_CASE("support D=256 (MaxWidth 2048): random and synthetic frames, DISP_NUM up to 256", "[support][frames]") {
  SupportBench<Vsupport256> tb(11, 0.9, 0.8);
  REQUIRE(tb.read(r::REG_NUM_DISP) == 256);
  REQUIRE(tb.read(r::REG_MAX_WIDTH) == 2048);
  // Disparities up to 252 (textured_frame: 3 * dmax / 4 + 2): lanes 128..255
  // hold the matches, on rows wider than D.
  const elas::SupportParams p = params_for(256);
  const elas::FrameBuffer fb = textured_frame(330, 20, 40, 256);
  REQUIRE(expected_records(fb, p, kSynth256).size() > 50);
  check_frame(tb, fb, p, kSynth256);
  elas::SupportParams q = params_for(256);
  q.disp_num = 200;
  q.m2_excl = 2;
  q.lr_thresh = 0;
  check_frame(tb, textured_frame(280, 18, 41, 200), q, kSynth256);
  q.lr_en = false;
  q.disp_num = 256;
  check_frame(tb, synth_frame(300, 24, 42), q, kSynth256);
}

#ifdef ELAS_HAVE_CV
TEST_CASE("support D=256: real pair (Middlebury cones) at DISP_NUM 256", "[support][frames][real]") {
  SupportBench<Vsupport256> tb(12);
  const std::string root = std::string(ELAS_SHARED_DIR) + "/datasets/";
  const elas::ImageU8 l = elas::read_gray(root + "middlebury2003_cones/im2.png");
  const elas::ImageU8 rt = elas::read_gray(root + "middlebury2003_cones/im6.png");
  const elas::FrameBuffer fb = elas::make_frame_buffer(l, rt);
  const elas::SupportParams p = params_for(256);
  const auto want = expected_records(fb, p, kSynth256);
  INFO(want.size() - 1 << " records");
  REQUIRE(want.size() > 1000);
  check_frame(tb, fb, p, kSynth256);
}
#endif

// ---- random stress ----------------------------------------------------------

namespace {

// Random valid run-time registers of the D = 64 build.
elas::SupportParams random_support_params(std::mt19937_64& rng) {
  auto uni = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  elas::SupportParams p = params_for(64);
  if (uni(0, 3) == 0) return p;  // the defaults
  p.disp_num = uni(0, 2) ? uni(16, 64) : 64;
  p.min_candidates = uni(0, 2) ? uni(2, 16) : uni(2, 64);
  p.m2_excl = uni(0, 2);
  p.ratio = uni(0, 3) == 0 ? 0 : uni(0, 1) ? 205 : uni(0, 255);
  p.lr_en = uni(0, 3) != 0;
  p.lr_thresh = uni(0, 3) ? uni(0, 2) : uni(0, 255);
  p.incon_thresh = uni(0, 3) ? uni(0, 3) : uni(0, 255);
  p.min_support = uni(0, 3) ? uni(1, 20) : uni(0, 81);
  p.redun_dist = uni(0, 1) ? 0 : uni(1, 8);
  p.redun_thresh = uni(0, 1) ? uni(0, 2) : uni(0, 255);
  return p;
}

// A START the D = 64 build must refuse (SPEC §10): one register out of range.
void make_invalid(int& w, int& h, elas::SupportParams& p, std::mt19937_64& rng) {
  switch (std::uniform_int_distribution<int>(0, 8)(rng)) {
    case 0: w = std::uniform_int_distribution<int>(0, 8)(rng); break;
    case 1: w = std::uniform_int_distribution<int>(129, 4095)(rng); break;
    case 2: h = std::uniform_int_distribution<int>(0, 8)(rng); break;
    case 3: h = std::uniform_int_distribution<int>(129, 4095)(rng); break;
    case 4: p.disp_num = std::uniform_int_distribution<int>(0, 15)(rng); break;
    case 5: p.disp_num = std::uniform_int_distribution<int>(65, 255)(rng); break;
    case 6: p.min_candidates = std::uniform_int_distribution<int>(0, 1)(rng) ? 1 : 65; break;
    case 7: p.m2_excl = 3; break;
    default: p.redun_dist = std::uniform_int_distribution<int>(9, 15)(rng); break;
  }
}

struct StressCounts {
  int frames = 0, short_frames = 0, long_frames = 0, refused = 0, resets = 0;
  std::size_t records = 0;
};

// `frames` random frames back to back on one D = 64 core: random sizes up
// to MaxWidth, random registers, TVALID / TREADY duty cycles and AXI-Lite
// timing per frame, one frame in eight bad (short, long, or refused at
// START) and one in 24 cut by a reset (rst_ni or CTRL.SOFT_RESET). Every
// output beat, STATUS and POINTS / FRAMES checked.
StressCounts support_stress(int frames, std::uint64_t seed) {
  SupportBench<Vsupport64> tb(seed);
  std::mt19937_64 rng(seed);
  auto uni = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const double rates[] = {1.0, 1.0, 0.9, 0.7, 0.5, 0.3};
  StressCounts n;
  std::uint32_t done = 0;  // FRAMES so far
  for (int f = 0; f < frames; ++f) {
    tb.src().set_valid_prob(rates[uni(0, 5)]);
    tb.snk().set_ready_prob(rates[uni(0, 5)]);
    tb.axil().set_timing(uni(0, 1) ? AxilTiming{} : skewed_axil_timing(seed * 1000003 + static_cast<std::uint64_t>(f)));
    int w = uni(0, 15) == 0 ? 128 : uni(9, 64), h = uni(9, uni(0, 7) == 0 ? 48 : 24);
    elas::SupportParams p = random_support_params(rng);
    elas::FrameBuffer fb = uni(0, 1) ? synth_frame(w, h, static_cast<std::uint32_t>(rng()))
                                     : textured_frame(w, h, static_cast<std::uint32_t>(rng()), uni(4, p.disp_num));
    const int kind = uni(0, 23);  // 0: short, 1: long, 2: refused, 3: reset mid-frame, else well-formed
    INFO("stress frame " << f << " (seed " << seed << "): " << w << "x" << h << " kind " << kind
                         << " DISP_NUM " << p.disp_num << " MIN_CAND " << p.min_candidates << " LR "
                         << p.lr_en << "/" << p.lr_thresh << " REDUN " << p.redun_dist);
    std::vector<Beat<std::uint32_t>> pix = frame_beats(fb.words);
    std::uint32_t want_status = r::STATUS_DONE;
    if (kind == 0) {  // early TLAST: the missing pixels are zeros
      const std::size_t k = static_cast<std::size_t>(uni(1, static_cast<int>(pix.size()) - 1));
      pix.resize(k);
      pix.back().last = true;
      std::fill(fb.words.begin() + static_cast<std::ptrdiff_t>(k), fb.words.end(), 0u);
      want_status |= r::STATUS_ERR_SHORT;
      ++n.short_frames;
    } else if (kind == 1) {  // no TLAST on the last pixel: extra beats dropped up to TLAST
      pix.back().last = false;
      for (int e = uni(1, 40); e > 0; --e) pix.push_back({static_cast<std::uint32_t>(rng()), false});
      pix.back().last = true;
      want_status |= r::STATUS_ERR_LONG;
      ++n.long_frames;
    } else if (kind == 2) {  // refused: no beat consumed, the trailer alone
      make_invalid(w, h, p, rng);
      pix.clear();
      want_status = r::STATUS_ERR_CONFIG;
      ++n.refused;
    }
    if (kind == 3) {  // rst_ni or CTRL.SOFT_RESET somewhere in the frame: registers and counters reset
      tb.configure(w, h, p);
      tb.start();
      tb.src().push_frame(fb.words);
      tb.sim().step(static_cast<std::uint64_t>(uni(0, w * h + 200)));
      tb.abort_frame(uni(0, 1) == 1);
      REQUIRE(tb.read(r::REG_STATUS) == 0);
      REQUIRE(tb.read(r::REG_FRAMES) == 0);
      done = 0;
      ++n.resets;
      ++n.frames;
      continue;
    }
    const std::vector<std::uint32_t> want =
        kind == 2 ? std::vector<std::uint32_t>{elas::make_trailer(0)} : expected_records(fb, p, kSynth64);
    const SupportRun got = tb.run(w, h, p, pix);
    REQUIRE(got.beats == want);
    REQUIRE(got.status == want_status);
    if (kind != 2) {
      ++done;
      REQUIRE(got.points == want.size() - 1);
      REQUIRE(got.cycles >= static_cast<std::uint32_t>(w * h));
    }
    REQUIRE(got.frames == done);
    if (kind == 1) tb.sim().run_until([&] { return tb.src().idle(); }, 10000, "drop of the extra beats");
    n.records += want.size() - 1;
    ++n.frames;
  }
  return n;
}

}  // namespace

TEST_CASE("support D=64: 1,000 random frames, duty cycles, AXI-Lite skew, bad frames mixed in", "[support][stress]") {
  const StressCounts n = support_stress(1000, 17);
  CHECK(n.frames == 1000);
  // The mix really has bad frames of every kind and records to compare.
  CHECK(n.short_frames > 20);
  CHECK(n.long_frames > 20);
  CHECK(n.refused > 20);
  CHECK(n.resets > 20);
  CHECK(n.records > 20000);
}

TEST_CASE("support D=64: 20,000 random frames, duty cycles, AXI-Lite skew, bad frames mixed in",
          "[support][stress][long]") {
  const StressCounts n = support_stress(20000, 23);
  CHECK(n.frames == 20000);
  CHECK(n.short_frames > 400);
  CHECK(n.long_frames > 400);
  CHECK(n.refused > 400);
  CHECK(n.resets > 400);
}
