// The simulated SoC: the verilated accelerators (elas_support and
// elas_dense at D = 128, MaxWidth 2048) with their AXI DMAs (axi_dma_model),
// the DDR (memory_model) and the AXI4-Lite control path, behind the same
// driver::Platform interface that the board implements with UIO. One or two
// accelerator pairs; device names as on the board (docs/driver.md).
//
// Clocking: one PL clock for everything. A core and the DMA channel ends
// bound to its ports form a clock group; a group whose core has made no
// handshake and seen no register access for HoldCycles is clock-gated (not
// evaluated) until the next register access to it or its DMAs. An idle core
// does nothing on a clock edge, so gating changes no result and no counter;
// it only saves simulation time (the support core is idle through the
// dense pass and vice versa). HoldCycles exceeds the longest stretch a busy
// core can go without a handshake (its flush rows at MaxWidth).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "axi_dma_model.hpp"
#include "elas/driver/platform.hpp"
#include "memory_model.hpp"

namespace elas::soc {

struct SimConfig {
  int pairs = 1;
  std::uint64_t seed = 1;
  double clock_hz = 200e6;             // the PL clock the times are reported at
  double bytes_per_cycle = 8;          // per DMA channel (64-bit HP port)
  double wait_prob = 0;                // random memory wait states
  int max_start_gap = 0;               // random DMA start latency, cycles
  std::uint64_t memory_base = 0x10000000;
  std::size_t memory_bytes = std::size_t{512} << 20;
  int dma_register_cycles = 4;         // cycles one access to a DMA register takes
};

// Statistics of one DMA channel.
struct SimChannelStats {
  std::string channel;  // "<device> MM2S|S2MM"
  DmaChannelStats stats;
};

class ClockGroup;

class SimPlatform : public driver::Platform {
 public:
  explicit SimPlatform(SimConfig cfg = {});
  ~SimPlatform() override;

  // ---- driver::Platform
  driver::RegisterWindow& window(const std::string& device) override;
  driver::DmaBuffer buffer(const std::string& name, std::size_t bytes) override;
  void sync_for_device(const driver::DmaBuffer&, std::size_t, std::size_t) override {}  // coherent model
  void sync_for_cpu(const driver::DmaBuffer&, std::size_t, std::size_t) override {}
  bool wait_irq(const std::string& device, std::chrono::microseconds timeout) override;
  std::uint64_t now_ns() override;

  // ---- the simulation
  std::uint64_t cycles() const { return cycle_; }
  // Cycles in which each clock group was evaluated (the rest were gated).
  std::vector<std::pair<std::string, std::uint64_t>> evaluated_cycles() const;
  std::vector<SimChannelStats> dma_stats() const;
  // Every PG021 violation any DMA model recorded (the driver must cause none).
  std::vector<std::string> violations() const;
  MemoryModel& memory() { return mem_; }
  int allocations() const { return mem_.allocations(); }
  const SimConfig& config() const { return cfg_; }

  // ---- fault injection
  // Called for every register write to `device`: returns the value to write,
  // or nothing to drop the write.
  using WriteFilter = std::function<std::optional<std::uint32_t>(std::uint32_t offset, std::uint32_t value)>;
  void set_write_filter(const std::string& device, WriteFilter f);
  void clear_faults();
  // The device's interrupt line reads low whatever the device does.
  void hold_irq_low(const std::string& device, bool hold);

 private:
  class CoreWindow;
  class DmaWindow;
  struct Pair;
  friend class CoreWindow;
  friend class DmaWindow;
  void step();
  void step(int n) {
    for (int i = 0; i < n; ++i) step();
  }
  bool any_group_active() const;
  std::optional<std::uint32_t> filter(const std::string& device, std::uint32_t offset, std::uint32_t value);
  bool irq_line(const std::string& device);

  SimConfig cfg_;
  std::uint64_t cycle_ = 0;
  MemoryModel mem_;
  std::vector<std::unique_ptr<ClockGroup>> groups_;
  std::vector<std::unique_ptr<Pair>> pairs_;
  std::map<std::string, std::unique_ptr<driver::RegisterWindow>> windows_;
  std::map<std::string, std::function<bool()>> irqs_;
  std::map<std::string, WriteFilter> filters_;
  std::map<std::string, bool> irq_held_low_;
};

}  // namespace elas::soc
