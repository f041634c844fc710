// UioPlatform against a fake sysfs/dev tree (support/fake_uio_tree.hpp):
// discovery by name, map offsets, missing / extra / duplicate devices, the
// configuration file, the ID check through the real mapping, u-dma-buf
// carving and too-small buffers, cache sync attributes, and the interrupt
// protocol (unmask, poll with a recomputed timeout, EINTR, event counts).
// A whole frame through UioPlatform runs in verif/soc (test_uio_frame.cpp).
#include <catch2/catch.hpp>
#include <csignal>
#include <filesystem>
#include <functional>
#include <fcntl.h>
#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "elas/driver/axi_dma_regs.hpp"
#include "elas/driver/elas_driver.hpp"
#include "elas/driver/uio_platform.hpp"
#include "elas/regmap_generated.hpp"
#include "support/fake_uio_tree.hpp"

namespace r = elas::regmap;
namespace dma = elas::driver::axi_dma;
using elas::driver::ElasDriver;
using elas::driver::PlatformError;
using elas::driver::UioConfig;
using elas::driver::UioPlatform;
using elas::testing::FakeUioTree;
using Catch::Matchers::Contains;

namespace {

UioConfig fake_config(const FakeUioTree& t) {
  UioConfig c;
  c.root = t.root();
  c.fifo_interrupts = true;
  return c;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// The interrupt stand-in's device side: an event count into uioN.irq,
// the unmask words out of uioN.unmask.
void fire(const FakeUioTree& t, const std::string& node, std::uint32_t count) {
  const int fd = ::open(t.file("/dev/" + node + ".irq").c_str(), O_RDWR | O_NONBLOCK);
  REQUIRE(fd >= 0);
  REQUIRE(::write(fd, &count, 4) == 4);
  ::close(fd);
}
std::vector<std::uint32_t> unmasks(const FakeUioTree& t, const std::string& node) {
  const int fd = ::open(t.file("/dev/" + node + ".unmask").c_str(), O_RDWR | O_NONBLOCK);
  REQUIRE(fd >= 0);
  std::vector<std::uint32_t> v;
  std::uint32_t w = 0;
  while (::read(fd, &w, 4) == 4) v.push_back(w);
  ::close(fd);
  return v;
}

// Fires from another thread once the wait has begun.
std::thread fire_later(const FakeUioTree& t, const std::string& node, std::uint32_t count) {
  return std::thread([&t, node, count] {
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    const int fd = ::open(t.file("/dev/" + node + ".irq").c_str(), O_RDWR | O_NONBLOCK);
    if (fd >= 0) {
      if (::write(fd, &count, 4) != 4) std::perror("fire_later");
      ::close(fd);
    }
  });
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// A register file that behaves enough like the hardware for open(): the
// DMAs' DMACR.Reset self-clears. Logs every write.
class ResetClearingBus : public elas::driver::UioBusMonitor {
 public:
  explicit ResetClearingBus(FakeUioTree& t) : t_(t) {}
  void before_read(const std::string&, std::uint32_t) override {}
  void after_write(const std::string& node, std::uint32_t off) override {
    const std::uint32_t v = t_.peek(node, off);
    writes.push_back({node, off, v});
    if (t_.uio(node).name.find("dma") != std::string::npos && (off == dma::MM2S_DMACR || off == dma::S2MM_DMACR))
      t_.poke(node, off, v & ~dma::CR_RESET);
  }
  struct Write {
    std::string node;
    std::uint32_t offset, value;
  };
  std::vector<Write> writes;

 private:
  FakeUioTree& t_;
};

}  // namespace

TEST_CASE("uio: devices by name, map index and in-page offset, extra devices ignored", "[uio]") {
  FakeUioTree t;
  t.add_uio({"axi_gpio_leds", 0x41200000, 0x1000});  // someone else's device: uio0
  t.add_pair(0);
  const std::string probe = t.add_uio({"elas_probe", 0x43D00100, 0x100, 0x100, 1});
  UioConfig c = fake_config(t);
  c.uio_maps["elas_probe"] = 1;
  UioPlatform plat(c);
  CHECK(plat.nodes().size() == 7);
  CHECK(plat.node_of("elas_support0") == "uio1");
  CHECK(plat.node_of("elas_dma_grid0") == "uio5");
  CHECK(plat.window("elas_support0").read32(r::REG_ID) == r::ID_SUPPORT);
  CHECK(plat.window("elas_dense0").read32(r::REG_ID) == r::ID_DENSE);
  CHECK(plat.window("elas_dense0").read32(r::REG_WINDOW) == 5);
  // Map 1 of the node starts one page in, its registers 0x100 into that page.
  auto& w = plat.window("elas_probe");
  w.write32(0x10, 0xCAFEF00D);
  CHECK(t.peek(probe, 0x10) == 0xCAFEF00D);
  CHECK(t.reg_file_offset(probe, 0x10) == static_cast<std::size_t>(::sysconf(_SC_PAGESIZE)) + 0x110);
  t.poke(probe, 0xFC, 0x12345678);
  CHECK(w.read32(0xFC) == 0x12345678);
  // Outside the 0x100-byte map, or unaligned: refused before any access.
  CHECK_THAT(error_of([&] { w.read32(0x100); }), Contains("elas_probe: register offset 0x100 outside its 0x100-byte"));
  CHECK_THAT(error_of([&] { w.write32(0x2, 0); }), Contains("not word aligned"));
  // The DMA windows are 64 KiB: the S2MM registers are reachable.
  plat.window("elas_dma_dense0").write32(dma::S2MM_LENGTH, 77);
  CHECK(t.peek("uio4", dma::S2MM_LENGTH) == 77);
}

TEST_CASE("uio: missing, duplicate and misnamed devices are named with what was found", "[uio]") {
  SECTION("no UIO at all") {
    FakeUioTree t;
    std::filesystem::remove_all(t.root() + "/sys/class/uio");
    CHECK_THAT(error_of([&] { UioPlatform p(fake_config(t)); }),
               Contains("/sys/class/uio: cannot list UIO devices") && Contains("CONFIG_UIO_PDRV_GENIRQ"));
  }
  SECTION("a device missing") {
    FakeUioTree t;
    t.add_uio({"elas_support0", 0x43C00000, 0x1000});
    t.add_uio({"elas_dense0", 0x43C10000, 0x1000});
    UioPlatform plat(fake_config(t));
    const std::string e = error_of([&] { ElasDriver drv(plat); });
    CHECK_THAT(e, Contains("elas_dma_support0: no UIO device of this name"));
    CHECK_THAT(e, Contains("found: elas_support0 (uio0), elas_dense0 (uio1)"));
  }
  SECTION("two nodes with one name") {
    FakeUioTree t;
    t.add_pair(0);
    t.add_uio({"elas_dense0", 0x43E00000, 0x1000});
    UioPlatform plat(fake_config(t));
    CHECK_THAT(error_of([&] { plat.window("elas_dense0"); }),
               Contains("elas_dense0: 2 UIO devices carry this name (uio1, uio5)"));
  }
  SECTION("other names through the configuration") {
    FakeUioTree t;
    t.add_uio({"pl_support", 0x43C00000, 0x1000});
    t.poke("uio0", r::REG_ID, r::ID_SUPPORT);
    UioConfig c = UioConfig::parse("# another board\nuio elas_support0 = pl_support  # core 0\n", "board.conf");
    c.root = t.root();
    UioPlatform plat(c);
    CHECK(plat.window("elas_support0").read32(r::REG_ID) == r::ID_SUPPORT);
    CHECK_THAT(error_of([&] { plat.window("elas_dense0"); }), Contains("elas_dense0: no UIO device"));
    c.uio_names["elas_dense0"] = "pl_dense";
    UioPlatform plat2(c);
    CHECK_THAT(error_of([&] { plat2.window("elas_dense0"); }),
               Contains("elas_dense0 (UIO name pl_dense): no UIO device of this name"));
  }
}

TEST_CASE("uio: the configuration file", "[uio]") {
  const UioConfig c = UioConfig::parse(
      "root = /tmp/x\nsync = o_sync\nuio elas_dma_grid1 = grid_dma:2\nudmabuf elas_buf0 = udmabuf0\n", "b.conf");
  CHECK(c.root == "/tmp/x");
  CHECK(c.sync == UioConfig::Sync::kOSync);
  CHECK(c.uio_names.at("elas_dma_grid1") == "grid_dma");
  CHECK(c.uio_maps.at("elas_dma_grid1") == 2);
  CHECK(c.udmabuf_names.at("elas_buf0") == "udmabuf0");
  CHECK(UioConfig::parse("", "e").sync == UioConfig::Sync::kSysfs);  // the default: cached + sysfs sync
  CHECK_THAT(error_of([] { UioConfig::parse("\nfoo = 1\n", "b.conf"); }), Contains("b.conf:2: unknown setting 'foo'"));
  CHECK_THAT(error_of([] { UioConfig::parse("sync = fast\n", "b.conf"); }),
             Contains("b.conf:1: sync is 'sysfs' or 'o_sync', not 'fast'"));
  CHECK_THAT(error_of([] { UioConfig::parse("uio x = y:9\n", "b.conf"); }), Contains("b.conf:1: map index '9'"));
  CHECK_THAT(error_of([] { UioConfig::parse("uio x\n", "b.conf"); }), Contains("b.conf:1: expected 'key = value'"));
  CHECK_THAT(error_of([] { UioConfig::load("/nonexistent/board.conf"); }), Contains("/nonexistent/board.conf: cannot read"));
}

TEST_CASE("uio: the driver reads the cores' ID through the mapping and refuses a wrong one", "[uio]") {
  FakeUioTree t;
  t.add_pair(0);
  t.poke("uio0", r::REG_ID, r::ID_DENSE);  // a dense core where the support core should be
  UioPlatform plat(fake_config(t));
  ElasDriver drv(plat);
  CHECK_THAT(error_of([&] { drv.open(); }), Contains("elas_support0: ID is 0x454C4445, expected 0x454C5355"));
  t.poke("uio0", r::REG_ID, r::ID_SUPPORT);
  t.poke("uio1", r::REG_VERSION, 0x00020000);
  CHECK_THAT(error_of([&] { drv.open(); }), Contains("elas_dense0: VERSION is 0x00020000"));
}

TEST_CASE("uio: buffers carved from u-dma-buf, a short one named with both sizes", "[uio]") {
  FakeUioTree t;
  t.add_udmabuf("elas_buf0", 0x38000000, 64 * 1024);
  UioPlatform plat(fake_config(t));
  const auto frame = plat.buffer("elas_buf0/frame", 10000);
  CHECK(frame.phys == 0x38000000);
  CHECK(frame.size == 12288);
  const auto rec = plat.buffer("elas_buf0/records", 5000);
  CHECK(rec.phys == 0x38000000 + 12288);
  CHECK(rec.cpu == frame.cpu + 12288);
  // The mapping is the device: what the CPU writes is in /dev/elas_buf0.
  rec.cpu[5] = 0xA5;
  CHECK(static_cast<unsigned char>(t.read("/dev/elas_buf0")[12288 + 5]) == 0xA5);
  CHECK(plat.buffer("elas_buf0/frame", 9000).phys == frame.phys);  // the same again
  const auto grown = plat.buffer("elas_buf0/frame", 20000);       // new space, nothing moves
  CHECK(grown.phys == 0x38000000 + 12288 + 8192);
  CHECK(plat.buffer("elas_buf0/records", 10).phys == rec.phys);
  CHECK_THAT(error_of([&] { plat.buffer("elas_buf0/disp", 40000); }),
             Contains("elas_buf0/disp: needs 40960 bytes, but u-dma-buf elas_buf0 has 65536 bytes with 24576 left") &&
                 Contains("carved: frame 20480, records 8192"));
  CHECK_THAT(error_of([&] { plat.buffer("elas_buf1/frame", 10); }),
             Contains("u-dma-buf elas_buf1:") && Contains("device-name = \"elas_buf1\""));
  CHECK_THAT(error_of([&] { plat.buffer("frame", 10); }), Contains("frame: a buffer name is <u-dma-buf pool>/<part>"));
}

TEST_CASE("uio: a u-dma-buf too small for the frame stops the driver before any DMA starts", "[uio]") {
  FakeUioTree t;
  t.add_pair(0);
  t.add_udmabuf("elas_buf0", 0x38000000, 16 * 1024);
  ResetClearingBus bus(t);
  UioConfig c = fake_config(t);
  c.monitor = &bus;
  UioPlatform plat(c);
  ElasDriver drv(plat);
  drv.open();
  elas::PipelineParams p = drv.adopt_hardware({});
  p.support.lr_en = false;
  drv.configure(p);
  elas::ImageU8 img(64, 48, 0);
  elas::PipelineInputs in;
  in.left = in.right = &img;
  bus.writes.clear();
  CHECK_THAT(error_of([&] { drv.run_frame(in); }),
             Contains("elas_buf0/records: needs 12288 bytes, but u-dma-buf elas_buf0 has 16384 bytes with 4096 left"));
  for (const auto& w : bus.writes) {
    INFO(w.node << " +" << w.offset << " = " << w.value);
    CHECK(w.offset != dma::MM2S_LENGTH);
    CHECK(w.offset != dma::S2MM_LENGTH);
    CHECK(!(w.offset == r::REG_CTRL && (w.value & r::CTRL_START)));
  }
}

TEST_CASE("uio: cache maintenance through the u-dma-buf sync attributes, none with O_SYNC", "[uio]") {
  FakeUioTree t;
  t.add_udmabuf("elas_buf0", 0x38000000, 64 * 1024);
  const std::string s = "/sys/class/u-dma-buf/elas_buf0/";
  {
    UioPlatform plat(fake_config(t));
    plat.buffer("elas_buf0/frame", 4096);
    const auto rec = plat.buffer("elas_buf0/records", 4096);
    plat.sync_for_device(rec, 100, 50);  // whole cache lines around [4196, 4246)
    CHECK(t.read(s + "sync_offset") == "4160");
    CHECK(t.read(s + "sync_size") == "128");
    CHECK(t.read(s + "sync_direction") == "1");
    CHECK(t.read(s + "sync_for_device") == "1");
    plat.sync_for_cpu(rec, 0, 4096);
    CHECK(t.read(s + "sync_offset") == "4096");
    CHECK(t.read(s + "sync_size") == "4096");
    CHECK(t.read(s + "sync_direction") == "2");
    CHECK(t.read(s + "sync_for_cpu") == "1");
    CHECK_THAT(error_of([&] { plat.sync_for_cpu(rec, 4000, 200); }), Contains("outside the buffer"));
  }
  for (const char* a : {"sync_offset", "sync_size", "sync_direction", "sync_for_cpu", "sync_for_device"})
    t.write(s + a, "0\n");
  UioConfig c = fake_config(t);
  c.sync = UioConfig::Sync::kOSync;
  UioPlatform plat(c);
  const auto b = plat.buffer("elas_buf0/frame", 4096);
  plat.sync_for_device(b, 0, 4096);
  plat.sync_for_cpu(b, 0, 4096);
  CHECK(t.read(s + "sync_for_device") == "0\n");
  CHECK(t.read(s + "sync_for_cpu") == "0\n");
}

TEST_CASE("uio: interrupts: unmask, event counts, duplicates, missed and drained events, timeouts", "[uio]") {
  FakeUioTree t;
  t.add_pair(0);
  t.write("/sys/class/uio/uio3/event", "7\n");  // elas_dma_dense0 has counted 7 interrupts since boot
  UioPlatform plat(fake_config(t));
  const std::string dev = "elas_dma_dense0", node = "uio3";
  using std::chrono::milliseconds;

  // Nothing fires: false after the whole timeout, one unmask written.
  auto t0 = std::chrono::steady_clock::now();
  CHECK_FALSE(plat.wait_irq(dev, milliseconds(40)));
  CHECK(ms_since(t0) >= 40);
  CHECK(unmasks(t, node) == std::vector<std::uint32_t>{1});
  CHECK(plat.irq_counters(dev).timeouts == 1);

  // The next count, arriving while the wait runs: an event.
  std::thread dev_side = fire_later(t, node, 8);
  t0 = std::chrono::steady_clock::now();
  CHECK(plat.wait_irq(dev, milliseconds(5000)));
  dev_side.join();
  CHECK(ms_since(t0) < 4000);
  CHECK(unmasks(t, node).size() == 1);
  auto n = plat.irq_counters(dev);
  CHECK(n.waits == 1);
  CHECK(n.missed == 0);

  // An event counted while nobody waited is drained and the line
  // re-enabled: a device whose status was cleared meanwhile does not fire
  // again, so nothing stale is taken for the next completion.
  fire(t, node, 9);
  CHECK_FALSE(plat.wait_irq(dev, milliseconds(30)));
  CHECK(plat.irq_counters(dev).drained == 1);
  // The same count again is no new interrupt: the wait runs out.
  dev_side = fire_later(t, node, 9);
  CHECK_FALSE(plat.wait_irq(dev, milliseconds(200)));
  dev_side.join();
  CHECK(plat.irq_counters(dev).duplicates == 1);
  // A jump by three: two events were never seen one by one.
  dev_side = fire_later(t, node, 12);
  CHECK(plat.wait_irq(dev, milliseconds(5000)));
  dev_side.join();
  n = plat.irq_counters(dev);
  CHECK(n.missed == 2);
  CHECK(n.waits == 2);
  CHECK(n.timeouts == 3);

  // wait_any: whichever fires; every line is enabled.
  unmasks(t, "uio2");
  dev_side = fire_later(t, "uio4", 1);
  CHECK(plat.wait_any({"elas_dma_support0", "elas_dma_grid0"}, milliseconds(5000)) == 1);
  dev_side.join();
  CHECK(unmasks(t, "uio2").size() == 1);
  CHECK(plat.wait_any({"elas_dma_support0", "elas_dma_grid0"}, milliseconds(20)) == -1);
}

namespace {
std::atomic<int> g_signals{0};
void on_signal(int) { g_signals.fetch_add(1); }
}  // namespace

TEST_CASE("uio: signals during the wait: poll retried with the time left, no early return", "[uio]") {
  FakeUioTree t;
  t.add_pair(0);
  UioPlatform plat(fake_config(t));
  plat.window("elas_dense0");
  struct sigaction sa {};
  sa.sa_handler = on_signal;  // no SA_RESTART: poll() returns EINTR
  sigemptyset(&sa.sa_mask);
  struct sigaction old {};
  REQUIRE(::sigaction(SIGUSR1, &sa, &old) == 0);
  g_signals = 0;
  const pthread_t waiter = ::pthread_self();
  std::atomic<bool> done{false};
  std::thread pester([&] {
    // At most 2 s: a wait that restarted its full timeout on every signal
    // would outlast it.
    const auto start = std::chrono::steady_clock::now();
    while (!done && std::chrono::steady_clock::now() - start < std::chrono::seconds(2)) {
      ::pthread_kill(waiter, SIGUSR1);
      std::this_thread::sleep_for(std::chrono::milliseconds(7));
    }
  });
  const auto t0 = std::chrono::steady_clock::now();
  const bool got = plat.wait_irq("elas_dense0", std::chrono::milliseconds(150));
  const double ms = ms_since(t0);
  done = true;
  pester.join();
  ::sigaction(SIGUSR1, &old, nullptr);
  CHECK_FALSE(got);
  CHECK(ms >= 150);
  CHECK(ms < 1500);
  CHECK(g_signals > 3);
}
