// The pipelined driver (frame_pipeline.hpp) on the simulated SoC: frames in
// order and equal to run_frame's, frame by frame, with one pair and one or
// two host threads and with two pairs; a pass that fails stops the run
// naming its frame and leaves the hardware recovered. And the schedule
// model that turns per-frame figures into a frame rate.
#include <catch2/catch.hpp>
#include <random>
#include <future>
#include <thread>

#include <sys/resource.h>

#include "elas/driver/frame_pipeline.hpp"
#include "elas/driver/frame_rate_model.hpp"
#include "elas/synth_scene.hpp"
#include "sim_platform.hpp"
#include "soc_test_helpers.hpp"

using elas::ImageU8;
using elas::PipelineParams;
using elas::driver::DriverOptions;
using elas::driver::ElasDriver;
using elas::driver::FramePipeline;
using elas::driver::PipelinedFrame;
using elas::driver::StereoFrame;
using elas::soc::SimConfig;
using elas::soc::SimPlatform;
using elas::soc::test::require_same;
using elas::soc::test::triangulate;

namespace {

std::vector<StereoFrame> frames(int n, int w, int h) {
  std::vector<StereoFrame> v;
  std::mt19937_64 rng(7);
  for (int k = 0; k < n; ++k) {
    StereoFrame f;
    f.name = "f" + std::to_string(k);
    if (k % 3 == 2) {
      f.left = elas::soc::test::noise_image(w, h, rng, true);
      f.right = elas::soc::test::shifted(f.left, rng, 30);
    } else {
      const elas::SynthScene sc = elas::make_synth_scene(w, h, static_cast<std::uint32_t>(k + 3));
      f.left = sc.left;
      f.right = sc.right;
    }
    v.push_back(std::move(f));
  }
  return v;
}

PipelineParams hw_params(const ElasDriver& d) { return d.adopt_hardware(PipelineParams{}); }

elas::PipelineInputs host_inputs() {
  elas::PipelineInputs in;
  in.triangulate = triangulate;
  return in;
}

// Runs `input` through the pipeline on `pairs` pairs with `threads` host threads.
std::vector<PipelinedFrame> pipelined(const std::vector<StereoFrame>& input, int pairs, int threads,
                                      SimPlatform* keep = nullptr) {
  SimConfig c;
  c.pairs = pairs;
  SimPlatform own(c);
  SimPlatform& plat = keep ? *keep : own;
  std::vector<std::unique_ptr<ElasDriver>> drivers;
  std::vector<ElasDriver*> ptrs;
  for (int k = 0; k < pairs; ++k) {
    DriverOptions o;
    o.pair = k;
    drivers.push_back(std::make_unique<ElasDriver>(plat, o));
    drivers.back()->open();
    drivers.back()->configure(hw_params(*drivers.back()));
    ptrs.push_back(drivers.back().get());
  }
  elas::driver::PipelineOptions po;
  po.host_threads = threads;
  FramePipeline pipe(ptrs, host_inputs(), po);
  std::size_t next = 0;
  std::vector<PipelinedFrame> out;
  pipe.run(
      [&](StereoFrame& f) {
        if (next == input.size()) return false;
        f = input[next++];
        return true;
      },
      [&](PipelinedFrame&& r) { out.push_back(std::move(r)); });
  for (const auto& v : plat.violations()) FAIL_CHECK("DMA model: " << v);
  return out;
}

}  // namespace

TEST_CASE("pipeline: results in order, equal to run_frame, one pair and two", "[soc][pipeline]") {
  const auto input = frames(7, 72, 48);
  // The unpipelined run, frame by frame.
  SimPlatform plat;
  ElasDriver drv(plat);
  drv.open();
  drv.configure(hw_params(drv));
  std::vector<elas::driver::DriverResult> seq;
  for (const auto& f : input) {
    elas::PipelineInputs in = host_inputs();
    in.left = &f.left;
    in.right = &f.right;
    seq.push_back(drv.run_frame(in));
  }
  for (const auto& [pairs, threads] : std::vector<std::pair<int, int>>{{1, 1}, {1, 2}, {2, 2}}) {
    INFO(pairs << " pair(s), " << threads << " host thread(s)");
    const auto out = pipelined(input, pairs, threads);
    REQUIRE(out.size() == input.size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      INFO("frame " << k);
      CHECK(out[k].index == k);
      CHECK(out[k].name == input[k].name);
      CHECK(out[k].timeline.pair == static_cast<int>(k) % pairs);
      require_same(out[k].result.pipeline, seq[k].pipeline);
      CHECK(out[k].result.stats.support.points == seq[k].stats.support.points);
      // Frame k is the (k / P + 1)-th frame of its pair's dense core.
      CHECK(out[k].result.stats.dense.frames == k / static_cast<std::size_t>(pairs) + 1);
      // Each step in order: support, host, dense.
      const auto& t = out[k].timeline;
      CHECK(t.support_end <= t.host_start);
      CHECK(t.host_end <= t.dense_start);
    }
    if (threads == 2) {
      bool both = false;
      for (const auto& f : out) both = both || f.timeline.host_thread == 1;
      CHECK(both);  // the second host thread took frames
    }
  }
}

