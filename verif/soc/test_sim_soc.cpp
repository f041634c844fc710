// Whole frames through the simulated SoC: the driver (host/driver) programs
// the AXI DMA models and the verilated cores exactly as on the board, and
// every result is compared bit for bit with the reference model
// (run_pipeline) at the same parameters: records, grid masks, prior and
// disparities.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>

#include "elas/delaunay.hpp"
#include "elas/driver/elas_driver.hpp"
#include "elas/pipeline.hpp"
#include "elas/regmap_generated.hpp"
#include "elas/synth_scene.hpp"
#include "image_io.hpp"
#include "sim_platform.hpp"
#include "soc_test_helpers.hpp"

namespace dma = elas::driver::axi_dma;
namespace rm = elas::regmap;
using elas::ImageU8;
using elas::PipelineParams;
using elas::PipelineResult;
using elas::driver::DmaError;
using elas::driver::DriverOptions;
using elas::driver::ElasDriver;
using elas::driver::HardwareError;
using elas::soc::SimConfig;
using elas::soc::SimPlatform;

using elas::soc::test::noise_image;
using elas::soc::test::require_same;
using elas::soc::test::run_ref;
using elas::soc::test::shifted;
using elas::soc::test::triangulate;

namespace {

struct Soc {
  explicit Soc(SimConfig c = {}, DriverOptions o = {}) : plat(c), drv(plat, o) { drv.open(); }
  PipelineParams params(PipelineParams p = {}) const { return drv.adopt_hardware(p); }
  elas::driver::DriverResult run(const ImageU8& l, const ImageU8& r, const PipelineParams& p) {
    drv.configure(p);
    elas::PipelineInputs in;
    in.left = &l;
    in.right = &r;
    in.triangulate = triangulate;
    return drv.run_frame(in);
  }
  SimPlatform plat;
  ElasDriver drv;
};

std::string shared_dir() {
  const char* env = std::getenv("ELAS_SHARED");
  return env ? env : ELAS_SHARED_DIR;
}
bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}
bool exists(const std::string& f) { return std::ifstream(f).good(); }

struct Pair {
  std::string dir, left, right;
  int disparities;
};

void real_pair(const Pair& pr) {
  const std::string root = shared_dir() + "/datasets/" + pr.dir + "/";
  if (!exists(root + pr.left)) {
    if (in_ci()) FAIL("dataset missing in CI: " << root + pr.left);
    WARN("dataset missing, not run: " << root + pr.left);
    return;
  }
  const ImageU8 l = elas::read_gray(root + pr.left), r = elas::read_gray(root + pr.right);
  Soc soc;
  PipelineParams p = soc.params();
  p.support.disp_num = p.dense.disp_num = pr.disparities;
  const auto sim = soc.run(l, r, p);
  require_same(sim.pipeline, run_ref(l, r, p));
  for (const auto& v : soc.plat.violations()) FAIL_CHECK("DMA model: " << v);
  CHECK(sim.stats.support.points == sim.pipeline.kept.size());
}

}  // namespace

TEST_CASE("sim SoC: open reads both cores' identification and synthesis parameters", "[soc][regs]") {
  Soc soc;
  const auto& s = soc.drv.support_info();
  const auto& d = soc.drv.dense_info();
  CHECK(s.id == rm::ID_SUPPORT);
  CHECK(d.id == rm::ID_DENSE);
  CHECK(s.num_disp == 128);
  CHECK(d.num_disp == 128);
  CHECK(s.max_width == 2048);
  CHECK(s.window == 9);
  CHECK(d.window == 5);
  const PipelineParams p = soc.params();
  CHECK(p.synth.num_disp == 128);
  CHECK(p.synth.incon_win == 4);
  CHECK_THROWS_WITH(soc.plat.window("elas_support1"), Catch::Contains("elas_support1"));
}

