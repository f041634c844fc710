#include "elas/driver/frame_rate_model.hpp"

#include <algorithm>

namespace elas::driver {

double host_stage_ms(const PipelineResult& r) {
  double ms = 0;
  const std::string fpga = "(FPGA)";
  for (const auto& s : r.stages)
    if (s.name.size() < fpga.size() || s.name.compare(s.name.size() - fpga.size(), fpga.size(), fpga) != 0) ms += s.ms;
  return ms;
}

Zc706Model model_zc706(const FrameStats& stats, double host_ms, const Zc706Assumptions& a) {
  Zc706Model m;
  m.assumptions = a;
  // Each DMA sits on its own HP port; a pass lasts at least as long as its
  // largest transfer takes there.
  auto largest = [&stats](const std::string& dev_prefix_a, const std::string& dev_prefix_b) {
    std::uint64_t b = 0;
    for (const auto& t : stats.dma)
      if (t.channel.rfind(dev_prefix_a, 0) == 0 || (!dev_prefix_b.empty() && t.channel.rfind(dev_prefix_b, 0) == 0))
        b = std::max(b, t.bytes);
    return static_cast<double>(b);
  };
  const double s_dma_ms = 1e3 * largest("elas_dma_support", "") / a.hp_bytes_per_s;
  const double d_dma_ms = 1e3 * largest("elas_dma_dense", "elas_dma_grid") / a.hp_bytes_per_s;
  m.support_ms = std::max(1e3 * stats.support.cycles / a.clock_hz, s_dma_ms);
  m.dense_ms = std::max(1e3 * stats.dense.cycles / a.clock_hz, d_dma_ms);
  m.host_ms_here = host_ms;
  m.host_ms_a9 = host_ms * a.a9_factor;
  const double s = m.support_ms, d = m.dense_ms, h = m.host_ms_a9;
  m.schedules = {
      {"sequential (support, host, dense), 1 pair, 1 ARM core", s + h + d},
      {"pipelined, 1 pair, 1 ARM core", std::max({s, h, d})},
      {"pipelined, 1 pair, 2 ARM cores", std::max({s, h / 2, d})},
      {"pipelined, 2 pairs, 2 ARM cores", std::max({s / 2, h / 2, d / 2})},
  };
  return m;
}

}  // namespace elas::driver
