// The AXI DMA model alone (no core): PG021 direct-mode behaviour of both
// channels against the AXI-Stream BFMs of verif/common, with random
// back-pressure and memory wait states.
#include <catch2/catch.hpp>
#include <cstring>
#include <random>
#include <vector>

#include "axi_dma_model.hpp"
#include "axis.hpp"
#include "elas/driver/axi_dma_regs.hpp"

namespace dma = elas::driver::axi_dma;
using elas::soc::AxiDmaModel;
using elas::soc::DmaModelConfig;
using elas::soc::MemoryModel;

namespace {

// Stream wires between the DMA and a BFM.
struct Wires {
  std::uint8_t tvalid = 0, tready = 0, tlast = 0;
  std::uint32_t tdata = 0;
};

constexpr std::uint64_t kBase = 0x10000000;

struct Bench {
  explicit Bench(double bw = 8, double wait = 0, int gap = 0, double ready = 1, double valid = 1)
      : mem(kBase, 1 << 20),
        sink(out.tvalid, out.tready, out.tdata, &out.tlast, 11, ready),
        src(in.tvalid, in.tready, in.tdata, &in.tlast, 12, valid) {
    DmaModelConfig c;
    c.name = "dma";
    c.bytes_per_cycle = bw;
    c.wait_prob = wait;
    c.max_start_gap = gap;
    c.seed = 5;
    const elas::soc::Mm2sPort mp{&out.tvalid, &out.tready, &out.tdata, &out.tlast, 4};
    const elas::soc::S2mmPort sp{&in.tvalid, &in.tready, &in.tdata, &in.tlast, 4};
    model = std::make_unique<AxiDmaModel>(c, mem, &mp, &sp, clock);
  }
  void step() {
    sink.sample();
    src.sample();
    model->mm2s()->sample();
    model->s2mm()->sample();
    ++clock;
    sink.drive();
    src.drive();
    model->mm2s()->drive();
    model->s2mm()->drive();
  }
  void run(int cycles) {
    for (int i = 0; i < cycles; ++i) step();
  }
  std::uint32_t rd(std::uint32_t o) { return model->read(o); }
  void wr(std::uint32_t o, std::uint32_t v) { model->write(o, v); }
  void fill(std::uint64_t addr, std::size_t words, std::uint32_t seed) {
    for (std::size_t i = 0; i < words; ++i) {
      const std::uint32_t v = seed * 2654435761u + static_cast<std::uint32_t>(i) * 40503u;
      std::memcpy(mem.host(addr + 4 * i), &v, 4);
    }
  }
  std::uint32_t word(std::uint64_t addr) {
    std::uint32_t v;
    std::memcpy(&v, mem.host(addr), 4);
    return v;
  }

  std::uint64_t clock = 0;
  Wires out, in;
  MemoryModel mem;
  elas::verif::AxisSink<std::uint32_t> sink;
  elas::verif::AxisSource<std::uint32_t> src;
  std::unique_ptr<AxiDmaModel> model;
};

constexpr std::uint32_t kRun = dma::CR_RS | dma::CR_IOC_IRQ_EN | dma::CR_ERR_IRQ_EN;

}  // namespace

TEST_CASE("AXI DMA model: reset state, Halted/Idle, LENGTH ignored while halted", "[soc][dma]") {
  Bench b;
  CHECK(b.rd(dma::MM2S_DMASR) == dma::SR_HALTED);  // Idle stays 0 until a first transfer
  CHECK(b.rd(dma::S2MM_DMASR) == dma::SR_HALTED);
  b.wr(dma::MM2S_SA, kBase);
  b.wr(dma::MM2S_LENGTH, 64);  // halted: no effect
  b.run(50);
  CHECK(b.model->ignored_length_writes() == 1);
  CHECK(b.sink.beats().empty());
  b.wr(dma::MM2S_DMACR, kRun);
  CHECK((b.rd(dma::MM2S_DMASR) & dma::SR_HALTED) == 0);
  CHECK((b.rd(dma::MM2S_DMASR) & dma::SR_IDLE) == 0);
  CHECK_FALSE(b.model->mm2s_irq());
  // Reset resets both channels and self-clears.
  b.wr(dma::S2MM_DMACR, kRun);
  b.wr(dma::MM2S_DMACR, dma::CR_RESET);
  CHECK((b.rd(dma::MM2S_DMACR) & dma::CR_RESET) == 0);
  CHECK(b.rd(dma::MM2S_DMASR) == dma::SR_HALTED);
  CHECK(b.rd(dma::S2MM_DMASR) == dma::SR_HALTED);
  CHECK(b.rd(dma::S2MM_DMACR) == 0);
  CHECK(b.model->violations().empty());
}