TEST_CASE("sim SoC: synthetic and random frames of several sizes, bit-exact with the reference model", "[soc][frames]") {
  std::mt19937_64 rng(42);
  const std::vector<std::pair<int, int>> sizes = {{64, 48}, {65, 47}, {97, 33}, {120, 90}, {33, 200}};
  Soc soc;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    const auto [w, h] = sizes[k];
    PipelineParams p = soc.params();
    ImageU8 l, r;
    if (k % 2 == 0) {
      const elas::SynthScene sc = elas::make_synth_scene(w, h, static_cast<std::uint32_t>(k + 1));
      l = sc.left;
      r = sc.right;
    } else {
      l = noise_image(w, h, rng, k % 4 == 1);
      r = shifted(l, rng, std::min(40, w / 2));
      p.support.disp_num = p.dense.disp_num = 48;
    }
    INFO("frame " << w << "x" << h);
    auto sim = soc.run(l, r, p);
    require_same(sim.pipeline, run_ref(l, r, p));
    CHECK(sim.stats.support.points == sim.pipeline.kept.size());
    CHECK(sim.stats.dense.frames == k + 1);
    // The next frame (another size) refills this one's vectors.
    soc.drv.recycle(std::move(sim));
  }
  for (const auto& v : soc.plat.violations()) FAIL_CHECK("DMA model: " << v);
}

TEST_CASE("sim SoC: Middlebury tsukuba and venus, bit-exact", "[soc][real]") {
  real_pair({"middlebury2001_tsukuba", "im3.png", "im4.png", 16});
  real_pair({"middlebury2001_venus", "im2.png", "im6.png", 32});
}

TEST_CASE("sim SoC: Middlebury cones at D 128, bit-exact", "[soc][real][long]") {
  real_pair({"middlebury2003_cones", "im2.png", "im6.png", 128});
}

TEST_CASE("sim SoC: Middlebury Aloe at half size, D 128, bit-exact", "[soc][real][long]") {
  const std::string dir = "/usr/share/doc/opencv-doc/examples/data/";
  if (!exists(dir + "aloeL.jpg")) {
    if (in_ci()) FAIL("opencv-doc's Aloe pair missing in CI: " << dir);
    WARN("opencv-doc's Aloe pair missing, not run");
    return;
  }
  const ImageU8 l = elas::rescale(elas::read_gray(dir + "aloeL.jpg"), 0.5);
  const ImageU8 r = elas::rescale(elas::read_gray(dir + "aloeR.jpg"), 0.5);
  Soc soc;
  const PipelineParams p = soc.params();
  const auto sim = soc.run(l, r, p);
  require_same(sim.pipeline, run_ref(l, r, p));
  for (const auto& v : soc.plat.violations()) FAIL_CHECK("DMA model: " << v);
}

TEST_CASE("sim SoC: run-time registers reach the hardware", "[soc][params]") {
  const elas::SynthScene sc = elas::make_synth_scene(96, 64, 9);
  Soc soc;
  const PipelineParams base = soc.params();
  const auto def = soc.run(sc.left, sc.right, base);
  auto check = [&](const char* what, PipelineParams p) {
    INFO(what);
    const auto sim = soc.run(sc.left, sc.right, p);
    const PipelineResult ref = run_ref(sc.left, sc.right, p);
    require_same(sim.pipeline, ref);
    // The register matters for this frame: the result differs from the default's.
    CHECK((sim.pipeline.records != def.pipeline.records || sim.pipeline.dense.disp != def.pipeline.dense.disp));
  };
  PipelineParams p = base;
  p.support.ratio = 0;  // the paper's shift-sum
  check("RATIO 0", p);
  p = base;
  p.support.ratio = 150;
  check("RATIO 150", p);
  p = base;
  p.support.lr_en = false;
  check("SUPPORT_LR_EN 0", p);
  p = base;
  p.support.lr_thresh = 0;
  check("SUPPORT_LR_THRESH 0", p);
  p = base;
  p.dense.plane_radius = 0;
  check("PLANE_RADIUS 0", p);
  p = base;
  p.dense.lr_en = false;
  check("LR_EN 0", p);
  p = base;
  p.support.min_support = 5;
  p.dense.grid_size = 8;
  check("MIN_SUPPORT 5, GRID_SIZE 8", p);
}

TEST_CASE("sim SoC: buffers are allocated once per frame size and reused", "[soc][frames]") {
  const elas::SynthScene a = elas::make_synth_scene(64, 40, 1), b = elas::make_synth_scene(80, 50, 2);
  Soc soc;
  const PipelineParams p = soc.params();
  soc.run(a.left, a.right, p);
  const int n = soc.plat.allocations();
  CHECK(n == 4);
  soc.run(a.left, a.right, p);
  soc.run(a.left, a.right, p);
  CHECK(soc.plat.allocations() == n);
  soc.run(b.left, b.right, p);  // larger: new buffers
  CHECK(soc.plat.allocations() > n);
  const int m = soc.plat.allocations();
  soc.run(a.left, a.right, p);  // smaller again: the large ones serve
  CHECK(soc.plat.allocations() == m);
}

