#include "axi_dma_model.hpp"

#include <algorithm>
#include <cstring>

#include "elas/driver/axi_dma_regs.hpp"

namespace elas::soc {
namespace dma = driver::axi_dma;

void ByteRing::push(const std::uint8_t* p, std::size_t n) {
  const std::size_t cap = buf_.size();
  std::size_t tail = (head_ + size_) % cap;
  for (std::size_t done = 0; done < n;) {
    const std::size_t k = std::min(n - done, cap - tail);
    std::memcpy(buf_.data() + tail, p + done, k);
    done += k;
    tail = (tail + k) % cap;
  }
  size_ += n;
}

void ByteRing::pop(std::uint8_t* p, std::size_t n) {
  const std::size_t cap = buf_.size();
  for (std::size_t done = 0; done < n;) {
    const std::size_t k = std::min(n - done, cap - head_);
    std::memcpy(p + done, buf_.data() + head_, k);
    done += k;
    head_ = (head_ + k) % cap;
  }
  size_ -= n;
}

namespace {
std::uint32_t resp_bit(AxiResp r) { return r == AxiResp::kSlvErr ? dma::SR_DMA_SLV_ERR : dma::SR_DMA_DEC_ERR; }
}  // namespace

// ---- MM2S ---------------------------------------------------------------------

Mm2sChannel::Mm2sChannel(AxiDmaModel& dma, Mm2sPort port, MemoryModel& mem, PortModel port_model,
                         std::size_t fifo_bytes)
    : dma_(dma), port_(port), mem_(mem), bw_(port_model), ring_(fifo_bytes) {
  regs_.sr = dma::SR_HALTED;
  *port_.tvalid = 0;
}

void Mm2sChannel::start() {
  const std::uint64_t addr = (static_cast<std::uint64_t>(regs_.addr_msb) << 32) | regs_.addr;
  const auto beat = static_cast<std::uint64_t>(port_.bytes);
  regs_.sr &= ~dma::SR_IDLE;
  started_at_ = dma_.now();
  if (addr % beat != 0 || regs_.length % beat != 0) {
    // Without DRE PG021 leaves unaligned transfers undefined: fail loudly.
    dma_.violation("MM2S transfer of " + std::to_string(regs_.length) + " bytes at " + std::to_string(addr) +
                   " not aligned to the " + std::to_string(beat) + "-byte stream");
    fail(dma::SR_DMA_INT_ERR);
    return;
  }
  running_ = true;
  fetch_stopped_ = false;
  fetch_addr_ = addr;
  fetch_left_ = send_left_ = regs_.length;
  ring_.clear();
  gap_ = dma_.cfg_.max_start_gap > 0 ? bw_.uniform(0, dma_.cfg_.max_start_gap) : 0;
}

void Mm2sChannel::stop() {
  running_ = presenting_ = false;
  ring_.clear();
  *port_.tvalid = 0;
}

void Mm2sChannel::fail(std::uint32_t err_bit) {
  regs_.sr |= err_bit | dma::SR_ERR_IRQ | dma::SR_HALTED;
  regs_.cr &= ~dma::CR_RS;
  running_ = false;  // a beat already on the stream stays there until taken
}

void Mm2sChannel::sample() {
  if (!presenting_ || !*port_.tready) return;
  presenting_ = false;
  ++handshakes_;
  const auto beat = static_cast<std::size_t>(port_.bytes);
  stats_.bytes += beat;
  send_left_ -= beat;
  if (send_left_ == 0 && running_) {
    running_ = false;
    regs_.sr |= dma::SR_IOC_IRQ | dma::SR_IDLE;
    ++stats_.transfers;
    stats_.busy_cycles += dma_.now() - started_at_;
  }
}

void Mm2sChannel::drive() {
  if (presenting_) return;  // TVALID held, payload stable
  *port_.tvalid = 0;
  if (!running_) return;
  if (gap_ > 0) {
    --gap_;
    return;
  }
  const auto beat = static_cast<std::size_t>(port_.bytes);
  if (ring_.size() >= beat) {
    std::uint8_t b[8] = {};
    ring_.pop(b, beat);
    std::memcpy(port_.tdata, b, beat);
    *port_.tlast = send_left_ == beat;
    *port_.tvalid = 1;
    presenting_ = true;
  }
  if (fetch_left_ > 0 && !fetch_stopped_) {
    const std::size_t n = std::min({bw_.grant(), ring_.room(), fetch_left_});
    if (n == 0) return;
    const AxiResp resp = mem_.access(fetch_addr_, n);
    if (resp != AxiResp::kOkay) {
      fetch_stopped_ = true;
      fail(resp_bit(resp));
      return;
    }
    ring_.push(mem_.host(fetch_addr_), n);
    fetch_addr_ += n;
    fetch_left_ -= n;
  }
}

// ---- S2MM ---------------------------------------------------------------------

S2mmChannel::S2mmChannel(AxiDmaModel& dma, S2mmPort port, MemoryModel& mem, PortModel port_model,
                         std::size_t fifo_bytes)
    : dma_(dma), port_(port), mem_(mem), bw_(port_model), ring_(fifo_bytes) {
  regs_.sr = dma::SR_HALTED;
  *port_.tready = 0;
}

void S2mmChannel::start() {
  const std::uint64_t addr = (static_cast<std::uint64_t>(regs_.addr_msb) << 32) | regs_.addr;
  const auto beat = static_cast<std::uint64_t>(port_.bytes);
  regs_.sr &= ~dma::SR_IDLE;
  started_at_ = dma_.now();
  if (addr % beat != 0) {
    dma_.violation("S2MM buffer at " + std::to_string(addr) + " not aligned to the " + std::to_string(beat) +
                   "-byte stream");
    fail(dma::SR_DMA_INT_ERR);
    return;
  }
  armed_ = true;
  eop_ = false;
  write_addr_ = addr;
  capacity_ = regs_.length;
  received_ = 0;
  ring_.clear();
  gap_ = dma_.cfg_.max_start_gap > 0 ? bw_.uniform(0, dma_.cfg_.max_start_gap) : 0;
}

void S2mmChannel::stop() {
  armed_ = eop_ = ready_ = false;
  ring_.clear();
  *port_.tready = 0;
}

void S2mmChannel::fail(std::uint32_t err_bit) {
  regs_.sr |= err_bit | dma::SR_ERR_IRQ | dma::SR_HALTED;
  regs_.cr &= ~dma::CR_RS;
  armed_ = ready_ = false;
  ring_.clear();
}

void S2mmChannel::sample() {
  if (!ready_ || !*port_.tvalid) return;
  ++handshakes_;
  const auto beat = static_cast<std::size_t>(port_.bytes);
  if (received_ + beat > capacity_) {
    // PG021, direct mode: a packet longer than LENGTH is DMAIntErr.
    fail(dma::SR_DMA_INT_ERR);
    return;
  }
  std::uint8_t b[8] = {};
  std::memcpy(b, port_.tdata, beat);
  ring_.push(b, beat);
  received_ += beat;
  stats_.bytes += beat;
  if (*port_.tlast) eop_ = true;
}

void S2mmChannel::drive() {
  const auto beat = static_cast<std::size_t>(port_.bytes);
  if (armed_ && gap_ > 0) --gap_;
  if (armed_ && gap_ == 0 && ring_.size() > 0) {
    const std::size_t n = std::min(bw_.grant(), ring_.size());
    if (n > 0) {
      const AxiResp resp = mem_.access(write_addr_, n);
      if (resp != AxiResp::kOkay) {
        fail(resp_bit(resp));
      } else {
        ring_.pop(mem_.host(write_addr_), n);
        write_addr_ += n;
      }
    }
  }
  if (armed_ && eop_ && ring_.size() == 0) {
    armed_ = false;
    regs_.length = static_cast<std::uint32_t>(received_);
    regs_.sr |= dma::SR_IOC_IRQ | dma::SR_IDLE;
    ++stats_.transfers;
    stats_.busy_cycles += dma_.now() - started_at_;
  }
  ready_ = armed_ && gap_ == 0 && !eop_ && ring_.room() >= beat;
  *port_.tready = ready_ ? 1 : 0;
}

// ---- registers ----------------------------------------------------------------

AxiDmaModel::AxiDmaModel(DmaModelConfig cfg, MemoryModel& mem, const Mm2sPort* mm2s, const S2mmPort* s2mm,
                         const std::uint64_t& clock)
    : cfg_(std::move(cfg)), clock_(clock) {
  if (mm2s)
    mm2s_ = std::make_unique<Mm2sChannel>(*this, *mm2s, mem, PortModel(cfg_.seed * 2 + 1, cfg_.bytes_per_cycle, cfg_.wait_prob),
                                          cfg_.fifo_bytes);
  if (s2mm)
    s2mm_ = std::make_unique<S2mmChannel>(*this, *s2mm, mem, PortModel(cfg_.seed * 2 + 2, cfg_.bytes_per_cycle, cfg_.wait_prob),
                                          cfg_.fifo_bytes);
}

bool AxiDmaModel::irq_of(const DmaChannelRegs& r) {
  return ((r.sr & dma::SR_IOC_IRQ) && (r.cr & dma::CR_IOC_IRQ_EN)) ||
         ((r.sr & dma::SR_ERR_IRQ) && (r.cr & dma::CR_ERR_IRQ_EN));
}

void AxiDmaModel::reset() {
  // PG021: DMACR.Reset resets the whole engine, both channels, and
  // self-clears; the model completes it at once.
  if (mm2s_) {
    mm2s_->stop();
    mm2s_->regs_ = {};
    mm2s_->regs_.sr = dma::SR_HALTED;
  }
  if (s2mm_) {
    s2mm_->stop();
    s2mm_->regs_ = {};
    s2mm_->regs_.sr = dma::SR_HALTED;
  }
}

std::uint32_t AxiDmaModel::read(std::uint32_t offset) const {
  const DmaChannelRegs* r = nullptr;
  std::uint32_t local = offset;
  if (offset < dma::S2MM_DMACR) {
    if (mm2s_) r = &mm2s_->regs_;
  } else {
    if (s2mm_) r = &s2mm_->regs_;
    local -= dma::S2MM_DMACR;
  }
  if (!r) return 0;
  switch (local) {
    case 0x00: return r->cr;
    case 0x04: return r->sr;
    case 0x18: return r->addr;
    case 0x1C: return r->addr_msb;
    case 0x28: return r->length;
    default: return 0;  // scatter-gather registers: not in direct mode
  }
}

void AxiDmaModel::write_cr(DmaChannelRegs& r, std::uint32_t v, bool running) {
  if (v & (1u << 3 | 1u << 4)) violation("DMACR Keyhole/Cyclic set (not modeled)");
  const bool rs_was = (r.cr & dma::CR_RS) != 0;
  // RS, the interrupt enables, and the SG-only threshold/delay fields
  // (stored, no effect in direct mode).
  r.cr = v & (dma::CR_RS | dma::CR_IOC_IRQ_EN | (1u << 13) | dma::CR_ERR_IRQ_EN | 0xFFFF0000u);
  if (v & dma::CR_RS) {
    if (!(r.sr & dma::SR_ERR_MASK)) r.sr &= ~dma::SR_HALTED;
  } else if (rs_was) {
    // RS = 0 stops the channel; a beat already presented is still taken.
    r.sr |= dma::SR_HALTED;
    if (running) violation("DMACR.RS cleared during a transfer");
  }
}

void AxiDmaModel::write(std::uint32_t offset, std::uint32_t value) {
  const bool is_mm2s = offset < dma::S2MM_DMACR;
  DmaChannelRegs* r = is_mm2s ? (mm2s_ ? &mm2s_->regs_ : nullptr) : (s2mm_ ? &s2mm_->regs_ : nullptr);
  if (!r) {
    violation("write to the registers of an absent " + std::string(is_mm2s ? "MM2S" : "S2MM") + " channel");
    return;
  }
  const std::uint32_t local = is_mm2s ? offset : offset - dma::S2MM_DMACR;
  const bool running = is_mm2s ? mm2s_->running_ : s2mm_->armed_;
  switch (local) {
    case 0x00:
      if (value & dma::CR_RESET) {
        reset();
        return;
      }
      write_cr(*r, value, running);
      if (!(r->cr & dma::CR_RS)) {
        if (is_mm2s) mm2s_->running_ = false;
        else s2mm_->stop();
      }
      return;
    case 0x04:
      r->sr &= ~(value & dma::SR_IRQ_MASK);
      return;
    case 0x18: r->addr = value; return;
    case 0x1C: r->addr_msb = value; return;
    case 0x28: {
      const std::uint32_t len = value & dma::kMaxLength;
      if (!(r->cr & dma::CR_RS) || (r->sr & dma::SR_HALTED)) {
        ++ignored_length_writes_;  // PG021: LENGTH has no effect on a halted channel
        return;
      }
      if (running) {
        violation(std::string(is_mm2s ? "MM2S" : "S2MM") + "_LENGTH written while a transfer runs");
        return;
      }
      if (len == 0) {
        violation(std::string(is_mm2s ? "MM2S" : "S2MM") + "_LENGTH written with 0");
        return;
      }
      r->length = len;
      if (is_mm2s) mm2s_->start();
      else s2mm_->start();
      return;
    }
    default:
      return;
  }
}

}  // namespace elas::soc
