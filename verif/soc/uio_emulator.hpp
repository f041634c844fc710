// The SoC behind a fake UIO tree (host/tests/support/fake_uio_tree.hpp),
// for a whole frame through UioPlatform without hardware: the simulated
// SoC (SimPlatform: the verilated cores, the AXI DMA models) plays the
// devices whose register windows the real UioPlatform code has mapped from
// the tree's files, its DMAs reach the u-dma-buf files' memory at their
// phys_addr, and a thread runs its clock and raises interrupts through the
// stand-in FIFOs the way uio_pdrv_genirq does (an event per enabled,
// asserted level line; the line masked until the next 32-bit 1).
//
// The emulator is UioPlatform's bus monitor: told of every access, it
// loads a written word from its own mapping of the node file and applies
// it to the model, and stores the model's value into the file before a
// read. docs/board.md says what this does not cover.
#pragma once

#include <atomic>
#include <exception>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "elas/driver/uio_platform.hpp"
#include "sim_platform.hpp"
#include "support/fake_uio_tree.hpp"

namespace elas::soc {

class UioEmulator : public driver::UioBusMonitor {
 public:
  // Every node of `tree` named like a device of the SoC is played by it;
  // every u-dma-buf of the tree becomes DDR at its phys_addr.
  UioEmulator(elas::testing::FakeUioTree& tree, SimConfig cfg);
  ~UioEmulator() override;
  UioEmulator(const UioEmulator&) = delete;
  UioEmulator& operator=(const UioEmulator&) = delete;

  void before_read(const std::string& node, std::uint32_t offset) override;
  void after_write(const std::string& node, std::uint32_t offset) override;

  // Interrupts delivered through the stand-in, all nodes.
  std::uint64_t interrupts() const { return interrupts_.load(); }
  // Stops the clock thread; afterwards the SoC may be inspected.
  void stop();
  SimPlatform& soc() { return soc_; }

 private:
  struct Node;
  Node& node(const std::string& name);
  void run();
  void deliver();  // with the mutex held
  void check_clock() const;

  SimPlatform soc_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::map<std::string, Node*> by_name_;
  std::vector<std::pair<std::uint8_t*, std::size_t>> buffers_;  // mapped u-dma-buf files
  std::mutex mu_;
  std::atomic<int> bus_waiting_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> interrupts_{0};
  std::exception_ptr failed_;  // the clock thread's error, under the mutex
  std::thread clock_;
};

}  // namespace elas::soc