TEST_CASE("sim SoC: reserve() takes the buffers, prepare_host() a frame's storage ahead, recycled storage is reused", "[soc]") {
  const elas::SynthScene a = elas::make_synth_scene(64, 40, 1);
  Soc soc;
  const PipelineParams p = soc.params();
  soc.drv.configure(p);
  soc.drv.reserve(64, 40, 1);
  soc.drv.prepare_host(64, 40, 1);
  const int n = soc.plat.allocations();
  CHECK(n == 4);
  auto first = soc.run(a.left, a.right, p);
  CHECK(soc.plat.allocations() == n);  // the frame allocated no buffer
  const elas::PipelineResult ref = run_ref(a.left, a.right, p);
  require_same(first.pipeline, ref);
  // The prepared storage held a whole frame: the first frame's vectors are
  // the ones prepare_host() sized (no reallocation on the way).
  CHECK(first.pipeline.frame.words.capacity() == 64u * 40u);
  const std::uint32_t* frame_words = first.pipeline.frame.words.data();
  const elas::SupportPoint* kept = first.pipeline.kept.data();
  // H1..H3's outputs too: the host stages write into the frame's storage.
  REQUIRE(!first.pipeline.used.empty());
  REQUIRE(!first.pipeline.triangles.empty());
  const elas::SupportPoint* used = first.pipeline.used.data();
  const elas::Triangle* triangles = first.pipeline.triangles.data();
  const std::uint64_t* grid = first.pipeline.grid.beats().data();
  soc.drv.recycle(std::move(first));
  const auto second = soc.run(a.left, a.right, p);
  CHECK(second.pipeline.frame.words.data() == frame_words);
  CHECK(second.pipeline.kept.data() == kept);
  CHECK(second.pipeline.used.data() == used);
  CHECK(second.pipeline.triangles.data() == triangles);
  CHECK(second.pipeline.grid.beats().data() == grid);
  require_same(second.pipeline, ref);
}

namespace {

// Random frames back to back on one SoC with random memory wait states and
// DMA start gaps; every frame bit-exact. Returns the number of frames run.
int stress(int frames, std::uint64_t seed) {
  SimConfig c;
  c.seed = seed;
  c.wait_prob = 0.25;
  c.max_start_gap = 64;
  c.bytes_per_cycle = 6;
  Soc soc(c);
  std::mt19937_64 rng(seed);
  auto uni = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int f = 0; f < frames; ++f) {
    const int w = uni(16, 72), h = uni(10, 48);
    PipelineParams p = soc.params();
    p.support.disp_num = p.dense.disp_num = uni(16, 128);
    p.support.min_support = uni(1, 20);
    p.support.ratio = uni(0, 1) ? 205 : uni(0, 255);
    p.dense.grid_size = uni(4, 24);
    p.dense.lr_en = uni(0, 3) != 0;
    p.host.subsample = uni(1, 8);
    ImageU8 l, r;
    if (uni(0, 1) && w >= 32 && h >= 32) {  // the synthetic scene's smallest size
      const elas::SynthScene sc = elas::make_synth_scene(w, h, static_cast<std::uint32_t>(seed * 1000 + f));
      l = sc.left;
      r = sc.right;
    } else {
      l = noise_image(w, h, rng, uni(0, 1) != 0);
      r = shifted(l, rng, std::min(p.dense.disp_num - 1, w / 2));
    }
    INFO("stress frame " << f << ": " << w << "x" << h << " DISP_NUM " << p.dense.disp_num);
    auto sim = soc.run(l, r, p);
    require_same(sim.pipeline, run_ref(l, r, p));
    if (f % 2) soc.drv.recycle(std::move(sim));  // every other frame refills an earlier frame's storage
  }
  for (const auto& v : soc.plat.violations()) FAIL_CHECK("DMA model: " << v);
  return frames;
}

}  // namespace

TEST_CASE("sim SoC: 200 random frames with memory wait states and DMA start gaps", "[soc][stress]") {
  CHECK(stress(200, 7) == 200);
}

TEST_CASE("sim SoC: 5000 random frames with memory wait states and DMA start gaps", "[soc][stress][long]") {
  CHECK(stress(5000, 11) == 5000);
}

// ---- faults: each is reported by name, the hardware is recovered, and the
// next frame is bit-exact.

