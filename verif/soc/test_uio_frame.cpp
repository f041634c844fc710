// Whole frames through UioPlatform without hardware: a fake sysfs/dev tree
// whose UIO nodes and u-dma-buf device are files mapped by the real
// UioPlatform code, the simulated SoC behind those mappings
// (uio_emulator.hpp) raising interrupts through the stand-in FIFOs. The
// results must equal the reference model bit for bit, unpipelined and
// pipelined.
#include <catch2/catch.hpp>

#include "elas/driver/frame_pipeline.hpp"
#include "elas/driver/uio_platform.hpp"
#include "elas/regmap_generated.hpp"
#include "elas/synth_scene.hpp"
#include "soc_test_helpers.hpp"
#include "support/fake_uio_tree.hpp"
#include "uio_emulator.hpp"

using elas::PipelineParams;
using elas::driver::DriverOptions;
using elas::driver::ElasDriver;
using elas::driver::UioConfig;
using elas::driver::UioPlatform;
using elas::soc::test::require_same;
using elas::soc::test::run_ref;

namespace {

struct FakeBoard {
  FakeBoard() : emu(tree_with_devices(tree), sim_config()), plat(config()) {}
  static elas::testing::FakeUioTree& tree_with_devices(elas::testing::FakeUioTree& t) {
    t.add_pair(0);
    t.add_udmabuf("elas_buf0", 0x38000000, 512 * 1024);
    return t;
  }
  static elas::soc::SimConfig sim_config() {
    elas::soc::SimConfig c;
    c.memory_bytes = 1 << 20;  // the DMAs work in the u-dma-buf file, not here
    return c;
  }
  UioConfig config() {
    UioConfig c;
    c.root = tree.root();
    c.fifo_interrupts = true;
    c.monitor = &emu;
    return c;
  }
  elas::testing::FakeUioTree tree;
  elas::soc::UioEmulator emu;
  UioPlatform plat;
};

DriverOptions patient() {
  DriverOptions o;
  o.timeout = std::chrono::seconds(300);  // real time: the verilated cores under qemu-arm are slow
  return o;
}

}  // namespace

TEST_CASE("fake UIO: frames through the real UioPlatform mappings, bit-exact with the reference", "[soc][uio][frames]") {
  FakeBoard b;
  ElasDriver drv(b.plat, patient());
  drv.open();
  CHECK(drv.support_info().id == elas::regmap::ID_SUPPORT);
  PipelineParams p = drv.adopt_hardware(PipelineParams{});
  p.support.disp_num = p.dense.disp_num = 48;
  drv.configure(p);
  int k = 0;
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{72, 48}, {61, 37}}) {
    INFO("frame " << w << "x" << h);
    const elas::SynthScene sc = elas::make_synth_scene(w, h, static_cast<std::uint32_t>(11 + k));
    elas::PipelineInputs in;
    in.left = &sc.left;
    in.right = &sc.right;
    in.triangulate = elas::soc::test::triangulate;
    const auto r = drv.run_frame(in);
    require_same(r.pipeline, run_ref(sc.left, sc.right, p));
    CHECK(r.stats.dense.frames == static_cast<std::uint32_t>(++k));
  }
  // Two interrupts a frame (support and dense S2MM), each seen once.
  CHECK(b.emu.interrupts() >= 4);
  for (const char* dev : {"elas_dma_support0", "elas_dma_dense0"}) {
    INFO(dev);
    const auto n = b.plat.irq_counters(dev);
    CHECK(n.waits == 2);
    CHECK(n.missed == 0);
    CHECK(n.duplicates == 0);
    CHECK(n.timeouts == 0);
  }
  // The driver kept the caches in step through the sysfs attributes.
  CHECK(b.tree.read("/sys/class/u-dma-buf/elas_buf0/sync_for_cpu") == "1");
  CHECK(b.tree.read("/sys/class/u-dma-buf/elas_buf0/sync_for_device") == "1");
  b.emu.stop();
  for (const auto& v : b.emu.soc().violations()) FAIL_CHECK("DMA model: " << v);
}

TEST_CASE("fake UIO: the pipelined driver over UioPlatform, in order and bit-exact", "[soc][uio][frames]") {
  FakeBoard b;
  ElasDriver drv(b.plat, patient());
  drv.open();
  PipelineParams p = drv.adopt_hardware(PipelineParams{});
  p.support.disp_num = p.dense.disp_num = 32;
  drv.configure(p);
  std::vector<elas::SynthScene> scenes;
  for (int k = 0; k < 4; ++k) scenes.push_back(elas::make_synth_scene(64, 40, static_cast<std::uint32_t>(20 + k)));
  elas::PipelineInputs tmpl;
  tmpl.triangulate = elas::soc::test::triangulate;
  elas::driver::PipelineOptions po;
  po.host_threads = 2;
  elas::driver::FramePipeline pipe({&drv}, tmpl, po);
  std::size_t next = 0;
  std::vector<elas::driver::PipelinedFrame> out;
  pipe.run(
      [&](elas::driver::StereoFrame& f) {
        if (next == scenes.size()) return false;
        f.left = scenes[next].left;
        f.right = scenes[next].right;
        ++next;
        return true;
      },
      [&](elas::driver::PipelinedFrame&& r) { out.push_back(std::move(r)); });
  REQUIRE(out.size() == scenes.size());
  for (std::size_t k = 0; k < out.size(); ++k) {
    INFO("frame " << k);
    CHECK(out[k].index == k);
    require_same(out[k].result.pipeline, run_ref(scenes[k].left, scenes[k].right, p));
  }
  for (const char* dev : {"elas_dma_support0", "elas_dma_dense0"}) {
    const auto n = b.plat.irq_counters(dev);
    CHECK(n.waits == scenes.size());
    CHECK(n.missed == 0);
    CHECK(n.duplicates == 0);
  }
  b.emu.stop();
  for (const auto& v : b.emu.soc().violations()) FAIL_CHECK("DMA model: " << v);
}
