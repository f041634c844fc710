// A cycle-stepped C++ model of Xilinx AXI DMA v7.1 (PG021) in direct
// register mode, with its register map (elas/driver/axi_dma_regs.hpp, the
// header the driver uses), an MM2S channel (memory -> AXI4-Stream master)
// and an S2MM channel (AXI4-Stream slave -> memory). docs/driver.md lists
// what of PG021 it covers.
//
// The channels are verif::Agent s: they sample the stream handshake before
// the rising edge and drive their outputs after it, beside the verilated
// core whose ports they are bound to (and on that core's clock).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "memory_model.hpp"
#include "sim.hpp"

namespace elas::soc {

// The stream signals of a verilated port as the DMA drives/reads them;
// tdata is the verilated member (uint16/32/64_t), `bytes` its width.
struct Mm2sPort {
  std::uint8_t* tvalid;
  const std::uint8_t* tready;
  void* tdata;
  std::uint8_t* tlast;
  int bytes;
};
struct S2mmPort {
  const std::uint8_t* tvalid;
  std::uint8_t* tready;
  const void* tdata;
  const std::uint8_t* tlast;
  int bytes;
};

// Statistics of one channel since construction.
struct DmaChannelStats {
  std::uint64_t transfers = 0;    // completed transfers (IOC)
  std::uint64_t bytes = 0;        // bytes moved on the stream
  std::uint64_t busy_cycles = 0;  // cycles from LENGTH written to completion
};

class AxiDmaModel;

// A byte FIFO between the memory port and the stream.
class ByteRing {
 public:
  explicit ByteRing(std::size_t capacity) : buf_(capacity) {}
  std::size_t size() const { return size_; }
  std::size_t room() const { return buf_.size() - size_; }
  void clear() { head_ = size_ = 0; }
  void push(const std::uint8_t* p, std::size_t n);
  void pop(std::uint8_t* p, std::size_t n);

 private:
  std::vector<std::uint8_t> buf_;
  std::size_t head_ = 0, size_ = 0;
};

// Registers common to both channels: DMACR, DMASR, address, LENGTH.
struct DmaChannelRegs {
  std::uint32_t cr = 0;
  std::uint32_t sr = 0;
  std::uint32_t addr = 0, addr_msb = 0;
  std::uint32_t length = 0;
};

class Mm2sChannel : public verif::Agent {
 public:
  Mm2sChannel(AxiDmaModel& dma, Mm2sPort port, MemoryModel& mem, PortModel port_model, std::size_t fifo_bytes);
  void sample() override;
  void drive() override;
  bool running() const { return running_; }
  const DmaChannelStats& stats() const { return stats_; }
  std::uint64_t handshakes() const { return handshakes_; }

 private:
  friend class AxiDmaModel;
  void start();
  void stop();  // reset: no beat in flight afterwards
  void fail(std::uint32_t err_bit);
  AxiDmaModel& dma_;
  Mm2sPort port_;
  MemoryModel& mem_;
  PortModel bw_;
  ByteRing ring_;
  DmaChannelRegs regs_;
  bool running_ = false, presenting_ = false, fetch_stopped_ = false;
  int gap_ = 0;
  std::uint64_t fetch_addr_ = 0;
  std::size_t fetch_left_ = 0, send_left_ = 0;
  std::uint64_t handshakes_ = 0, started_at_ = 0;
  DmaChannelStats stats_;
};

class S2mmChannel : public verif::Agent {
 public:
  S2mmChannel(AxiDmaModel& dma, S2mmPort port, MemoryModel& mem, PortModel port_model, std::size_t fifo_bytes);
  void sample() override;
  void drive() override;
  bool running() const { return armed_; }
  const DmaChannelStats& stats() const { return stats_; }
  std::uint64_t handshakes() const { return handshakes_; }

 private:
  friend class AxiDmaModel;
  void start();
  void stop();
  void fail(std::uint32_t err_bit);
  AxiDmaModel& dma_;
  S2mmPort port_;
  MemoryModel& mem_;
  PortModel bw_;
  ByteRing ring_;
  DmaChannelRegs regs_;
  bool armed_ = false, eop_ = false, ready_ = false;
  int gap_ = 0;
  std::uint64_t write_addr_ = 0;
  std::size_t capacity_ = 0, received_ = 0;
  std::uint64_t handshakes_ = 0, started_at_ = 0;
  DmaChannelStats stats_;
};

struct DmaModelConfig {
  std::string name;
  double bytes_per_cycle = 8;  // per channel: a 64-bit HP port at the PL clock
  double wait_prob = 0;        // random memory wait states
  int max_start_gap = 0;       // random cycles between LENGTH written and the first memory access
  std::size_t fifo_bytes = 512;
  std::uint64_t seed = 1;
};

class AxiDmaModel {
 public:
  // Either port may be absent (nullptr): a DMA built with one channel only.
  AxiDmaModel(DmaModelConfig cfg, MemoryModel& mem, const Mm2sPort* mm2s, const S2mmPort* s2mm,
              const std::uint64_t& clock);

  const std::string& name() const { return cfg_.name; }
  std::uint32_t read(std::uint32_t offset) const;
  void write(std::uint32_t offset, std::uint32_t value);

  // Level interrupt outputs (mm2s_introut, s2mm_introut).
  bool mm2s_irq() const { return mm2s_ && irq_of(mm2s_->regs_); }
  bool s2mm_irq() const { return s2mm_ && irq_of(s2mm_->regs_); }

  Mm2sChannel* mm2s() { return mm2s_.get(); }
  S2mmChannel* s2mm() { return s2mm_.get(); }
  // Whatever the driver did that PG021 leaves undefined or forbids (e.g.
  // LENGTH written while a transfer runs); tests require it empty.
  const std::vector<std::string>& violations() const { return violations_; }
  // LENGTH writes ignored because the channel was halted (PG021: no effect).
  int ignored_length_writes() const { return ignored_length_writes_; }
  std::uint64_t now() const { return clock_; }

 private:
  friend class Mm2sChannel;
  friend class S2mmChannel;
  static bool irq_of(const DmaChannelRegs& r);
  void reset();
  void write_cr(DmaChannelRegs& r, std::uint32_t v, bool running);
  void violation(const std::string& what) { violations_.push_back(cfg_.name + ": " + what); }

  DmaModelConfig cfg_;
  const std::uint64_t& clock_;
  std::unique_ptr<Mm2sChannel> mm2s_;
  std::unique_ptr<S2mmChannel> s2mm_;
  std::vector<std::string> violations_;
  int ignored_length_writes_ = 0;
};

}  // namespace elas::soc
