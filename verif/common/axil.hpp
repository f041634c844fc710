// AXI4-Lite master for a verilated slave with ports s_axi_* (32-bit data).
// write()/read() are blocking: they step the simulation through the Sim
// until the response arrives (throwing after a timeout), with the other
// agents (streams) running meanwhile.
//
// By default AW and W are raised together and BREADY/RREADY stay high. With
// set_timing() each transaction raises AWVALID, WVALID and ARVALID after
// independent random delays (so W may lead AW or trail it) and BREADY /
// RREADY are low on a random share of cycles. Either way the master holds
// every VALID with its payload until READY, and it monitors the slave:
// BVALID/BRESP and RVALID/RDATA/RRESP must stay stable while the master
// stalls them, and no response may come without a request. violations()
// lists what went wrong (the benches check it after every frame).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim.hpp"

namespace elas::verif {

template <class A>
struct AxilPorts {
  A& awaddr;
  std::uint8_t& awvalid;
  const std::uint8_t& awready;
  std::uint32_t& wdata;
  std::uint8_t& wstrb;
  std::uint8_t& wvalid;
  const std::uint8_t& wready;
  const std::uint8_t& bresp;
  const std::uint8_t& bvalid;
  std::uint8_t& bready;
  A& araddr;
  std::uint8_t& arvalid;
  const std::uint8_t& arready;
  const std::uint32_t& rdata;
  const std::uint8_t& rresp;
  const std::uint8_t& rvalid;
  std::uint8_t& rready;
};

// Binds the standard s_axi_* member names of a verilated top.
#define ELAS_AXIL_PORTS(m)                                                                                       \
  {                                                                                                             \
    (m).s_axi_awaddr, (m).s_axi_awvalid, (m).s_axi_awready, (m).s_axi_wdata, (m).s_axi_wstrb, (m).s_axi_wvalid, \
        (m).s_axi_wready, (m).s_axi_bresp, (m).s_axi_bvalid, (m).s_axi_bready, (m).s_axi_araddr,                \
        (m).s_axi_arvalid, (m).s_axi_arready, (m).s_axi_rdata, (m).s_axi_rresp, (m).s_axi_rvalid,               \
        (m).s_axi_rready                                                                                        \
  }

// Random handshake timing of the master (the defaults: none).
struct AxilTiming {
  int max_aw_delay = 0;       // cycles before AWVALID, uniform 0..max
  int max_w_delay = 0;        // cycles before WVALID, independent of AW
  int max_ar_delay = 0;       // cycles before ARVALID
  double bready_prob = 1.0;   // BREADY high on this share of cycles
  double rready_prob = 1.0;   // RREADY high on this share of cycles
  std::uint64_t seed = 1;
};

// A timing that exercises every ordering: W up to 3 cycles before or after
// AW, reads delayed, half the response cycles stalled.
inline AxilTiming skewed_axil_timing(std::uint64_t seed) {
  AxilTiming t;
  t.max_aw_delay = 3;
  t.max_w_delay = 3;
  t.max_ar_delay = 2;
  t.bready_prob = 0.5;
  t.rready_prob = 0.5;
  t.seed = seed;
  return t;
}

template <class A>
class AxilMaster : public Agent {
 public:
  AxilMaster(const AxilPorts<A>& p, std::function<void()> step, std::uint64_t timeout = 1000)
      : p_(p), step_(std::move(step)), timeout_(timeout), rng_(1) {
    p_.awvalid = p_.wvalid = p_.arvalid = 0;
    p_.bready = p_.rready = 1;
    p_.wstrb = 0xF;
  }

  void set_timing(const AxilTiming& t) {
    t_ = t;
    rng_.seed(t.seed);
  }
  const AxilTiming& timing() const { return t_; }

  void write(std::uint32_t addr, std::uint32_t data) {
    wr_addr_ = addr;
    wr_data_ = data;
    wr_state_ = kStart;
    wait([this] { return wr_state_ == kIdle; }, "AXI-Lite write");
    if (last_bresp_ != 0) throw std::runtime_error("AXI-Lite write: BRESP " + std::to_string(last_bresp_));
  }
  std::uint32_t read(std::uint32_t addr) {
    rd_addr_ = addr;
    rd_state_ = kStart;
    wait([this] { return rd_state_ == kIdle; }, "AXI-Lite read");
    if (last_rresp_ != 0) throw std::runtime_error("AXI-Lite read: RRESP " + std::to_string(last_rresp_));
    return rd_result_;
  }

  const std::vector<std::string>& violations() const { return violations_; }
  // Transactions completed, and response cycles the master stalled.
  std::uint64_t writes() const { return writes_; }
  std::uint64_t reads() const { return reads_; }
  std::uint64_t response_stalls() const { return resp_stalls_; }
  // A reset of the slave ends its responses: nothing is checked meanwhile.
  void in_reset(bool r) override {
    in_reset_ = r;
    b_held_ = r_held_ = false;
  }

