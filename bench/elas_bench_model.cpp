// Times the reference model stage by stage, measured outside the tests.
//
//   elas-bench-model                       whole pipeline, one thread and all
//                                          threads (default pair: Aloe at half
//                                          size, opencv-doc)
//   elas-bench-model --host-only [--synth 1242x375 --seed 3]
//                                          H1..H4 alone (one thread, thread CPU
//                                          time, median of --repeat runs) on
//                                          the pair's F4 points, with the
//                                          estimated Cortex-A9 time
//   elas-bench-model --host-only --callgrind ...
//                                          under valgrind --tool=callgrind: one
//                                          more run after the timed ones with a
//                                          callgrind dump per stage (the
//                                          instruction counts of
//                                          bench/host_callgrind.sh)
//   elas-bench-model --sequence 50 [--synth 1242x375]
//                                          H1..H4 per frame over synthetic
//                                          frames (seeds 1..N): median, p99, max
//
// The F1..F4 stages that feed --host-only and --sequence run once per frame
// with all threads and are not timed.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <fmt/core.h>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#define ELAS_CALLGRIND_DUMP(name) CALLGRIND_DUMP_STATS_AT(name)
#define ELAS_CALLGRIND_ZERO() CALLGRIND_ZERO_STATS
#else  // no valgrind headers: --callgrind cannot mark the stages
#define ELAS_CALLGRIND_DUMP(name) ((void)(name))
#define ELAS_CALLGRIND_ZERO() ((void)0)
#endif

#include "elas/delaunay.hpp"
#include "elas/pipeline.hpp"
#include "elas/synth_scene.hpp"
#include "image_io.hpp"

namespace {

// Cortex-A9 (ZC706, 800 MHz) time per host time on this machine. Rahnama
// et al. (RA-L 2018) measured the ELAS triangulation at 84.4 ms on the
// ZC706's ARM against 7 ms on their desktop CPU: a factor of 84.4 / 7 = 12.1
// for exactly this kind of code (pointer-chasing integer geometry). It is
// an estimate, not a measurement of this code on the board.
constexpr double kA9Factor = 84.4 / 7.0;
constexpr const char* kA9FactorSource =
    "Rahnama et al. 2018: triangulation 84.4 ms on the ZC706 Cortex-A9 vs 7 ms on their desktop";

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// The q-quantile, nearest rank.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t k = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
  return v[std::min(v.size() - 1, k > 0 ? k - 1 : 0)];
}

// One frame's F4 output and what the host stages need with it.
struct HostInput {
  int width = 0, height = 0;
  std::vector<elas::SupportPoint> kept;
  elas::FrameBuffer frame;
};

HostInput support_points(const elas::ImageU8& l, const elas::ImageU8& r, elas::PipelineParams p) {
  p.grid_only = true;
  p.threads = 0;
  elas::PipelineInputs in;
  in.left = &l;
  in.right = &r;
  elas::PipelineResult res = elas::run_pipeline(in, p);
  return {res.width, res.height, std::move(res.kept), std::move(res.frame)};
}

const char* const kHostStages[] = {"H1 grid vectors", "H2 subsample", "H3 delaunay", "H4 planes + prior"};
constexpr int kNumHostStages = 4;

struct HostRun {
  double ms[kNumHostStages] = {};
  double total() const { return ms[0] + ms[1] + ms[2] + ms[3]; }
  std::size_t used = 0, triangles = 0;
  // The bounded H2 rule: H1 and H2 in one pass, timed as one stage (ms[0];
  // ms[1] is then the corners alone, not printed).
  bool one_pass = false;
};

const char* stage_name(const HostRun& r, int k) { return r.one_pass && k == 0 ? "H1+H2 one pass" : kHostStages[k]; }
bool stage_shown(const HostRun& r, int k) { return !(r.one_pass && k == 1); }

// The host stages' outputs, kept from run to run as a pipelined frame's
// recycled storage keeps them (no allocation or page faults per frame).
struct HostOutputs {
  elas::GridMasks grid;
  std::vector<elas::SupportPoint> used;
  std::vector<elas::Triangle> tris;
};

