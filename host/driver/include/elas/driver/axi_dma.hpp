// One AXI DMA (PG021, direct register mode) as the driver programs it: a
// channel is started with RS and its interrupt enables, the address, then
// the length (which starts it); completion is the IOC interrupt; every
// error bit is checked and reported by channel and name.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "elas/driver/axi_dma_regs.hpp"
#include "elas/driver/platform.hpp"

namespace elas::driver {

// A DMA channel reported an error bit, or refused to start.
class DmaError : public PlatformError {
 public:
  using PlatformError::PlatformError;
};

enum class DmaChannel { kMm2s, kS2mm };

class AxiDma {
 public:
  // `device`: the DMA's register window name on the platform.
  AxiDma(Platform& platform, std::string device);

  const std::string& device() const { return device_; }

  // DMACR.Reset (resets both channels), polled until it self-clears.
  void reset();
  // Runs a channel: RS with IOC/Err interrupt enables, waits for Halted = 0,
  // clears stale interrupt bits, address, then LENGTH (bytes) last.
  void start(DmaChannel ch, std::uint64_t address, std::uint32_t bytes);
  // DMASR of a channel.
  std::uint32_t status(DmaChannel ch);
  // Throws DmaError naming "<device> MM2S|S2MM" and the error bits if any is
  // set in `sr` (read from the channel when not given).
  void check(DmaChannel ch);
  void check(DmaChannel ch, std::uint32_t sr) const;
  // Whether the channel's transfer completed (IOC_Irq set).
  bool done(DmaChannel ch) { return (status(ch) & axi_dma::SR_IOC_IRQ) != 0; }
  // Clears IOC/Err interrupt bits (write 1 to clear).
  void ack(DmaChannel ch);
  // S2MM_LENGTH after completion: bytes actually received.
  std::uint32_t received_bytes();

  static const char* channel_name(DmaChannel ch) { return ch == DmaChannel::kMm2s ? "MM2S" : "S2MM"; }

 private:
  std::uint32_t base(DmaChannel ch) const { return ch == DmaChannel::kMm2s ? 0x00u : 0x30u; }
  std::string device_;
  RegisterWindow& regs_;
};

}  // namespace elas::driver
