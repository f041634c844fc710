// Frames pipelined through one or two accelerator pairs: while the ARM runs
// the host stages (F4 unpacking, H1..H4) of frame k, the support core
// already takes frame k+1 and the dense core finishes frame k-1. Host
// stages of consecutive frames may run on two threads (the Zynq's two
// Cortex-A9 cores), and with two pairs frame k goes to pair k mod 2.
//
// One thread (the caller's) does every hardware access and every wait, so
// the Platform needs no locking; host stages run on worker threads and
// touch only their frame's CPU-side data. A pass holds one of its pair's
// two buffer sets from its start to its completion (a support pass and a
// dense pass in flight use different sets); host stages need none, so two
// sets suffice for any number of host threads. Results come out in input
// order and equal run_frame's, frame by frame.
//
// Before the first pass the pipeline carves both buffer sets of every
// pair, prepares the CPU-side storage of every frame a pair can have in
// flight (ElasDriver::prepare_host) and grows each host thread's scratch
// on that thread (prepare_host_thread), so that no frame's host stages
// take page faults. Each frame's host stages run on its host thread alone
// (PipelineParams::threads is taken as 1 there: the host threads are the
// cores).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "elas/driver/elas_driver.hpp"

namespace elas::driver {

struct StereoFrame {
  std::string name;
  ImageU8 left, right;
};

// When each step of a frame ran, in ms of the host's steady clock since
// the run started (the board's real schedule; on the simulated SoC the
// pass times are simulation times).
struct FrameTimeline {
  double support_start = 0, support_end = 0, host_start = 0, host_end = 0, dense_start = 0, dense_end = 0;
  int pair = 0, host_thread = 0;
  // Page faults the host thread took in the frame's host stages (minor and
  // major; -1 where the count is not available). A pipeline grows each
  // host thread's scratch and every frame's storage before the first pass,
  // so after the first frame of each size this stays near zero.
  long host_faults = -1;
};

struct PipelinedFrame {
  std::size_t index = 0;
  std::string name;
  DriverResult result;
  FrameTimeline timeline;
};

struct PipelineOptions {
  int host_threads = 1;  // 1 or 2 (the Zynq has two cores)
  // Longest wait for any event before the host threads are checked again.
  std::chrono::microseconds slice = std::chrono::milliseconds(1);
};

class FramePipeline {
 public:
  // `drivers`: one per accelerator pair, opened and configured with the
  // same parameters. `in_template` gives the host stages' triangulator and
  // optional prior override (its images are ignored).
  FramePipeline(std::vector<ElasDriver*> drivers, PipelineInputs in_template, PipelineOptions options = {});

  // Pulls frames from `next` (false: no frame left) and hands each result
  // to `done` in input order. On an error every host thread is joined and
  // every pair recovered (ElasDriver::recover) before the error propagates;
  // failed_frame() then names the frame.
  void run(const std::function<bool(StereoFrame&)>& next, const std::function<void(PipelinedFrame&&)>& done);

  std::optional<std::size_t> failed_frame() const { return failed_; }
  // Wall time of the last run, ms.
  double wall_ms() const { return wall_ms_; }

 private:
  std::vector<ElasDriver*> drivers_;
  PipelineInputs in_template_;
  PipelineOptions options_;
  std::optional<std::size_t> failed_;
  double wall_ms_ = 0;
};

}  // namespace elas::driver
