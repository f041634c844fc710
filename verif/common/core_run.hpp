// The one result shape of both core testbenches (SupportBench::run,
// DenseBench::run): the output frame's beats, STATUS and the counters as
// the registers read after the frame, and the monitors' findings, which the
// benches check before they return (a protocol violation throws).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "elas/regmap_generated.hpp"

namespace elas::verif {

template <class T>
struct CoreRun {
  std::vector<T> beats;      // the output frame, up to and including TLAST
  std::uint32_t status = 0;  // STATUS after the frame (before it is cleared)
  std::uint32_t cycles = 0, in_stalls = 0, out_stalls = 0, points = 0, frames = 0;
};

// Reads STATUS and the counters through `read` (an AXI-Lite read).
template <class T, class Read>
void read_core_counters(CoreRun<T>& r, Read&& read) {
  namespace rm = elas::regmap;
  r.status = read(rm::REG_STATUS);
  r.cycles = read(rm::REG_CYCLES);
  r.in_stalls = read(rm::REG_IN_STALLS);
  r.out_stalls = read(rm::REG_OUT_STALLS);
  r.points = read(rm::REG_POINTS);
  r.frames = read(rm::REG_FRAMES);
}

// Throws with the first finding of each monitor (output stream, AXI-Lite).
inline void require_no_violations(const std::vector<std::string>& stream, const char* stream_name,
                                  const std::vector<std::string>& axil) {
  if (!stream.empty()) throw std::runtime_error(std::string(stream_name) + ": " + stream.front());
  if (!axil.empty()) throw std::runtime_error(axil.front());
}

}  // namespace elas::verif