TEST_CASE("AXI DMA model: MM2S streams memory with TLAST on the last beat, IOC and Idle", "[soc][dma]") {
  for (int trial = 0; trial < 4; ++trial) {
    Bench b(trial == 0 ? 8 : 2.5, trial >= 2 ? 0.3 : 0, trial == 3 ? 40 : 0, trial >= 1 ? 0.6 : 1);
    const std::size_t words = 300 + 17 * trial;
    b.fill(kBase + 0x1000, words, 7 + trial);
    b.wr(dma::MM2S_DMACR, kRun);
    b.wr(dma::MM2S_SA, kBase + 0x1000);
    b.wr(dma::MM2S_LENGTH, static_cast<std::uint32_t>(4 * words));
    int cycles = 0;
    while (!b.model->mm2s_irq() && cycles < 100000) {
      b.step();
      ++cycles;
    }
    REQUIRE(b.model->mm2s_irq());
    const std::uint32_t sr = b.rd(dma::MM2S_DMASR);
    CHECK((sr & dma::SR_IOC_IRQ) != 0);
    CHECK((sr & dma::SR_IDLE) != 0);
    CHECK((sr & dma::SR_ERR_MASK) == 0);
    REQUIRE(b.sink.beats().size() == words);
    for (std::size_t i = 0; i < words; ++i) {
      CHECK(b.sink.beats()[i].data == b.word(kBase + 0x1000 + 4 * i));
      CHECK(b.sink.beats()[i].last == (i + 1 == words));
    }
    CHECK(b.sink.violations().empty());  // TVALID held and payload stable under back-pressure
    CHECK(b.model->mm2s()->stats().bytes == 4 * words);
    // IOC_Irq is W1C and drops the interrupt.
    b.wr(dma::MM2S_DMASR, dma::SR_IOC_IRQ);
    CHECK_FALSE(b.model->mm2s_irq());
    CHECK((b.rd(dma::MM2S_DMASR) & dma::SR_IDLE) != 0);
    CHECK(b.model->violations().empty());
  }
}

TEST_CASE("AXI DMA model: S2MM writes a packet, completes at TLAST, S2MM_LENGTH reads the bytes received", "[soc][dma]") {
  for (int trial = 0; trial < 3; ++trial) {
    Bench b(trial == 1 ? 1.5 : 8, trial == 2 ? 0.4 : 0, trial == 2 ? 30 : 0, 1, trial >= 1 ? 0.5 : 1);
    std::vector<std::uint32_t> pkt(123 + trial);
    for (std::size_t i = 0; i < pkt.size(); ++i) pkt[i] = static_cast<std::uint32_t>(i * 977 + trial);
    b.wr(dma::S2MM_DMACR, kRun);
    b.wr(dma::S2MM_DA, kBase + 0x4000);
    b.wr(dma::S2MM_LENGTH, 4096);  // buffer larger than the packet
    b.src.push_frame(pkt);
    int cycles = 0;
    while (!b.model->s2mm_irq() && cycles < 100000) {
      b.step();
      ++cycles;
    }
    REQUIRE(b.model->s2mm_irq());
    CHECK((b.rd(dma::S2MM_DMASR) & (dma::SR_IOC_IRQ | dma::SR_IDLE)) == (dma::SR_IOC_IRQ | dma::SR_IDLE));
    CHECK(b.rd(dma::S2MM_LENGTH) == 4 * pkt.size());
    for (std::size_t i = 0; i < pkt.size(); ++i) CHECK(b.word(kBase + 0x4000 + 4 * i) == pkt[i]);
    CHECK(b.model->violations().empty());
  }
}

TEST_CASE("AXI DMA model: S2MM packet longer than LENGTH is DMAIntErr, halts, raises the error interrupt", "[soc][dma]") {
  Bench b;
  b.wr(dma::S2MM_DMACR, kRun);
  b.wr(dma::S2MM_DA, kBase);
  b.wr(dma::S2MM_LENGTH, 40);
  b.src.push_frame(std::vector<std::uint32_t>(20, 5));
  b.run(200);
  const std::uint32_t sr = b.rd(dma::S2MM_DMASR);
  CHECK((sr & dma::SR_DMA_INT_ERR) != 0);
  CHECK((sr & dma::SR_ERR_IRQ) != 0);
  CHECK((sr & dma::SR_HALTED) != 0);
  CHECK((sr & dma::SR_IOC_IRQ) == 0);
  CHECK(b.model->s2mm_irq());
  CHECK(b.in.tready == 0);  // halted: the stream is no longer taken
  CHECK(dma::error_names(sr) == "DMAIntErr");
  // Err_IrqEn off: no interrupt line.
  b.wr(dma::S2MM_DMACR, dma::CR_RESET);
  CHECK_FALSE(b.model->s2mm_irq());
}

