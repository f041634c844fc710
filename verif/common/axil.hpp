// AXI4-Lite master for a verilated slave with ports s_axi_* (32-bit data).
// write()/read() are blocking: they step the simulation through the Sim
// until the response arrives (throwing after a timeout), with the other
// agents (streams) running meanwhile. AW and W are raised together; the
// master holds VALID until READY and keeps BREADY/RREADY high.
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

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

template <class A>
class AxilMaster : public Agent {
 public:
  AxilMaster(const AxilPorts<A>& p, std::function<void()> step, std::uint64_t timeout = 1000)
      : p_(p), step_(std::move(step)), timeout_(timeout) {
    p_.awvalid = p_.wvalid = p_.arvalid = 0;
    p_.bready = p_.rready = 1;
    p_.wstrb = 0xF;
  }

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

  void sample() override {
    if (wr_state_ == kAddr) {
      if (p_.awvalid && p_.awready) aw_done_ = true;
      if (p_.wvalid && p_.wready) w_done_ = true;
      if (aw_done_ && w_done_) wr_state_ = kResp;
    } else if (wr_state_ == kResp && p_.bvalid && p_.bready) {
      last_bresp_ = p_.bresp;
      wr_state_ = kIdle;
    }
    if (rd_state_ == kAddr) {
      if (p_.arvalid && p_.arready) rd_state_ = kResp;
    } else if (rd_state_ == kResp && p_.rvalid && p_.rready) {
      rd_result_ = p_.rdata;
      last_rresp_ = p_.rresp;
      rd_state_ = kIdle;
    }
  }
  void drive() override {
    if (wr_state_ == kStart) {
      wr_state_ = kAddr;
      aw_done_ = w_done_ = false;
      p_.awaddr = static_cast<A>(wr_addr_);
      p_.wdata = wr_data_;
    }
    p_.awvalid = wr_state_ == kAddr && !aw_done_;
    p_.wvalid = wr_state_ == kAddr && !w_done_;
    if (rd_state_ == kStart) {
      rd_state_ = kAddr;
      p_.araddr = static_cast<A>(rd_addr_);
    }
    p_.arvalid = rd_state_ == kAddr;
  }

 private:
  enum State { kIdle, kStart, kAddr, kResp };
  void wait(const std::function<bool()>& done, const char* what) {
    for (std::uint64_t i = 0; i < timeout_ && !done(); ++i) step_();
    if (!done()) throw std::runtime_error(std::string(what) + ": no response");
  }
  AxilPorts<A> p_;
  std::function<void()> step_;
  std::uint64_t timeout_;
  State wr_state_ = kIdle, rd_state_ = kIdle;
  bool aw_done_ = false, w_done_ = false;
  std::uint32_t wr_addr_ = 0, wr_data_ = 0, rd_addr_ = 0, rd_result_ = 0;
  std::uint8_t last_bresp_ = 0, last_rresp_ = 0;
};

}  // namespace elas::verif
