// The SoC's DDR as the DMAs see it: a physical address window, a bump
// allocator standing for u-dma-buf, address errors, and the bandwidth of
// one HP port (bytes per cycle, random wait states).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "elas/driver/platform.hpp"

namespace elas::soc {

// AXI response of a memory access.
enum class AxiResp { kOkay, kSlvErr, kDecErr };

class MemoryModel {
 public:
  // [base, base + size) decodes to DDR; everything else is DECERR.
  MemoryModel(std::uint64_t base, std::size_t size);

  std::uint64_t base() const { return base_; }
  std::size_t size() const { return size_; }

  // Response for an access of `bytes` at `addr`: DECERR outside the window,
  // SLVERR inside a range marked faulty, OKAY otherwise.
  AxiResp access(std::uint64_t addr, std::size_t bytes) const;
  // Host pointer of an address that access() accepted.
  std::uint8_t* host(std::uint64_t addr) { return mem_.get() + (addr - base_); }

  // A range whose accesses answer SLVERR (a fault test's broken slave).
  void mark_faulty(std::uint64_t addr, std::size_t bytes) { faulty_.push_back({addr, bytes}); }
  void clear_faults() { faulty_.clear(); }

  // u-dma-buf stand-in: named buffers, allocated once, 4 KiB aligned; asking
  // again for a name returns the same buffer, or a new larger one when it
  // has grown (the old space is not reused).
  driver::DmaBuffer buffer(const std::string& name, std::size_t bytes);
  int allocations() const { return allocations_; }

 private:
  struct Deleter {
    void operator()(std::uint8_t* p) const { std::free(p); }
  };
  std::uint64_t base_;
  std::size_t size_;
  std::unique_ptr<std::uint8_t, Deleter> mem_;
  std::vector<std::pair<std::uint64_t, std::size_t>> faulty_;
  std::vector<driver::DmaBuffer> buffers_;
  std::size_t next_ = 0;
  int allocations_ = 0;
};

// Bandwidth of one memory port: up to bytes_per_cycle per cycle, and with
// probability wait_prob a cycle without any transfer (a wait state).
class PortModel {
 public:
  PortModel(std::uint64_t seed, double bytes_per_cycle, double wait_prob)
      : rng_(seed), bytes_per_cycle_(bytes_per_cycle), wait_prob_(wait_prob) {}
  // Bytes the port may move this cycle.
  std::size_t grant() {
    if (wait_prob_ > 0 && std::uniform_real_distribution<double>(0, 1)(rng_) < wait_prob_) return 0;
    credit_ += bytes_per_cycle_;
    const auto g = static_cast<std::size_t>(credit_);
    credit_ -= static_cast<double>(g);
    return g;
  }
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }

 private:
  std::mt19937_64 rng_;
  double bytes_per_cycle_, wait_prob_;
  double credit_ = 0;
};

}  // namespace elas::soc