namespace {

// The message of the E thrown by f ("nothing thrown" if none; any other
// exception propagates and fails the test).
template <class E, class F>
std::string thrown(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "nothing thrown";
}

struct FaultBench {
  FaultBench() : soc(SimConfig{}, DriverOptions{0, std::chrono::milliseconds(5)}) {
    sc = elas::make_synth_scene(80, 48, 3);
    p = soc.params();
    ref = run_ref(sc.left, sc.right, p);
  }
  // The next frame after a fault: clean and exact.
  void next_frame_exact() {
    soc.plat.clear_faults();
    const auto sim = soc.run(sc.left, sc.right, p);
    require_same(sim.pipeline, ref);
  }
  void run() { soc.run(sc.left, sc.right, p); }
  Soc soc;
  elas::SynthScene sc;
  PipelineParams p;
  PipelineResult ref;
};

}  // namespace

TEST_CASE("sim SoC faults: an S2MM buffer too small for the record stream", "[soc][fault]") {
  FaultBench b;
  b.soc.plat.set_write_filter("elas_dma_support0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
    return off == dma::S2MM_LENGTH ? 16u : v;
  });
  CHECK_THAT(thrown<DmaError>([&] { b.run(); }), Catch::Equals("elas_dma_support0 S2MM: DMASR DMAIntErr"));
  b.next_frame_exact();
}

TEST_CASE("sim SoC faults: a DMA address outside memory", "[soc][fault]") {
  FaultBench b;
  b.soc.plat.set_write_filter("elas_dma_dense0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
    return off == dma::MM2S_SA ? 0x1000u : v;
  });
  CHECK_THAT(thrown<DmaError>([&] { b.run(); }), Catch::Equals("elas_dma_dense0 MM2S: DMASR DMADecErr"));
  b.next_frame_exact();
  b.soc.plat.set_write_filter("elas_dma_support0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
    return off == dma::S2MM_DA ? 0xF0000000u : v;
  });
  CHECK_THAT(thrown<DmaError>([&] { b.run(); }), Catch::Equals("elas_dma_support0 S2MM: DMASR DMADecErr"));
  b.next_frame_exact();
}

TEST_CASE("sim SoC faults: a core that never sees START times out with the core and pass named", "[soc][fault]") {
  FaultBench b;
  b.soc.plat.set_write_filter("elas_support0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
    if (off == rm::REG_CTRL && (v & rm::CTRL_START)) return std::nullopt;
    return v;
  });
  CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_support0: support pass: no completion interrupt from "
                                                 "elas_dma_support0 within 5.0 ms"));
  b.next_frame_exact();
  b.soc.plat.set_write_filter("elas_dense0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
    if (off == rm::REG_CTRL && (v & rm::CTRL_START)) return std::nullopt;
    return v;
  });
  CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_dense0: dense pass: no completion"));
  b.next_frame_exact();
}

TEST_CASE("sim SoC faults: an interrupt line held low", "[soc][fault]") {
  FaultBench b;
  b.soc.plat.hold_irq_low("elas_dma_dense0", true);
  CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_dense0: dense pass: no completion interrupt from elas_dma_dense0"));
  b.next_frame_exact();
}

TEST_CASE("sim SoC faults: core error bits are reported by name", "[soc][fault]") {
  FaultBench b;
  SECTION("ERR_CONFIG, support") {
    b.soc.plat.set_write_filter("elas_support0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
      return off == rm::REG_WIDTH ? 5u : v;
    });
    CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_support0: support pass: STATUS ERR_CONFIG"));
  }
  SECTION("ERR_CONFIG, dense") {
    b.soc.plat.set_write_filter("elas_dense0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
      return off == rm::REG_GRID_SIZE ? 2u : v;
    });
    CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_dense0: dense pass: STATUS ERR_CONFIG"));
  }
  SECTION("ERR_SHORT from a truncated MM2S length") {
    b.soc.plat.set_write_filter("elas_dma_support0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
      return off == dma::MM2S_LENGTH ? v / 2 : v;
    });
    CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_support0: support pass: STATUS ERR_SHORT"));
  }
  SECTION("ERR_SHORT_GRID from a truncated grid transfer") {
    b.soc.plat.set_write_filter("elas_dma_grid0", [](std::uint32_t off, std::uint32_t v) -> std::optional<std::uint32_t> {
      return off == dma::MM2S_LENGTH ? 64u : v;
    });
    CHECK_THAT(thrown<HardwareError>([&] { b.run(); }), Catch::Contains("elas_dense0: dense pass: STATUS ERR_SHORT_GRID"));
  }
  b.next_frame_exact();
}
