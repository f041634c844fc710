// The driver's checks against a platform of plain register files: what it
// refuses, with which message, before any frame runs. (Whole frames run in
// verif/soc against the simulated SoC.)
#include <catch2/catch.hpp>
#include <algorithm>
#include <map>
#include <memory>

#include "elas/driver/elas_driver.hpp"
#include "elas/regmap_generated.hpp"

namespace r = elas::regmap;
using elas::driver::DmaBuffer;
using elas::driver::ElasDriver;
using elas::driver::HardwareError;
using elas::driver::PlatformError;
using elas::driver::RegisterWindow;

namespace {

// A register file: reads return what was preset or last written.
class FakeWindow : public RegisterWindow {
 public:
  explicit FakeWindow(std::string name) : name_(std::move(name)) {}
  std::uint32_t read32(std::uint32_t off) override {
    const auto it = regs.find(off);
    return it == regs.end() ? 0 : it->second;
  }
  void write32(std::uint32_t off, std::uint32_t v) override {
    writes.emplace_back(off, v);
    // CTRL writes (START, SOFT_RESET) and DMACR.Reset self-clear.
    if (!(name_.find("dma") == std::string::npos && off == r::REG_CTRL) &&
        !(name_.find("dma") != std::string::npos && (off == 0x00 || off == 0x30)))
      regs[off] = v;
  }
  const std::string& name() const override { return name_; }
  std::map<std::uint32_t, std::uint32_t> regs;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> writes;

 private:
  std::string name_;
};

class FakePlatform : public elas::driver::Platform {
 public:
  FakePlatform() {
    for (const char* n : {"elas_support0", "elas_dense0", "elas_dma_support0", "elas_dma_dense0", "elas_dma_grid0"})
      windows[n] = std::make_unique<FakeWindow>(n);
    auto& s = *windows["elas_support0"];
    s.regs = {{r::REG_ID, r::ID_SUPPORT}, {r::REG_VERSION, r::VERSION}, {r::REG_MAX_WIDTH, 2048},
              {r::REG_MAX_HEIGHT, 2047},  {r::REG_NUM_DISP, 128},         {r::REG_WINDOW, 9},
              {r::REG_PARAM_A, 4},        {r::REG_PARAM_B, 8}};
    auto& d = *windows["elas_dense0"];
    d.regs = {{r::REG_ID, r::ID_DENSE}, {r::REG_VERSION, r::VERSION}, {r::REG_MAX_WIDTH, 2048},
              {r::REG_MAX_HEIGHT, 2047}, {r::REG_NUM_DISP, 128},       {r::REG_WINDOW, 5},
              {r::REG_PARAM_A, 512},     {r::REG_PARAM_B, 7}};
  }
  RegisterWindow& window(const std::string& dev) override {
    const auto it = windows.find(dev);
    if (it == windows.end()) throw PlatformError("fake: no device " + dev);
    return *it->second;
  }
  DmaBuffer buffer(const std::string& name, std::size_t bytes) override { return {name, nullptr, 0, bytes}; }
  void sync_for_device(const DmaBuffer&, std::size_t, std::size_t) override {}
  void sync_for_cpu(const DmaBuffer&, std::size_t, std::size_t) override {}
  bool wait_irq(const std::string&, std::chrono::microseconds) override { return false; }
  std::uint64_t now_ns() override { return 0; }
  FakeWindow& w(const std::string& dev) { return *windows.at(dev); }
  std::map<std::string, std::unique_ptr<FakeWindow>> windows;
};

std::string open_error(FakePlatform& plat) {
  ElasDriver drv(plat);
  try {
    drv.open();
  } catch (const HardwareError& e) {
    return e.what();
  }
  return "opened";
}

}  // namespace

TEST_CASE("driver: open refuses a core that is not what it drives, naming the register and both values", "[driver]") {
  {
    FakePlatform plat;
    CHECK(open_error(plat) == "opened");
  }
  {
    FakePlatform plat;
    plat.w("elas_support0").regs[r::REG_ID] = r::ID_DENSE;
    CHECK_THAT(open_error(plat),
               Catch::StartsWith("elas_support0: ID is 0x454C4445, expected 0x454C5355"));
  }
  {
    FakePlatform plat;
    plat.w("elas_dense0").regs[r::REG_VERSION] = 0x00020000;
    CHECK_THAT(open_error(plat), Catch::StartsWith("elas_dense0: VERSION is 0x00020000, this driver needs major"));
  }
  {
    FakePlatform plat;
    plat.w("elas_dense0").regs[r::REG_NUM_DISP] = 64;
    CHECK_THAT(open_error(plat), Catch::Contains("NUM_DISP is 128 but elas_dense0: NUM_DISP is 64"));
  }
  {
    FakePlatform plat;
    plat.windows.erase("elas_dma_grid0");
    CHECK_THROWS_WITH(ElasDriver(plat), Catch::Contains("elas_dma_grid0"));
  }
}