// H1..H4 exactly as run_host_stages calls them, one thread, each stage
// timed. callgrind: a callgrind dump after each stage (named after it), the
// counters zeroed before H1.
HostRun run_host(HostInput& h, const elas::PipelineParams& p, HostOutputs& out, bool callgrind = false) {
  HostRun run;
  // In the pipeline H4 gets a frame buffer just built by make_frame_buffer,
  // whose prior bytes are zero, and does not clear them
  // (PriorInit::kAlreadyClear); this clear stands for that and is not timed.
  h.frame.clear_prior();
  if (callgrind) ELAS_CALLGRIND_ZERO();
  double t0 = thread_cpu_ms();
  const auto lap = [&](int k) {
    const double t1 = thread_cpu_ms();
    if (callgrind) ELAS_CALLGRIND_DUMP(stage_name(run, k));
    run.ms[k] = t1 - t0;
    t0 = t1;
  };
  elas::GridMasks& grid = out.grid;
  std::vector<elas::SupportPoint>& used = out.used;
  std::vector<elas::Triangle>& tris = out.tris;
  run.one_pass = elas::support_bound_applies(h.kept.size(), p.host);
  if (run.one_pass) {  // as run_host_stages: one pass
    elas::build_grid_and_subsample(h.kept, h.width, h.height, p.dense.grid_size, p.dense.disp_num, p.synth.num_disp,
                                   p.host, grid, used);
    lap(0);
  } else {
    elas::build_grid(h.kept, h.width, h.height, p.dense.grid_size, p.dense.disp_num, p.synth.num_disp,
                     p.host.grid_diffusion, grid);
    lap(0);
    elas::subsample(h.kept, p.host, h.width, h.height, used);
  }
  if (p.host.corners) elas::add_corners(used, h.width, h.height);
  lap(1);
  elas::delaunay_triangulate(used, tris);
  lap(2);
  elas::rasterize_prior(h.frame, used, tris, p.dense.disp_num, p.host, 1, elas::PriorInit::kAlreadyClear);
  lap(3);
  run.used = used.size();
  run.triangles = tris.size();
  return run;
}

// Median per stage over `repeat` runs (the total: median of the per-run sums).
HostRun median_host(HostInput& h, const elas::PipelineParams& p, int repeat) {
  HostOutputs out;
  std::vector<double> t[kNumHostStages + 1];
  HostRun last;
  for (int i = 0; i < std::max(1, repeat); ++i) {
    last = run_host(h, p, out);
    for (int k = 0; k < kNumHostStages; ++k) t[k].push_back(last.ms[k]);
    t[kNumHostStages].push_back(last.total());
  }
  HostRun m = last;
  for (int k = 0; k < kNumHostStages; ++k) m.ms[k] = median(t[k]);
  return m;
}

// Frame period of the host stages with one core (all four in a row) and
// with two (H3 of frame n on one core while H1, H2 and H4 of frame n - 1
// run on the other: the slower of the two sides).
double one_core_ms(const HostRun& r) { return r.total(); }
double two_core_ms(const HostRun& r) { return std::max(r.ms[2], r.ms[0] + r.ms[1] + r.ms[3]); }

