// Clocking for verilated models and the agent interface the BFMs implement.
//
// Handshake discipline (AXI: a transfer happens at a rising edge with VALID
// and READY high): every step() settles the model with the clock low, lets
// every agent SAMPLE the settled signals (what the coming rising edge will
// see), applies the rising edge, then lets every agent DRIVE its new outputs
// (changes right after the edge, as a registered master would).
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace elas::verif {

class Agent {
 public:
  virtual ~Agent() = default;
  virtual void sample() = 0;  // before the rising edge, signals settled
  virtual void drive() = 0;   // after the rising edge
  // Sim::reset() brackets the reset cycles with in_reset(true) / (false):
  // monitors ignore (and forget) what a reset cuts short.
  virtual void in_reset(bool) {}
};

// Model needs clk_i (and rst_ni for reset()).
template <class Model>
class Sim {
 public:
  explicit Sim(Model& m) : m_(m) {
    m_.clk_i = 0;
    m_.eval();
  }
  void add(Agent& a) { agents_.push_back(&a); }
  void step() {
    m_.clk_i = 0;
    m_.eval();
    for (Agent* a : agents_) a->sample();
    m_.clk_i = 1;
    m_.eval();
    for (Agent* a : agents_) a->drive();
    ++cycles_;
  }
  void step(std::uint64_t n) {
    for (std::uint64_t i = 0; i < n; ++i) step();
  }
  // Steps until done() or throws after max_cycles: nothing may hang.
  void run_until(const std::function<bool()>& done, std::uint64_t max_cycles, const std::string& what) {
    for (std::uint64_t i = 0; i < max_cycles; ++i) {
      if (done()) return;
      step();
    }
    if (!done()) throw std::runtime_error("timeout after " + std::to_string(max_cycles) + " cycles: " + what);
  }
  // Synchronous active-low reset for `cycles` rising edges.
  void reset(int cycles = 4) {
    for (Agent* a : agents_) a->in_reset(true);
    m_.rst_ni = 0;
    step(static_cast<std::uint64_t>(cycles));
    m_.rst_ni = 1;
    for (Agent* a : agents_) a->in_reset(false);
  }
  std::uint64_t cycles() const { return cycles_; }
  Model& model() { return m_; }

 private:
  Model& m_;
  std::vector<Agent*> agents_;
  std::uint64_t cycles_ = 0;
};

// A biased coin for VALID gaps and READY back-pressure; p = 1 always true.
class Coin {
 public:
  explicit Coin(std::uint64_t seed, double p = 1.0) : rng_(seed), p_(p) {}
  void set(double p) { p_ = p; }
  double p() const { return p_; }
  bool operator()() { return p_ >= 1.0 || std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p_; }

 private:
  std::mt19937_64 rng_;
  double p_;
};

}  // namespace elas::verif
