// The frame rate a ZC706 would reach with measured figures: the two
// accelerator passes from their cycle counters at the PL clock, bounded by
// the DMA bytes over an HP port, and the host's stages scaled from this
// machine to the Cortex-A9. The rate comes from the schedule the pipelined
// driver (frame_pipeline.hpp) follows, replayed with those durations
// (schedule_frames): support of frame k+1, host of frame k and dense of
// frame k-1 overlap, each pass holding one of its pair's two buffer sets.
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

// One frame's durations in a schedule, ms: `prep` is the frame buffer the
// hardware thread builds before the support pass, `host` the host stages
// (F4 unpacking, H1..H4) on a host thread.
struct FrameCost {
  double prep = 0, support = 0, host = 0, dense = 0;
};

struct ScheduleShape {
  int pairs = 1, host_threads = 1;
  bool pipelined = true;  // false: each frame's steps one after the other
};

struct ScheduleRun {
  double makespan_ms = 0;  // first support start to the last result out (results leave in input order)
  // Mean time between consecutive results over the second half of the
  // frames; for fewer than 16 frames, the makespan over the frames.
  double period_ms = 0;
  double fps() const { return period_ms > 0 ? 1000.0 / period_ms : 0; }
};

// Replays FramePipeline's policy (frame k on pair k mod P, one support and
// one dense pass per pair at a time, two buffer sets per pair, at most
// 2P + T + 1 frames in flight, host stages oldest first on T threads,
// dense passes in order per pair) with the given durations.
ScheduleRun schedule_frames(const std::vector<FrameCost>& frames, const ScheduleShape& shape);

// A frame's measured figures: its pass counters and its host stage times
// on the machine that ran it.
struct FrameFigures {
  FrameStats stats;
  double prep_ms = 0;  // "frame buffer"
  double host_ms = 0;  // every other host stage
};

// A sequence's figures on the ZC706: per frame the passes from their
// cycles (bounded by the DMA bytes), the host stages x a9_factor, then the
// schedules (sequential; pipelined 1 pair 1 core, 1 pair 2 cores, 2 pairs
// 2 cores). The averages of the frames fill support_ms .. host_ms_a9.
Zc706Model model_zc706(const std::vector<FrameFigures>& frames, const Zc706Assumptions& a = {});

// One frame, as a sequence of it repeated: host_ms is the frame's host-side
// stage times on this machine (everything the ARM does per frame).
Zc706Model model_zc706(const FrameStats& stats, double host_ms, const Zc706Assumptions& a = {});

// A frame's figures from its result: the "frame buffer" stage, the other
// host stages.
FrameFigures frame_figures(const DriverResult& r);

// Sum of a result's stage times that run on the host (every stage whose
// name does not end in "(FPGA)").
double host_stage_ms(const PipelineResult& r);

}  // namespace elas::driver