TEST_CASE("driver: open resets the DMAs and soft-resets the cores", "[driver]") {
  FakePlatform plat;
  ElasDriver drv(plat);
  drv.open();
  for (const char* dma : {"elas_dma_support0", "elas_dma_dense0", "elas_dma_grid0"}) {
    const auto& wr = plat.w(dma).writes;
    REQUIRE_FALSE(wr.empty());
    CHECK(wr.front() == std::make_pair(0x00u, 0x4u));  // MM2S_DMACR.Reset (the whole engine)
  }
  for (const char* core : {"elas_support0", "elas_dense0"}) {
    const auto& wr = plat.w(core).writes;
    CHECK(std::find(wr.begin(), wr.end(), std::make_pair(r::REG_CTRL, r::CTRL_SOFT_RESET)) != wr.end());
  }
}

TEST_CASE("driver: configure checks the parameters against the cores", "[driver]") {
  FakePlatform plat;
  ElasDriver drv(plat);
  drv.open();
  const elas::PipelineParams base = drv.adopt_hardware({});
  CHECK(base.synth.num_disp == 128);
  CHECK(base.synth.incon_win == 4);
  CHECK(base.synth.max_plane_radius == 7);
  CHECK_NOTHROW(drv.configure(base));
  auto err = [&](elas::PipelineParams p) -> std::string {
    try {
      drv.configure(p);
    } catch (const HardwareError& e) {
      return e.what();
    }
    return "accepted";
  };
  elas::PipelineParams p = base;
  p.support.window = 7;
  CHECK(err(p) == "elas_support0: WINDOW is 9, the pipeline's support window is 7");
  p = base;
  p.dense.window = 7;
  p.dense.pen = elas::default_penalties(7).pen;
  CHECK(err(p) == "elas_dense0: WINDOW is 5, the pipeline's dense window is 7");
  p = base;
  elas::set_disparities(p, 64);
  CHECK(err(p) == "elas_support0: NUM_DISP is 128, the pipeline is set up for D = 64");
  p = base;
  p.synth.incon_win = 3;
  p.support.min_support = 12;
  CHECK(err(p) == "elas_support0: PARAM_A (INCON_WIN) is 4, the pipeline's INCON_WIN is 3");
  // run_frame before configure, and frames beyond the cores' maxima
  ElasDriver fresh(plat);
  fresh.open();
  elas::ImageU8 img(64, 32);
  elas::PipelineInputs in;
  in.left = in.right = &img;
  CHECK_THROWS_WITH(fresh.run_frame(in), "driver: run_frame before configure");
  plat.w("elas_dense0").regs[r::REG_MAX_WIDTH] = 32;
  ElasDriver small(plat);
  small.open();
  CHECK(small.adopt_hardware({}).synth.max_width == 32);  // the smaller of the two cores
  small.configure(base);  // parameters that allow 2048: the register check still holds
  CHECK_THROWS_WITH(small.run_frame(in), "elas_dense0: MAX_WIDTH is 32, the frame's width is 64");
}

TEST_CASE("driver: a frame wider than MaxGridCols cells is refused naming PARAM_A", "[driver]") {
  FakePlatform plat;
  plat.w("elas_dense0").regs[r::REG_PARAM_A] = 8;
  ElasDriver drv(plat);
  drv.open();
  elas::PipelineParams p = drv.adopt_hardware({});
  p.dense.grid_size = 8;
  drv.configure(p);
  elas::ImageU8 img(72, 32);
  elas::PipelineInputs in;
  in.left = in.right = &img;
  CHECK_THROWS_WITH(drv.run_frame(in),
                    "elas_dense0: PARAM_A (MaxGridCols) is 8, a 72-pixel row at GRID_SIZE 8 has 9 cells");
}