TEST_CASE("pipeline: both buffer sets are carved before the first pass", "[soc][pipeline]") {
  SimPlatform plat;
  const auto out = pipelined(frames(3, 64, 40), 1, 1, &plat);
  CHECK(out.size() == 3);
  CHECK(plat.allocations() == 8);  // frame, records, grid, disp; frame.1, ...
}

namespace {
// Page faults of the calling thread so far (-1: no count; no Catch2
// assertion here, as it runs on other threads too).
long thread_faults() {
  rusage u{};
  return getrusage(RUSAGE_THREAD, &u) == 0 ? u.ru_minflt + u.ru_majflt : -1;
}
}  // namespace

TEST_CASE("pipeline: each host thread's scratch is grown before its first frame", "[soc][pipeline]") {
  // The same frame's host stages, its storage prepared as the pipeline
  // prepares it, on a thread that has never run any: what a host thread's
  // first frame cost before the pipeline grew its scratch. The thread
  // stays alive until the pipeline has run, so that no host thread starts
  // on its malloc arena (whose pages it has touched already).
  const auto input = frames(2, 320, 160);
  long cold = -1;
  std::promise<void> measured, pipeline_done;
  std::thread cold_thread;
  {
    SimPlatform plat;
    ElasDriver drv(plat);
    drv.open();
    drv.configure(hw_params(drv));
    drv.prepare_host(input[0].left.width, input[0].left.height, 1);
    elas::driver::FrameJob job = drv.start_support(input[0].left, input[0].right, 0);
    drv.wait_support(job);
    drv.finish_support(job);
    elas::PipelineInputs in = host_inputs();
    in.left = &input[0].left;
    in.right = &input[0].right;
    const PipelineParams params = drv.params();
    cold_thread = std::thread([&, done = pipeline_done.get_future()] {
      const long f0 = thread_faults();
      ElasDriver::host_stages(job, in, params);
      const long f1 = thread_faults();
      cold = f0 >= 0 && f1 >= 0 ? f1 - f0 : -1;
      measured.set_value();
      done.wait();
    });
    measured.get_future().wait();
  }
  const auto out = pipelined(input, 1, 2);
  pipeline_done.set_value();
  cold_thread.join();
  REQUIRE(cold >= 0);
  REQUIRE(out.size() == 2);
  REQUIRE(out[0].timeline.host_thread != out[1].timeline.host_thread);  // each thread's first frame
  for (const auto& f : out) {
    INFO(f.name << " on host thread " << f.timeline.host_thread << ": " << f.timeline.host_faults
                << " page faults, a cold thread " << cold);
    REQUIRE(f.timeline.host_faults >= 0);
    // The frame's storage and the thread's scratch were ready: a few pages
    // at most where a cold thread takes a couple of hundred.
    CHECK(f.timeline.host_faults * 10 < cold);
  }
}

