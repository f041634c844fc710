// The frame rate a ZC706 would reach with a frame's measured figures: the
// two accelerator passes from their cycle counters at the PL clock, bounded
// by the DMA bytes over an HP port, and the host's stages scaled from this
// machine to the Cortex-A9. Pipelined, support of frame k+1, host of frame k
// and dense of frame k-1 overlap, so the slowest of the three sets the rate.
#pragma once

#include <string>
#include <vector>

#include "elas/driver/elas_driver.hpp"

namespace elas::driver {

struct Zc706Assumptions {
  double clock_hz = 200e6;      // PL clock of the accelerators
  double hp_bytes_per_s = 1.2e9;  // one 64-bit HP port at 150 MHz (UG585), per DMA
  // Cortex-A9 (800 MHz) time per time on this machine: Rahnama et al.
  // measured their triangulation 84.4 ms on the ZC706's ARM against 7 ms on
  // an Intel i7, i.e. x12.
  double a9_factor = 84.4 / 7.0;
};

struct Zc706Schedule {
  std::string name;
  double period_ms = 0;
  double fps() const { return period_ms > 0 ? 1000.0 / period_ms : 0; }
};

struct Zc706Model {
  Zc706Assumptions assumptions;
  double support_ms = 0, dense_ms = 0;  // per pass: max(cycles / clock, largest DMA transfer / HP rate)
  double host_ms_here = 0;              // the frame's host stages measured here
  double host_ms_a9 = 0;                // scaled to the Cortex-A9
  std::vector<Zc706Schedule> schedules;
};

// host_ms: the frame's host-side stage times on this machine (everything
// the ARM does per frame: frame buffer, record unpacking, H1..H4).
Zc706Model model_zc706(const FrameStats& stats, double host_ms, const Zc706Assumptions& a = {});

// Sum of a result's stage times that run on the host (every stage whose
// name does not end in "(FPGA)").
double host_stage_ms(const PipelineResult& r);

}  // namespace elas::driver
