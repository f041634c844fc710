#include "elas/driver/frame_rate_model.hpp"

#include <algorithm>
#include <array>
#include <deque>
#include <limits>
#include <stdexcept>

namespace elas::driver {
namespace {

// Sequences shorter than this are timed from the start (schedule_frames).
constexpr std::size_t kSteadyStateFrames = 16;

bool is_fpga_stage(const std::string& name) {
  const std::string fpga = "(FPGA)";
  return name.size() >= fpga.size() && name.compare(name.size() - fpga.size(), fpga.size(), fpga) == 0;
}

// A pass's time on the ZC706: its cycles at the PL clock, at least its
// largest DMA transfer over one HP port (each DMA sits on its own port).
double pass_ms(const FrameStats& stats, const PassStats& pass, std::initializer_list<const char*> dmas,
               const Zc706Assumptions& a) {
  std::uint64_t largest = 0;
  for (const auto& t : stats.dma)
    for (const char* prefix : dmas)
      if (t.channel.rfind(prefix, 0) == 0) largest = std::max(largest, t.bytes);
  return std::max(1e3 * pass.cycles / a.clock_hz, 1e3 * static_cast<double>(largest) / a.hp_bytes_per_s);
}

}  // namespace

double host_stage_ms(const PipelineResult& r) {
  double ms = 0;
  for (const auto& s : r.stages)
    if (!is_fpga_stage(s.name)) ms += s.ms;
  return ms;
}

FrameFigures frame_figures(const DriverResult& r) {
  FrameFigures f;
  f.stats = r.stats;
  for (const auto& s : r.pipeline.stages) {
    if (is_fpga_stage(s.name)) continue;
    (s.name == "frame buffer" ? f.prep_ms : f.host_ms) += s.ms;
  }
  return f;
}

ScheduleRun schedule_frames(const std::vector<FrameCost>& frames, const ScheduleShape& shape) {
  ScheduleRun run;
  const std::size_t n = frames.size();
  if (n == 0) return run;
  if (shape.pairs < 1 || shape.host_threads < 1) throw std::invalid_argument("schedule: pairs and host threads >= 1");
  std::vector<double> end(n, 0);
  if (!shape.pipelined) {
    double t = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const FrameCost& f = frames[i];
      t += f.prep + f.support + f.host + f.dense;
      end[i] = t;
    }
  } else {
    enum St { kWaiting, kSupport, kSupported, kHost, kHosted, kDense, kDone };
    const std::size_t pairs = static_cast<std::size_t>(shape.pairs);
    const std::size_t window = 2 * pairs + static_cast<std::size_t>(shape.host_threads) + 1;
    std::vector<St> st(n, kWaiting);
    std::vector<double> until(n, 0);  // end of the running step
    std::vector<int> set_of_support(n, -1), set_of_dense(n, -1);
    std::vector<std::size_t> support_busy(pairs, n), dense_busy(pairs, n);
    std::vector<std::array<bool, 2>> sets(pairs, {false, false});
    int hosts = 0;
    std::size_t next = 0, first_out = 0, started = 0;
    double t = 0;
    auto free_set = [&](std::size_t p) { return sets[p][0] ? (sets[p][1] ? -1 : 1) : 0; };
    while (first_out < n) {
      // Start everything that can start now (the pipeline's greedy order).
      while (first_out < n && st[first_out] == kDone) ++first_out;
      if (next < n) {
        const std::size_t p = next % pairs;
        if (next - first_out < window && support_busy[p] == n && free_set(p) >= 0) {
          const int s = free_set(p);
          sets[p][s] = true;
          set_of_support[next] = s;
          support_busy[p] = next;
          st[next] = kSupport;
          until[next] = t + frames[next].prep + frames[next].support;
          ++next;
          ++started;
          continue;  // the next frame may go to the other pair at once
        }
      }
      for (std::size_t p = 0; p < pairs; ++p) {
        if (dense_busy[p] != n || free_set(p) < 0) continue;
        for (std::size_t i = first_out; i < next; ++i) {
          if (i % pairs != p || st[i] == kDense || st[i] == kDone) continue;
          if (st[i] == kHosted) {
            const int s = free_set(p);
            sets[p][s] = true;
            set_of_dense[i] = s;
            dense_busy[p] = i;
            st[i] = kDense;
            until[i] = t + frames[i].dense;
          }
          break;
        }
      }
      for (std::size_t i = first_out; i < next && hosts < shape.host_threads; ++i)
        if (st[i] == kSupported) {
          st[i] = kHost;
          until[i] = t + frames[i].host;
          ++hosts;
        }
      // Advance to the earliest end of a running step; finish every step
      // ending then.
      double tn = std::numeric_limits<double>::infinity();
      for (std::size_t i = first_out; i < next; ++i)
        if (st[i] == kSupport || st[i] == kHost || st[i] == kDense) tn = std::min(tn, until[i]);
      if (tn == std::numeric_limits<double>::infinity()) break;  // nothing runs: all done
      t = tn;
      for (std::size_t i = first_out; i < next; ++i) {
        if (until[i] != t) continue;
        const std::size_t p = i % pairs;
        if (st[i] == kSupport) {
          st[i] = kSupported;
          sets[p][set_of_support[i]] = false;
          support_busy[p] = n;
        } else if (st[i] == kHost) {
          st[i] = kHosted;
          --hosts;
        } else if (st[i] == kDense) {
          st[i] = kDone;
          sets[p][set_of_dense[i]] = false;
          dense_busy[p] = n;
          end[i] = t;
        }
      }
    }
  }
  // Results are handed out in input order (FramePipeline): frame i is out
  // when it and every frame before it are done. (With two pairs a frame can
  // finish before an earlier one on the other pair.)
  for (std::size_t i = 1; i < n; ++i) end[i] = std::max(end[i], end[i - 1]);
  run.makespan_ms = end.back();
  // The steady state: the second half of the results over the time since
  // the first half was out (the pipeline's fill left out; results of two
  // host threads come in pairs, so the span runs from the end of a group
  // to the end of one). A short sequence has no steady state to speak of
  // (one slow frame, then the frames queued behind it come out in a burst):
  // everything from the start, fill included.
  if (n >= kSteadyStateFrames) {
    const std::size_t h = n / 2;
    run.period_ms = (end.back() - end[h - 1]) / static_cast<double>(n - h);
  } else {
    run.period_ms = end.back() / static_cast<double>(n);
  }
  return run;
}