TEST_CASE("pipeline: a pass that never completes stops the run naming it, and the pairs recover", "[soc][pipeline]") {
  SimPlatform plat;
  DriverOptions o;
  o.timeout = std::chrono::milliseconds(2);
  ElasDriver drv(plat, o);
  drv.open();
  drv.configure(hw_params(drv));
  const auto input = frames(4, 64, 40);
  plat.hold_irq_low("elas_dma_dense0", true);
  FramePipeline pipe({&drv}, host_inputs());
  std::size_t next = 0, outputs = 0;
  auto source = [&](StereoFrame& f) {
    if (next == input.size()) return false;
    f = input[next++];
    return true;
  };
  CHECK_THROWS_WITH(pipe.run(source, [&](PipelinedFrame&&) { ++outputs; }),
                    Catch::Contains("elas_dense0: dense pass: no completion interrupt from elas_dma_dense0"));
  CHECK(pipe.failed_frame() == std::optional<std::size_t>(0));
  CHECK(outputs == 0);
  // Recovered: the same driver runs the frames again, exactly.
  plat.clear_faults();
  next = 0;
  std::vector<PipelinedFrame> out;
  pipe.run(source, [&](PipelinedFrame&& r) { out.push_back(std::move(r)); });
  REQUIRE(out.size() == input.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    require_same(out[k].result.pipeline, elas::soc::test::run_ref(input[k].left, input[k].right, drv.params()));
}

TEST_CASE("schedule model: the pipeline's policy replayed with durations", "[soc][pipeline][perf]") {
  using elas::driver::FrameCost;
  using elas::driver::schedule_frames;
  const std::vector<FrameCost> host_bound(200, FrameCost{0, 5, 10, 3});
  CHECK(schedule_frames(host_bound, {1, 1, false}).period_ms == Approx(18));
  CHECK(schedule_frames(host_bound, {1, 1, true}).period_ms == Approx(10).margin(0.05));
  CHECK(schedule_frames(host_bound, {1, 2, true}).period_ms == Approx(5).margin(0.05));  // support-bound now
  CHECK(schedule_frames(host_bound, {2, 2, true}).period_ms == Approx(5).margin(0.05));  // host-bound on 2 threads
  const std::vector<FrameCost> fpga_bound(200, FrameCost{1, 6, 4, 2});
  CHECK(schedule_frames(fpga_bound, {1, 1, true}).period_ms == Approx(7).margin(0.05));  // prep + support
  CHECK(schedule_frames(fpga_bound, {2, 1, true}).period_ms == Approx(4).margin(0.05));  // one host thread
  CHECK(schedule_frames(fpga_bound, {2, 2, true}).period_ms == Approx(3.5).margin(0.05));
  // One frame: its steps in a row, whatever the shape.
  CHECK(schedule_frames({FrameCost{1, 2, 3, 4}}, {2, 2, true}).makespan_ms == Approx(10));
  // Two pairs, frame 0 slow on the host: frame 1 (pair 1) is done first but
  // is out only after frame 0, so no interval is negative.
  const std::vector<FrameCost> slow_first{{0, 1, 20, 1}, {0, 1, 1, 1}, {0, 1, 1, 1}, {0, 1, 1, 1}};
  const auto two_pairs = schedule_frames(slow_first, {2, 2, true});
  // Frame 0 is done at 1 + 20 + 1 = 22; frames 1 and 3 (pair 1) at 3 and 5
  // but out after it; frame 2's dense pass follows frame 0's on pair 0: 23.
  CHECK(two_pairs.makespan_ms == Approx(23));
  CHECK(two_pairs.period_ms == Approx(23.0 / 4));  // short: timed from the start
  // A short sequence with one slow frame in the middle is timed from the
  // start (fill and the slow frame included), not by the burst of queued
  // results after it.
  std::vector<FrameCost> one_slow(6, FrameCost{0, 2, 10, 2});
  one_slow[2].host = 100;
  const auto burst = schedule_frames(one_slow, {1, 2, true});
  CHECK(burst.period_ms == Approx(burst.makespan_ms / 6));
  CHECK(burst.period_ms > 10);
  // The modeled rates of a sequence: 4 schedules, pipelining never slower.
  elas::driver::FrameFigures f;
  f.stats.support.cycles = 1'000'000;  // 5 ms at 200 MHz
  f.stats.dense.cycles = 600'000;
  f.host_ms = 1.0;  // x 12 on the A9
  const auto m = elas::driver::model_zc706(std::vector<elas::driver::FrameFigures>(20, f));
  REQUIRE(m.schedules.size() == 4);
  CHECK(m.schedules[0].period_ms == Approx(5 + 3 + 12.057).margin(0.01));
  CHECK(m.schedules[1].period_ms == Approx(12.057).margin(0.01));
  CHECK(m.schedules[2].period_ms == Approx(6.03).margin(0.05));
  CHECK(m.schedules[3].period_ms == Approx(6.03).margin(0.05));
}