  void sample() override {
    if (in_reset_) return;
    // Slave monitor: a response stalled last cycle must still be there.
    if (b_held_ && (!p_.bvalid || p_.bresp != held_bresp_)) note("BVALID dropped or BRESP changed while BREADY low");
    if (r_held_ && (!p_.rvalid || p_.rdata != held_rdata_ || p_.rresp != held_rresp_))
      note("RVALID dropped or RDATA/RRESP changed while RREADY low");
    if (p_.bvalid && wr_state_ != kResp && !(wr_state_ == kAddr && aw_done_ && w_done_)) note("BVALID without a write");
    if (p_.rvalid && rd_state_ != kResp) note("RVALID without a read");
    b_held_ = p_.bvalid && !p_.bready;
    r_held_ = p_.rvalid && !p_.rready;
    held_bresp_ = p_.bresp;
    held_rdata_ = p_.rdata;
    held_rresp_ = p_.rresp;
    if (b_held_ || r_held_) ++resp_stalls_;

    if (wr_state_ == kAddr) {
      if (p_.awvalid && p_.awready) aw_done_ = true;
      if (p_.wvalid && p_.wready) w_done_ = true;
      if (aw_done_ && w_done_) wr_state_ = kResp;
    }
    if (wr_state_ == kResp && p_.bvalid && p_.bready) {
      last_bresp_ = p_.bresp;
      wr_state_ = kIdle;
      ++writes_;
    }
    if (rd_state_ == kAddr) {
      if (p_.arvalid && p_.arready) rd_state_ = kResp;
    } else if (rd_state_ == kResp && p_.rvalid && p_.rready) {
      rd_result_ = p_.rdata;
      last_rresp_ = p_.rresp;
      rd_state_ = kIdle;
      ++reads_;
    }
  }
  void drive() override {
    if (wr_state_ == kStart) {
      wr_state_ = kAddr;
      aw_done_ = w_done_ = false;
      aw_wait_ = uniform(t_.max_aw_delay);
      w_wait_ = uniform(t_.max_w_delay);
      p_.awaddr = static_cast<A>(wr_addr_);
      p_.wdata = wr_data_;
    } else if (wr_state_ == kAddr) {
      if (aw_wait_ > 0) --aw_wait_;
      if (w_wait_ > 0) --w_wait_;
    }
    p_.awvalid = wr_state_ == kAddr && !aw_done_ && aw_wait_ == 0;
    p_.wvalid = wr_state_ == kAddr && !w_done_ && w_wait_ == 0;
    if (rd_state_ == kStart) {
      rd_state_ = kAddr;
      ar_wait_ = uniform(t_.max_ar_delay);
      p_.araddr = static_cast<A>(rd_addr_);
    } else if (rd_state_ == kAddr && ar_wait_ > 0) {
      --ar_wait_;
    }
    p_.arvalid = rd_state_ == kAddr && ar_wait_ == 0;
    p_.bready = coin(t_.bready_prob);
    p_.rready = coin(t_.rready_prob);
  }

 private:
  enum State { kIdle, kStart, kAddr, kResp };
  void wait(const std::function<bool()>& done, const char* what) {
    for (std::uint64_t i = 0; i < timeout_ && !done(); ++i) step_();
    if (!done()) throw std::runtime_error(std::string(what) + ": no response");
  }
  int uniform(int max) { return max <= 0 ? 0 : std::uniform_int_distribution<int>(0, max)(rng_); }
  bool coin(double p) { return p >= 1.0 || std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }
  void note(const std::string& what) {
    if (violations_.size() < 16) violations_.push_back("AXI-Lite slave: " + what);
  }

  AxilPorts<A> p_;
  std::function<void()> step_;
  std::uint64_t timeout_;
  AxilTiming t_;
  std::mt19937_64 rng_;
  State wr_state_ = kIdle, rd_state_ = kIdle;
  bool aw_done_ = false, w_done_ = false;
  int aw_wait_ = 0, w_wait_ = 0, ar_wait_ = 0;
  std::uint32_t wr_addr_ = 0, wr_data_ = 0, rd_addr_ = 0, rd_result_ = 0;
  std::uint8_t last_bresp_ = 0, last_rresp_ = 0;
  bool in_reset_ = false, b_held_ = false, r_held_ = false;
  std::uint8_t held_bresp_ = 0, held_rresp_ = 0;
  std::uint32_t held_rdata_ = 0;
  std::vector<std::string> violations_;
  std::uint64_t writes_ = 0, reads_ = 0, resp_stalls_ = 0;
};

}  // namespace elas::verif
