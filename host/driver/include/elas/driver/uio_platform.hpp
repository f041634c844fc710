// The board's Platform: register windows and interrupts through Linux UIO
// (uio_pdrv_genirq), DMA buffers carved from u-dma-buf devices.
//
// Devices are found by name: /sys/class/uio/uioN/name, map M of a device
// from /sys/class/uio/uioN/maps/mapM/{addr,size,offset}, mapped with
// mmap(M * page size) on /dev/uioN. Buffers "<pool>/<part>" come from the
// u-dma-buf device of the pool (/dev/<device>, phys_addr and size from
// /sys/class/u-dma-buf/<device>/). Every path is below one root, so tests
// run against a fake tree of regular files. docs/board.md describes the
// board side; docs/driver.md the Platform contract.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "elas/driver/platform.hpp"

namespace elas::driver {

// Told of every register access, around the volatile load or store: the
// fake-UIO frame's emulator (verif/soc) uses it to process a write before
// the driver's next access, as the AXI interconnect orders accesses on the
// board. Never set on the board.
class UioBusMonitor {
 public:
  virtual ~UioBusMonitor() = default;
  // `node`: the UIO node ("uio3"); `offset`: byte offset in its window.
  virtual void before_read(const std::string& node, std::uint32_t offset) = 0;
  virtual void after_write(const std::string& node, std::uint32_t offset) = 0;
};

struct UioConfig {
  // Prefix of every /sys and /dev path ("/" on the board).
  std::string root = "/";
  // The driver's device name -> the UIO name in /sys/class/uio/uioN/name;
  // a device not listed is looked up under its own name.
  std::map<std::string, std::string> uio_names;
  // UIO map index per driver device (default 0: the node's first reg).
  std::map<std::string, int> uio_maps;
  // Buffer pool (the part of a buffer name before '/') -> u-dma-buf device
  // name; a pool not listed is the device of its own name.
  std::map<std::string, std::string> udmabuf_names;
  // How CPU and DMA agree on buffer contents (Zynq HP ports are not
  // coherent): kSysfs (default) keeps the mapping cached and writes
  // sync_offset/sync_size/sync_direction + sync_for_device / sync_for_cpu;
  // kOSync opens the u-dma-buf with O_SYNC (uncached, per its sync-mode)
  // and the sync calls do nothing.
  enum class Sync { kSysfs, kOSync };
  Sync sync = Sync::kSysfs;

  // ---- test stand-ins (never on the board)
  // Interrupts through two FIFOs per node instead of /dev/uioN itself:
  // /dev/uioN.irq (the 32-bit event counts, read with poll) and
  // /dev/uioN.unmask (the 32-bit 1 that re-enables the line); a regular
  // file can be mapped but not polled.
  bool fifo_interrupts = false;
  UioBusMonitor* monitor = nullptr;

  // The board tool's configuration file (docs/board.md):
  //   root = /                         sync = sysfs | o_sync
  //   uio <driver device> = <UIO name>[:<map index>]
  //   udmabuf <pool> = <u-dma-buf device name>
  // '#' starts a comment. Throws PlatformError naming `origin`:line.
  static UioConfig parse(const std::string& text, const std::string& origin);
  static UioConfig load(const std::string& path);
};

// Interrupt bookkeeping of one UIO node, from the event counts it returned.
struct UioIrqCounters {
  std::uint64_t waits = 0;       // waits that returned an event
  std::uint64_t timeouts = 0;    // waits that ran out of time
  std::uint64_t missed = 0;      // count advanced by more than one in a read: events never seen one by one
  std::uint64_t duplicates = 0;  // a read that returned the count already seen (not taken as an event)
  std::uint64_t drained = 0;     // events counted while nobody waited (after a timeout, or a line
                                 // that fired during another device's wait), drained before re-enabling
};

// One UIO device as found in sysfs.
struct UioNode {
  std::string node;  // "uio3"
  std::string name;  // its /sys/class/uio/uio3/name
};

class UioPlatform : public Platform {
 public:
  // Scans <root>/sys/class/uio; devices are opened and mapped on first use.
  explicit UioPlatform(UioConfig cfg = {});
  ~UioPlatform() override;
  UioPlatform(const UioPlatform&) = delete;
  UioPlatform& operator=(const UioPlatform&) = delete;

  RegisterWindow& window(const std::string& device) override;
  DmaBuffer buffer(const std::string& name, std::size_t bytes) override;
  void sync_for_device(const DmaBuffer& b, std::size_t offset, std::size_t bytes) override;
  void sync_for_cpu(const DmaBuffer& b, std::size_t offset, std::size_t bytes) override;
  bool wait_irq(const std::string& device, std::chrono::microseconds timeout) override;
  int wait_any(const std::vector<std::string>& devices, std::chrono::microseconds timeout) override;
  std::uint64_t now_ns() override;

  const std::vector<UioNode>& nodes() const { return nodes_; }
  // The UIO node a driver device resolves to ("uio3"); throws like window().
  std::string node_of(const std::string& device) const;
  UioIrqCounters irq_counters(const std::string& device);
  const UioConfig& config() const { return cfg_; }

 private:
  class Window;
  struct Device;
  struct Pool;
  Device& device(const std::string& name);
  Pool& pool(const std::string& pool_name);
  void sync(const DmaBuffer& b, std::size_t offset, std::size_t bytes, bool for_device);
  std::string path(const std::string& p) const;

  UioConfig cfg_;
  std::vector<UioNode> nodes_;
  std::mutex mu_;
  std::map<std::string, std::unique_ptr<Device>> devices_;
  std::map<std::string, std::unique_ptr<Pool>> pools_;
};

}  // namespace elas::driver
