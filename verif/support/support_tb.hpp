// Testbench harness for a verilated elas_support model M: pixel source,
// record sink, AXI-Lite master, and the reference model's expected stream.
// run() has the shape of DenseBench::run (core_run.hpp): the output frame,
// STATUS and the counters, the monitors checked.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "axil.hpp"
#include "axis.hpp"
#include "core_run.hpp"
#include "elas/frame.hpp"
#include "elas/params.hpp"
#include "elas/records.hpp"
#include "elas/regs.hpp"
#include "elas/regmap_generated.hpp"
#include "elas/support.hpp"
#include "sim.hpp"

namespace elas::verif {

// F1..F4 of the reference model: the m_axis_sup words of one frame.
inline std::vector<std::uint32_t> expected_records(const FrameBuffer& fb, const SupportParams& p,
                                                   const SynthParams& s) {
  return pack_records(points_of(run_support(fb, p, s).kept));
}

using SupportRun = CoreRun<std::uint32_t>;

template <class M>
class SupportBench {
 public:
  SupportBench(std::uint64_t seed = 1, double valid_prob = 1.0, double ready_prob = 1.0)
      : m_(std::make_unique<M>()),
        sim_(*m_),
        src_(m_->s_axis_pix_tvalid, m_->s_axis_pix_tready, m_->s_axis_pix_tdata, &m_->s_axis_pix_tlast, seed,
             valid_prob),
        snk_(m_->m_axis_sup_tvalid, m_->m_axis_sup_tready, m_->m_axis_sup_tdata, &m_->m_axis_sup_tlast,
             seed * 7 + 1, ready_prob),
        axil_(ELAS_AXIL_PORTS(*m_), [this] { sim_.step(); }) {
    sim_.add(src_);
    sim_.add(snk_);
    sim_.add(axil_);
    reset();
    num_disp_ = static_cast<int>(read(elas::regmap::REG_NUM_DISP));
  }

  // Reset; the core is idle right after it (no purge: warmup_gate).
  void reset() {
    snk_.set_in_reset(true);
    sim_.reset();
    snk_.set_in_reset(false);
    wait_idle();
  }

  M& model() { return *m_; }
  Sim<M>& sim() { return sim_; }
  AxisSource<std::uint32_t>& src() { return src_; }
  AxisSink<std::uint32_t>& snk() { return snk_; }
  AxilMaster<std::uint8_t>& axil() { return axil_; }
  std::uint32_t read(std::uint32_t a) { return axil_.read(a); }
  void write(std::uint32_t a, std::uint32_t v) { axil_.write(a, v); }

  void configure(int width, int height, const SupportParams& p) {
    for (const RegWrite& w : support_registers(width, height, p)) write(w.offset, w.value);
  }
  void start() { write(elas::regmap::REG_CTRL, elas::regmap::CTRL_START); }
  std::uint32_t status() { return read(elas::regmap::REG_STATUS); }
  void clear_status() { write(elas::regmap::REG_STATUS, elas::regmap::STATUS_W1C_MASK); }

  // Waits for the next complete output frame (TLAST); throws on timeout or
  // on a protocol violation seen meanwhile.
  std::vector<std::uint32_t> wait_frame(std::uint64_t max_cycles) {
    sim_.run_until([this] { return snk_.has_frame(); }, max_cycles, "support output frame");
    check_monitors();
    return snk_.take_frame();
  }
  // Waits until BUSY is low (polling over AXI-Lite).
  void wait_idle(std::uint64_t max_polls = 100000) {
    for (std::uint64_t i = 0; i < max_polls; ++i)
      if (!(status() & elas::regmap::STATUS_BUSY)) return;
    throw std::runtime_error("elas_support stays busy");
  }
  // Ends the frame in flight the way the driver recovers: the DMA stops
  // (queued beats dropped; a beat it presents stays up until taken, as the
  // core's stream-input checks demand), the core is reset (CTRL.SOFT_RESET
  // or rst_ni), and whatever the stopped DMA still presents is withdrawn
  // once the core is idle. A reset ends the output transfer too: a stalled
  // beat may vanish, and the partial output frame is dropped.
  void abort_frame(bool soft) {
    src_.clear();
    for (int i = 0; i < 2000 && !src_.idle(); ++i) sim_.step();
    snk_.set_in_reset(true);
    if (soft) {
      write(elas::regmap::REG_CTRL, elas::regmap::CTRL_SOFT_RESET);
      src_.abort();
      wait_idle();
    } else {
      sim_.reset();
      wait_idle();
    }
    snk_.set_in_reset(false);
    snk_.clear();
  }
  // Configure, queue the pixel beats (TLAST where given), START, wait for
  // the output frame and BUSY low; returns the frame, STATUS and the
  // counters, clears STATUS and checks the monitors.
  SupportRun run(int width, int height, const SupportParams& p, const std::vector<Beat<std::uint32_t>>& pix) {
    configure(width, height, p);
    start();
    for (const auto& b : pix) src_.push(b.data, b.last);
    SupportRun res;
    res.beats = wait_frame(budget(width, height) * 40 + 10000);
    wait_idle();
    read_core_counters(res, [this](std::uint32_t a) { return read(a); });
    clear_status();
    check_monitors();
    return res;
  }
  // A well-formed frame.
  SupportRun run(const FrameBuffer& fb, const SupportParams& p) {
    return run(fb.width, fb.height, p, frame_beats(fb.words));
  }
  void check_monitors() const { require_no_violations(snk_.violations(), "m_axis_sup", axil_.violations()); }
  // SPEC §10 bound for one frame without back-pressure (Ws = 9, q = 4),
  // plus D for the support left-right check's delay.
  std::uint64_t budget(int w, int h, int rs = 4, int q = 4) const {
    return static_cast<std::uint64_t>(w) * h + static_cast<std::uint64_t>(rs + q + 2) * w + 64 +
           static_cast<std::uint64_t>(num_disp_);
  }

 private:
  std::unique_ptr<M> m_;
  Sim<M> sim_;
  AxisSource<std::uint32_t> src_;
  AxisSink<std::uint32_t> snk_;
  AxilMaster<std::uint8_t> axil_;
  int num_disp_ = 0;  // synthesis D, read back after reset
};

}  // namespace elas::verif