std::pair<int, int> parse_size(const std::string& s) {
  int w = 0, h = 0;
  char x = 0;
  std::istringstream in(s);
  if (!(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0)
    throw std::invalid_argument("--synth: expected WxH, got " + s);
  return {w, h};
}

void print_host_table(const HostRun& r, nlohmann::json& out) {
  fmt::print("{:<24} {:>10} {:>12}\n", "stage", "here ms", "A9 est. ms");
  for (int k = 0; k < kNumHostStages; ++k) {
    if (!stage_shown(r, k)) continue;
    fmt::print("{:<24} {:>10.3f} {:>12.1f}\n", stage_name(r, k), r.ms[k], r.ms[k] * kA9Factor);
    out["host_ms"][stage_name(r, k)] = r.ms[k];
  }
  fmt::print("{:<24} {:>10.3f} {:>12.1f}\n", "H1..H4", r.total(), r.total() * kA9Factor);
  const double one = one_core_ms(r) * kA9Factor, two = two_core_ms(r) * kA9Factor;
  fmt::print("points used {}, triangles {}\n", r.used, r.triangles);
  fmt::print("A9 estimate: factor {:.2f} ({})\n", kA9Factor, kA9FactorSource);
  fmt::print("A9 host frame period: one core {:.1f} ms ({:.0f} fps), two cores (H3 | H1+H2+H4) {:.1f} ms ({:.0f} fps)\n",
             one, 1e3 / one, two, 1e3 / two);
  out["host_ms"]["total"] = r.total();
  out["points_used"] = r.used;
  out["triangles"] = r.triangles;
  out["a9_factor"] = kA9Factor;
  out["a9_factor_source"] = kA9FactorSource;
  out["a9_one_core_ms"] = one;
  out["a9_two_core_ms"] = two;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"elas-bench-model: per-stage time of the reference model"};
  std::string left = "/usr/share/doc/opencv-doc/examples/data/aloeL.jpg";
  std::string right = "/usr/share/doc/opencv-doc/examples/data/aloeR.jpg";
  std::string synth, dump_used;
  unsigned seed = 3;
  double scale = 0.5;
  int disparities = 128, repeat = 0, sequence = 0;
  bool grid_only = false, as_json = false, host_only = false, callgrind = false;
  elas::PipelineParams base;
  app.add_option("--left", left)->capture_default_str();
  app.add_option("--right", right)->capture_default_str();
  app.add_option("--scale", scale)->capture_default_str();
  app.add_option("--synth", synth, "use the synthetic scene of this size (WxH) instead of --left/--right");
  app.add_option("--seed", seed, "synthetic scene seed (--synth)")->capture_default_str();
  app.add_option("--disparities", disparities)->capture_default_str();
  app.add_option("--repeat", repeat, "runs per measurement, the median is printed (default 5; --host-only 51; --sequence 5 per frame)");
  app.add_option("--subsample", base.host.subsample, "H2: K")->capture_default_str();
  app.add_option("--max-points", base.host.support_max_points, "H2 bound: at most N points, every K-th while that fits (0 = every K-th always; 12600 = the bounded-time setting)")->capture_default_str();
  app.add_flag("--grid-only", grid_only);
  app.add_flag("--host-only", host_only, "time H1..H4 alone, one thread, with the Cortex-A9 estimate");
  app.add_option("--sequence", sequence, "time H1..H4 per frame over N synthetic frames (seeds 1..N)");
  app.add_flag("--callgrind", callgrind,
               "--host-only under callgrind: one more run with a callgrind dump per stage (bench/host_callgrind.sh)");
  app.add_option("--dump-used", dump_used, "--host-only: write the H2 points ('x y d' per line) for elas-bench-delaunay");
  app.add_flag("--json", as_json);
  CLI11_PARSE(app, argc, argv);
  try {
    elas::set_disparities(base, disparities);
    nlohmann::json out;
    if (sequence > 0) {
      const auto [w, h] = parse_size(synth.empty() ? "1242x375" : synth);
      const int rep = repeat > 0 ? repeat : 5;
      std::vector<double> per_frame, stage[kNumHostStages], points;
      HostRun worst;
      for (int f = 1; f <= sequence; ++f) {
        const elas::SynthScene sc = elas::make_synth_scene(w, h, static_cast<std::uint32_t>(f));
        HostInput hi = support_points(sc.left, sc.right, base);
        const HostRun r = median_host(hi, base, rep);
        per_frame.push_back(r.total());
        for (int k = 0; k < kNumHostStages; ++k) stage[k].push_back(r.ms[k]);
        points.push_back(static_cast<double>(r.used));
        if (r.total() >= worst.total()) worst = r;
      }
      fmt::print("{} synthetic frames {}x{} (seeds 1..{}), D = {}, H1..H4 one thread, median of {} runs per frame, ms\n",
                 sequence, w, h, sequence, disparities, rep);
      fmt::print("{:<24} {:>9} {:>9} {:>9}\n", "stage", "median", "p99", "max");
      for (int k = 0; k <= kNumHostStages; ++k) {
        if (k < kNumHostStages && !stage_shown(worst, k)) continue;
        const auto& v = k < kNumHostStages ? stage[k] : per_frame;
        const char* name = k < kNumHostStages ? stage_name(worst, k) : "H1..H4 per frame";
        fmt::print("{:<24} {:>9.3f} {:>9.3f} {:>9.3f}\n", name, median(v), quantile(v, 0.99), quantile(v, 1.0));
        out["sequence"][name] = {{"median", median(v)}, {"p99", quantile(v, 0.99)}, {"max", quantile(v, 1.0)}};
      }
      fmt::print("points used: median {:.0f}, max {:.0f}\n", median(points), quantile(points, 1.0));
      const double worst_a9 = worst.total() * kA9Factor;
      fmt::print("A9 estimate of the worst frame ({:.2f} x, {}): one core {:.1f} ms ({:.0f} fps), two cores {:.1f} ms ({:.0f} fps)\n",
                 kA9Factor, kA9FactorSource, worst_a9, 1e3 / worst_a9, two_core_ms(worst) * kA9Factor,
                 1e3 / (two_core_ms(worst) * kA9Factor));
      out["a9_factor"] = kA9Factor;
      out["a9_worst_one_core_ms"] = worst_a9;
      out["a9_worst_two_core_ms"] = two_core_ms(worst) * kA9Factor;
      if (as_json) fmt::print("{}\n", out.dump(2));
      return 0;
    }

    elas::ImageU8 l, r;
    if (!synth.empty()) {
      const auto [w, h] = parse_size(synth);
      elas::SynthScene sc = elas::make_synth_scene(w, h, seed);
      l = std::move(sc.left);
      r = std::move(sc.right);
    } else {
      l = elas::rescale(elas::read_gray(left), scale);
      r = elas::rescale(elas::read_gray(right), scale);
    }
    out["width"] = l.width;
    out["height"] = l.height;
    out["disparities"] = disparities;
    if (host_only) {
      const int rep = repeat > 0 ? repeat : 51;
      HostInput hi = support_points(l, r, base);
      fmt::print("{}x{}, D = {}, {} F4 points; H1..H4 one thread, thread CPU time, median of {} runs\n", l.width,
                 l.height, disparities, hi.kept.size(), rep);
      print_host_table(median_host(hi, base, rep), out);
      if (callgrind) {  // steady state: the scratch buffers have grown in the runs above
        HostOutputs out;
        run_host(hi, base, out, true);
      }
      if (!dump_used.empty()) {
        std::ofstream f(dump_used);
        for (const auto& q : elas::subsample(hi.kept, base.host, hi.width, hi.height)) f << q.x << ' ' << q.y << ' ' << q.d << '\n';
        if (!f) throw std::runtime_error("cannot write " + dump_used);
      }
      if (as_json) fmt::print("{}\n", out.dump(2));
      return 0;
    }

    const int rep = repeat > 0 ? repeat : 5;
    elas::PipelineInputs in;
    in.left = &l;
    in.right = &r;
    if (!grid_only)
      in.triangulate = [](const std::vector<elas::SupportPoint>& pts, std::vector<elas::Triangle>& out) { elas::delaunay_triangulate(pts, out); };
    const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    fmt::print("{}x{}, D = {}, {} run(s) per column, median ms\n", l.width, l.height, disparities, rep);
    std::vector<int> thread_counts = {1};
    if (all > 1) thread_counts.push_back(all);
    std::map<int, std::vector<elas::StageTime>> medians;
    for (int t : thread_counts) {
      elas::PipelineParams p = base;
      p.threads = t;
      p.grid_only = grid_only;
      std::vector<std::vector<double>> samples;
      std::vector<std::string> names;
      for (int i = 0; i < rep; ++i) {
        const elas::PipelineResult res = elas::run_pipeline(in, p);
        if (names.empty())
          for (const auto& s : res.stages) names.push_back(s.name);
        samples.resize(names.size() + 1);
        for (std::size_t k = 0; k < names.size(); ++k) samples[k].push_back(res.stages[k].ms);
        samples[names.size()].push_back(res.total_ms());
      }
      names.push_back("total");
      for (std::size_t k = 0; k < names.size(); ++k) medians[t].push_back({names[k], median(samples[k])});
    }
    fmt::print("{:<24}", "stage");
    for (int t : thread_counts) fmt::print(" {:>10}", fmt::format("{} thr", t));
    fmt::print("\n");
    for (std::size_t k = 0; k < medians[1].size(); ++k) {
      fmt::print("{:<24}", medians[1][k].name);
      for (int t : thread_counts) {
        fmt::print(" {:>10.2f}", medians[t][k].ms);
        out["threads_" + std::to_string(t)][medians[t][k].name] = medians[t][k].ms;
      }
      fmt::print("\n");
    }
    if (as_json) fmt::print("{}\n", out.dump(2));
  } catch (const std::exception& e) {
    fmt::print(stderr, "elas-bench-model: {}\n", e.what());
    return 2;
  }
  return 0;
}