Zc706Model model_zc706(const std::vector<FrameFigures>& frames, const Zc706Assumptions& a) {
  Zc706Model m;
  m.assumptions = a;
  if (frames.empty()) return m;
  std::vector<FrameCost> costs;
  for (const FrameFigures& f : frames) {
    FrameCost c;
    c.prep = f.prep_ms * a.a9_factor;
    c.host = f.host_ms * a.a9_factor;
    c.support = pass_ms(f.stats, f.stats.support, {"elas_dma_support"}, a);
    c.dense = pass_ms(f.stats, f.stats.dense, {"elas_dma_dense", "elas_dma_grid"}, a);
    costs.push_back(c);
    m.support_ms += c.support;
    m.dense_ms += c.dense;
    m.host_ms_here += f.prep_ms + f.host_ms;
  }
  const double nf = static_cast<double>(frames.size());
  m.support_ms /= nf;
  m.dense_ms /= nf;
  m.host_ms_here /= nf;
  m.host_ms_a9 = m.host_ms_here * a.a9_factor;
  auto period = [&](int pairs, int threads, bool pipelined) {
    return schedule_frames(costs, {pairs, threads, pipelined}).period_ms;
  };
  m.schedules = {
      {"sequential (support, host, dense), 1 pair, 1 ARM core", period(1, 1, false)},
      {"pipelined, 1 pair, 1 ARM core", period(1, 1, true)},
      {"pipelined, 1 pair, 2 ARM cores", period(1, 2, true)},
      {"pipelined, 2 pairs, 2 ARM cores", period(2, 2, true)},
  };
  return m;
}

Zc706Model model_zc706(const FrameStats& stats, double host_ms, const Zc706Assumptions& a) {
  // The steady state of a sequence of this frame: long enough for the
  // pipeline's fill and drain to fade from the mean period.
  constexpr int kRepeat = 64;
  FrameFigures f;
  f.stats = stats;
  f.host_ms = host_ms;
  return model_zc706(std::vector<FrameFigures>(kRepeat, f), a);
}

}  // namespace elas::driver
