// AXI4-Stream source, sink and protocol monitor for verilated ports.
// T is the verilated TDATA type (CData/SData/IData/QData: uint8..64_t).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "sim.hpp"

namespace elas::verif {

template <class T>
struct Beat {
  T data{};
  bool last = false;
  bool operator==(const Beat& o) const { return data == o.data && last == o.last; }
};

// The beats of one frame: TLAST on the last.
template <class T>
std::vector<Beat<T>> frame_beats(const std::vector<T>& v) {
  std::vector<Beat<T>> b(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) b[i] = {v[i], i + 1 == v.size()};
  return b;
}

// Drives TVALID/TDATA/TLAST from a queue of beats. With probability
// 1 - valid_prob a cycle without a pending beat shows no TVALID (a gap);
// once TVALID is up it stays up with the same payload until TREADY.
template <class T>
class AxisSource : public Agent {
 public:
  AxisSource(std::uint8_t& tvalid, const std::uint8_t& tready, T& tdata, std::uint8_t* tlast, std::uint64_t seed,
             double valid_prob = 1.0)
      : tvalid_(tvalid), tready_(tready), tdata_(tdata), tlast_(tlast), coin_(seed, valid_prob) {
    tvalid_ = 0;
  }
  void push(T data, bool last) { q_.push_back({data, last}); }
  // A frame: TLAST on the last beat (or nowhere with last = false).
  void push_frame(const std::vector<T>& beats, bool last = true) {
    for (std::size_t i = 0; i < beats.size(); ++i) push(beats[i], last && i + 1 == beats.size());
  }
  void set_valid_prob(double p) { coin_.set(p); }
  bool idle() const { return q_.empty() && !presenting_; }
  std::size_t pending() const { return q_.size(); }
  std::uint64_t sent() const { return sent_; }
  std::uint64_t stall_cycles() const { return stalls_; }  // TVALID && !TREADY
  // The queued beats are dropped (a DMA stopped mid-frame); a beat already
  // presented stays up until it is taken, a core reset (in_reset) or
  // abort(), as the AXI4-Stream rule that the cores assert on their inputs
  // demands.
  void clear() {
    if (presenting_) {
      q_.erase(q_.begin() + 1, q_.end());
    } else {
      q_.clear();
    }
  }
  // Withdraws a presented beat without a handshake: only while the DUT
  // is reset or idle (its stream-input checks pause then), e.g. a DMA reset
  // after the core's CTRL.SOFT_RESET.
  void abort() {
    q_.clear();
    presenting_ = false;
    tvalid_ = 0;
  }
  // A reset ends every transfer: the beats of the interrupted frame go.
  void in_reset(bool r) override {
    if (r) abort();
  }

  void sample() override {
    if (!presenting_) return;
    if (tready_) {
      q_.pop_front();
      presenting_ = false;
      ++sent_;
    } else {
      ++stalls_;
    }
  }
  void drive() override {
    if (presenting_) return;  // TVALID held, payload stable
    if (!q_.empty() && coin_()) {
      presenting_ = true;
      tvalid_ = 1;
      tdata_ = q_.front().data;
      if (tlast_) *tlast_ = q_.front().last;
    } else {
      tvalid_ = 0;
    }
  }

 private:
  std::uint8_t& tvalid_;
  const std::uint8_t& tready_;
  T& tdata_;
  std::uint8_t* tlast_;
  Coin coin_;
  std::deque<Beat<T>> q_;
  bool presenting_ = false;
  std::uint64_t sent_ = 0, stalls_ = 0;
};

// Drives TREADY (high with probability ready_prob each cycle), collects the
// beats and checks the master's side of the protocol: once TVALID is seen
// without TREADY, the next cycle must show TVALID with the same payload.
template <class T>
class AxisSink : public Agent {
 public:
  AxisSink(const std::uint8_t& tvalid, std::uint8_t& tready, const T& tdata, const std::uint8_t* tlast,
           std::uint64_t seed, double ready_prob = 1.0)
      : tvalid_(tvalid), tready_(tready), tdata_(tdata), tlast_(tlast), coin_(seed, ready_prob) {
    tready_ = coin_() ? 1 : 0;
  }
  void set_ready_prob(double p) { coin_.set(p); }
  const std::vector<Beat<T>>& beats() const { return beats_; }
  std::size_t frames() const { return frames_; }
  // Beats of completed frames are moved out with take_frame().
  bool has_frame() const { return frames_ > taken_; }
  std::vector<T> take_frame() {
    std::vector<T> f;
    std::size_t i = 0;
    while (i < beats_.size()) {
      f.push_back(beats_[i].data);
      if (beats_[i++].last) break;
    }
    beats_.erase(beats_.begin(), beats_.begin() + static_cast<std::ptrdiff_t>(i));
    ++taken_;
    return f;
  }
  const std::vector<std::string>& violations() const { return violations_; }
  // Forgets everything received (e.g. a partial frame cut by a reset).
  void clear() {
    beats_.clear();
    frames_ = taken_ = 0;
    waiting_ = false;
  }
  // While the DUT is held in reset nothing is taken or checked: a reset ends
  // every transfer, so a stalled beat may vanish.
  void set_in_reset(bool r) {
    in_reset_ = r;
    waiting_ = false;
  }
  void in_reset(bool r) override { set_in_reset(r); }

  void sample() override {
    if (in_reset_) return;
    const bool valid = tvalid_ != 0;
    const bool last = tlast_ ? *tlast_ != 0 : false;
    if (waiting_ && (!valid || tdata_ != held_.data || last != held_.last))
      violations_.push_back("payload changed or TVALID dropped while stalled, beat " + std::to_string(count_));
    waiting_ = false;
    if (!valid) return;
    if (tready_) {
      beats_.push_back({tdata_, last});
      ++count_;
      if (last) ++frames_;
    } else {
      waiting_ = true;
      held_ = {tdata_, last};
    }
  }
  void drive() override { tready_ = coin_() ? 1 : 0; }

 private:
  const std::uint8_t& tvalid_;
  std::uint8_t& tready_;
  const T& tdata_;
  const std::uint8_t* tlast_;
  Coin coin_;
  std::vector<Beat<T>> beats_;
  std::vector<std::string> violations_;
  Beat<T> held_;
  bool waiting_ = false, in_reset_ = false;
  std::size_t frames_ = 0, taken_ = 0;
  std::uint64_t count_ = 0;
};

}  // namespace elas::verif
