// Xilinx AXI DMA v7.1 (PG021), direct register mode: the register offsets and
// bits that the driver programs and the simulation model implements. One
// header for both, so they cannot disagree.
#pragma once

#include <cstdint>
#include <string>

namespace elas::driver::axi_dma {

// Register offsets from the DMA's base.
constexpr std::uint32_t MM2S_DMACR = 0x00;
constexpr std::uint32_t MM2S_DMASR = 0x04;
constexpr std::uint32_t MM2S_SA = 0x18;
constexpr std::uint32_t MM2S_SA_MSB = 0x1C;
constexpr std::uint32_t MM2S_LENGTH = 0x28;
constexpr std::uint32_t S2MM_DMACR = 0x30;
constexpr std::uint32_t S2MM_DMASR = 0x34;
constexpr std::uint32_t S2MM_DA = 0x48;
constexpr std::uint32_t S2MM_DA_MSB = 0x4C;
constexpr std::uint32_t S2MM_LENGTH = 0x58;

// DMACR bits.
constexpr std::uint32_t CR_RS = 1u << 0;
constexpr std::uint32_t CR_RESET = 1u << 2;
constexpr std::uint32_t CR_IOC_IRQ_EN = 1u << 12;
constexpr std::uint32_t CR_ERR_IRQ_EN = 1u << 14;

// DMASR bits.
constexpr std::uint32_t SR_HALTED = 1u << 0;
constexpr std::uint32_t SR_IDLE = 1u << 1;
constexpr std::uint32_t SR_SG_INCLD = 1u << 3;
constexpr std::uint32_t SR_DMA_INT_ERR = 1u << 4;
constexpr std::uint32_t SR_DMA_SLV_ERR = 1u << 5;
constexpr std::uint32_t SR_DMA_DEC_ERR = 1u << 6;
constexpr std::uint32_t SR_SG_INT_ERR = 1u << 8;
constexpr std::uint32_t SR_SG_SLV_ERR = 1u << 9;
constexpr std::uint32_t SR_SG_DEC_ERR = 1u << 10;
constexpr std::uint32_t SR_IOC_IRQ = 1u << 12;
constexpr std::uint32_t SR_DLY_IRQ = 1u << 13;
constexpr std::uint32_t SR_ERR_IRQ = 1u << 14;
constexpr std::uint32_t SR_ERR_MASK = 0x770;  // every error bit (DMA and SG)
constexpr std::uint32_t SR_IRQ_MASK = SR_IOC_IRQ | SR_DLY_IRQ | SR_ERR_IRQ;  // write 1 to clear

// The LENGTH registers are c_sg_length_width bits wide; the project builds
// the IP with 26 (PLATFORM.md).
constexpr int kLengthWidth = 26;
constexpr std::uint32_t kMaxLength = (1u << kLengthWidth) - 1;

// "DMAIntErr DMASlvErr" etc. for the error bits set in a DMASR value.
inline std::string error_names(std::uint32_t sr) {
  std::string s;
  auto add = [&](std::uint32_t bit, const char* n) {
    if (sr & bit) s += s.empty() ? n : std::string(" ") + n;
  };
  add(SR_DMA_INT_ERR, "DMAIntErr");
  add(SR_DMA_SLV_ERR, "DMASlvErr");
  add(SR_DMA_DEC_ERR, "DMADecErr");
  add(SR_SG_INT_ERR, "SGIntErr");
  add(SR_SG_SLV_ERR, "SGSlvErr");
  add(SR_SG_DEC_ERR, "SGDecErr");
  return s;
}

}  // namespace elas::driver::axi_dma
