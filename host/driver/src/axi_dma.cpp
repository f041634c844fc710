#include "elas/driver/axi_dma.hpp"

#include <string>

namespace elas::driver {
namespace {
// Polls of a self-clearing bit before giving up: PG021's reset completes
// once outstanding AXI transfers have drained, far within this.
constexpr int kResetPolls = 10000;
constexpr int kHaltPolls = 1000;
}  // namespace

AxiDma::AxiDma(Platform& platform, std::string device)
    : device_(std::move(device)), regs_(platform.window(device_)) {}

void AxiDma::reset() {
  regs_.write32(axi_dma::MM2S_DMACR, axi_dma::CR_RESET);
  for (int i = 0; i < kResetPolls; ++i)
    if ((regs_.read32(axi_dma::MM2S_DMACR) & axi_dma::CR_RESET) == 0) return;
  throw DmaError(device_ + ": DMACR.Reset did not self-clear");
}

void AxiDma::start(DmaChannel ch, std::uint64_t address, std::uint32_t bytes) {
  const std::string what = device_ + " " + channel_name(ch);
  if (bytes == 0 || bytes > axi_dma::kMaxLength)
    throw DmaError(what + ": length " + std::to_string(bytes) + " outside 1.." + std::to_string(axi_dma::kMaxLength));
  if (address > 0xFFFFFFFFull) throw DmaError(what + ": address above 32 bits");
  const std::uint32_t b = base(ch);
  regs_.write32(b + 0x00, axi_dma::CR_RS | axi_dma::CR_IOC_IRQ_EN | axi_dma::CR_ERR_IRQ_EN);
  int polls = 0;
  while (regs_.read32(b + 0x04) & axi_dma::SR_HALTED) {
    if (++polls >= kHaltPolls) throw DmaError(what + ": DMASR.Halted stays 1 after DMACR.RS = 1");
  }
  check(ch);
  regs_.write32(b + 0x04, axi_dma::SR_IRQ_MASK);
  const std::uint32_t addr_reg = ch == DmaChannel::kMm2s ? axi_dma::MM2S_SA : axi_dma::S2MM_DA;
  const std::uint32_t len_reg = ch == DmaChannel::kMm2s ? axi_dma::MM2S_LENGTH : axi_dma::S2MM_LENGTH;
  regs_.write32(addr_reg, static_cast<std::uint32_t>(address));
  regs_.write32(len_reg, bytes);
}

std::uint32_t AxiDma::status(DmaChannel ch) { return regs_.read32(base(ch) + 0x04); }

void AxiDma::check(DmaChannel ch) { check(ch, status(ch)); }

void AxiDma::check(DmaChannel ch, std::uint32_t sr) const {
  if (sr & axi_dma::SR_ERR_MASK)
    throw DmaError(device_ + " " + channel_name(ch) + ": DMASR " + axi_dma::error_names(sr));
}

void AxiDma::ack(DmaChannel ch) { regs_.write32(base(ch) + 0x04, axi_dma::SR_IRQ_MASK); }

std::uint32_t AxiDma::received_bytes() { return regs_.read32(axi_dma::S2MM_LENGTH); }

}  // namespace elas::driver