TEST_CASE("AXI DMA model: address errors (DECERR outside memory, SLVERR from a faulty slave)", "[soc][dma]") {
  SECTION("MM2S source outside memory") {
    Bench b;
    b.wr(dma::MM2S_DMACR, kRun);
    b.wr(dma::MM2S_SA, 0x00001000);
    b.wr(dma::MM2S_LENGTH, 256);
    b.run(100);
    const std::uint32_t sr = b.rd(dma::MM2S_DMASR);
    CHECK((sr & dma::SR_DMA_DEC_ERR) != 0);
    CHECK((sr & dma::SR_HALTED) != 0);
    CHECK(b.model->mm2s_irq());
    CHECK(b.sink.beats().empty());
  }
  SECTION("S2MM into a faulty range") {
    Bench b;
    b.mem.mark_faulty(kBase + 0x2000, 0x100);
    b.wr(dma::S2MM_DMACR, kRun);
    b.wr(dma::S2MM_DA, kBase + 0x1F00);
    b.wr(dma::S2MM_LENGTH, 4096);
    b.src.push_frame(std::vector<std::uint32_t>(200, 9));
    b.run(400);
    const std::uint32_t sr = b.rd(dma::S2MM_DMASR);
    CHECK((sr & dma::SR_DMA_SLV_ERR) != 0);
    CHECK(dma::error_names(sr) == "DMASlvErr");
    CHECK(b.model->s2mm_irq());
  }
  SECTION("address above 32 bits") {
    Bench b;
    b.wr(dma::MM2S_DMACR, kRun);
    b.wr(dma::MM2S_SA, kBase);
    b.wr(dma::MM2S_SA_MSB, 1);
    b.wr(dma::MM2S_LENGTH, 64);
    b.run(50);
    CHECK((b.rd(dma::MM2S_DMASR) & dma::SR_DMA_DEC_ERR) != 0);
  }
}

TEST_CASE("AXI DMA model: what PG021 forbids is recorded as a violation", "[soc][dma]") {
  Bench b(1);
  b.wr(dma::MM2S_DMACR, kRun);
  b.wr(dma::MM2S_SA, kBase);
  b.wr(dma::MM2S_LENGTH, 4000);
  b.run(5);
  b.wr(dma::MM2S_LENGTH, 40);  // while the transfer runs
  REQUIRE(b.model->violations().size() == 1);
  b.wr(dma::S2MM_DMACR, kRun);
  b.wr(dma::S2MM_DA, kBase + 2);  // not aligned to the 4-byte stream
  b.wr(dma::S2MM_LENGTH, 64);
  CHECK(b.model->violations().size() == 2);
  CHECK((b.rd(dma::S2MM_DMASR) & dma::SR_DMA_INT_ERR) != 0);
}

TEST_CASE("AXI DMA model: back-to-back transfers on one channel, one interrupt each", "[soc][dma]") {
  Bench b(4, 0.2, 10, 0.7);
  b.fill(kBase, 1000, 3);
  b.wr(dma::MM2S_DMACR, kRun);
  std::size_t total = 0;
  for (int t = 0; t < 5; ++t) {
    const std::uint32_t words = 50 + 31 * static_cast<std::uint32_t>(t);
    b.wr(dma::MM2S_SA, static_cast<std::uint32_t>(kBase + 4 * total));
    b.wr(dma::MM2S_LENGTH, 4 * words);
    int c = 0;
    while (!b.model->mm2s_irq() && c++ < 50000) b.step();
    REQUIRE(b.model->mm2s_irq());
    b.wr(dma::MM2S_DMASR, dma::SR_IOC_IRQ);
    total += words;
    REQUIRE(b.sink.frames() == static_cast<std::size_t>(t + 1));
  }
  REQUIRE(b.sink.beats().size() == total);
  for (std::size_t i = 0; i < total; ++i) CHECK(b.sink.beats()[i].data == b.word(kBase + 4 * i));
  CHECK(b.model->mm2s()->stats().transfers == 5);
  CHECK(b.model->violations().empty());
}
