// elas-board: the pipeline on the ZC706 (UIO + u-dma-buf), without OpenCV,
// for PetaLinux. One stereo pair, or a KITTI sequence directory
// (image_2/, image_3/) with a progress line and a per-frame CSV of times.
// Backends: uio (the board), ref (the reference model on the ARM) and,
// where the build has the verilated cores, sim. The pipeline options are
// elas-soc match's (host/cli/pipeline_options.hpp). docs/board.md.
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "board_io.hpp"
#include "elas/delaunay.hpp"
#include "elas/driver/elas_driver.hpp"
#include "elas/driver/frame_pipeline.hpp"
#include "elas/driver/frame_rate_model.hpp"
#include "elas/driver/uio_platform.hpp"
#include "elas/pipeline.hpp"
#include "pipeline_options.hpp"
#ifdef ELAS_HAVE_SIM
#include "sim_platform.hpp"
#endif

namespace fs = std::filesystem;
using nlohmann::json;
namespace drv = elas::driver;

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitHardware = 3;

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct BoardOptions {
  std::string left, right, out, report, csv, uio_config;
#ifdef ELAS_HAVE_SIM
  std::string backend = "sim";
#else
  std::string backend = "uio";
#endif
  int disparities = 128;
  elas::cli::PipelineOptionValues pipeline;
  int pairs = 1, host_threads = 2, limit = 0;
  bool no_pipeline = false, quiet = false, probe = false;
  double timeout_ms = 500;
  double a9_factor = -1;  // default: 1 on the board (measured there), the A9 factor elsewhere
  double sim_wait_states = 0;
};

std::string fmt_ms(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3f", v);
  return s;
}

// The frames to run: one pair, or a sequence.
struct Job {
  bool sequence = false;
  std::vector<elas::board::SequenceFrame> frames;
};

Job plan(const BoardOptions& o) {
  Job j;
  std::error_code ec;
  if (fs::is_directory(o.left, ec)) {
    if (!o.right.empty()) throw UsageError(o.left + " is a sequence directory: give no RIGHT image");
    j.sequence = true;
    j.frames = elas::board::list_kitti_sequence(o.left);
    if (o.limit > 0 && j.frames.size() > static_cast<std::size_t>(o.limit)) j.frames.resize(static_cast<std::size_t>(o.limit));
  } else {
    if (o.right.empty()) throw UsageError("RIGHT image missing (or LEFT is not a sequence directory: " + o.left + ")");
    j.frames.push_back({fs::path(o.left).stem().string(), o.left, o.right});
  }
  return j;
}

std::string output_of(const BoardOptions& o, const Job& j, const elas::board::SequenceFrame& f) {
  return j.sequence ? (fs::path(o.out) / (f.name + ".png")).string() : o.out;
}

drv::StereoFrame load(const elas::board::SequenceFrame& f) {
  drv::StereoFrame s;
  s.name = f.name;
  s.left = elas::board::read_gray(f.left);
  s.right = elas::board::read_gray(f.right);
  if (s.left.width != s.right.width || s.left.height != s.right.height)
    throw UsageError(f.left + " is " + std::to_string(s.left.width) + "x" + std::to_string(s.left.height) + " but " +
                     f.right + " is " + std::to_string(s.right.width) + "x" + std::to_string(s.right.height));
  return s;
}

// One finished frame, as the CSV and the report show it.
struct FrameRow {
  std::size_t index = 0;
  std::string name;
  int width = 0, height = 0;
  std::size_t points = 0;
  long long valid = 0;
  std::optional<drv::FrameFigures> hw;
  double host_ms = 0;  // ref: the whole model
  drv::FrameTimeline timeline;
};

const char* kCsvHeader =
    "frame,name,width,height,support_points,dense_valid,support_cycles,dense_cycles,support_ms,dense_ms,prep_ms,"
    "host_ms,pair,host_thread,support_start_ms,support_end_ms,host_start_ms,host_end_ms,dense_start_ms,dense_end_ms,host_faults\n";

std::string csv_row(const FrameRow& r) {
  std::ostringstream s;
  const auto& t = r.timeline;
  s << r.index << ',' << r.name << ',' << r.width << ',' << r.height << ',' << r.points << ',' << r.valid << ',';
  if (r.hw)
    s << r.hw->stats.support.cycles << ',' << r.hw->stats.dense.cycles << ',' << fmt_ms(r.hw->stats.support.ms) << ','
      << fmt_ms(r.hw->stats.dense.ms) << ',' << fmt_ms(r.hw->prep_ms) << ',' << fmt_ms(r.hw->host_ms);
  else
    s << ",,,,," << fmt_ms(r.host_ms);
  s << ',' << t.pair << ',' << t.host_thread << ',' << fmt_ms(t.support_start) << ',' << fmt_ms(t.support_end) << ','
    << fmt_ms(t.host_start) << ',' << fmt_ms(t.host_end) << ',' << fmt_ms(t.dense_start) << ',' << fmt_ms(t.dense_end)
    << ',';
  if (t.host_faults >= 0) s << t.host_faults;
  s << '\n';
  return s.str();
}

json row_json(const FrameRow& r) {
  json j = {{"frame", r.index}, {"name", r.name}, {"support_points", r.points}, {"dense_valid", r.valid}};
  if (r.hw) {
    j["support_cycles"] = r.hw->stats.support.cycles;
    j["dense_cycles"] = r.hw->stats.dense.cycles;
    j["support_ms"] = r.hw->stats.support.ms;
    j["dense_ms"] = r.hw->stats.dense.ms;
    j["prep_ms"] = r.hw->prep_ms;
    j["host_ms"] = r.hw->host_ms;
    j["dma_bytes"] = r.hw->stats.dma_bytes();
    if (r.timeline.host_faults >= 0) j["host_faults"] = r.timeline.host_faults;
  } else {
    j["host_ms"] = r.host_ms;
  }
  return j;
}

json zc706_json(const drv::Zc706Model& m) {
  json s = json::array();
  for (const auto& x : m.schedules) s.push_back({{"schedule", x.name}, {"period_ms", x.period_ms}, {"fps", x.fps()}});
  return {{"clock_mhz", m.assumptions.clock_hz / 1e6}, {"a9_factor", m.assumptions.a9_factor},
          {"support_ms", m.support_ms},                {"dense_ms", m.dense_ms},
          {"host_ms_measured", m.host_ms_here},        {"host_ms_a9", m.host_ms_a9},
          {"schedules", s}};
}

class Progress {
 public:
  Progress(bool on, std::size_t total) : on_(on), total_(total), t0_(std::chrono::steady_clock::now()) {}
  void frame(std::size_t done, const std::string& name) {
    if (!on_) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    std::fprintf(stderr, "\relas-board: frame %zu/%zu (%s)  %.2f fps   ", done, total_, name.c_str(),
                 s > 0 ? static_cast<double>(done) / s : 0.0);
    std::fflush(stderr);
  }
  ~Progress() {
    if (on_) std::fputc('\n', stderr);
  }

 private:
  bool on_;
  std::size_t total_;
  std::chrono::steady_clock::time_point t0_;
};

FrameRow row_of(std::size_t index, const std::string& name, const elas::PipelineResult& r) {
  FrameRow row;
  row.index = index;
  row.name = name;
  row.width = r.width;
  row.height = r.height;
  row.points = r.kept.size();
  for (auto v : r.dense.disp) row.valid += v != elas::kDispInvalid;
  return row;
}

std::unique_ptr<drv::Platform> make_platform(const BoardOptions& o) {
  if (o.backend == "uio") {
    drv::UioConfig c;
    if (!o.uio_config.empty()) {
      try {
        c = drv::UioConfig::load(o.uio_config);
      } catch (const drv::PlatformError& e) {
        throw UsageError(e.what());  // the file is bad input, not the hardware
      }
    }
    return std::make_unique<drv::UioPlatform>(c);
  }
#ifdef ELAS_HAVE_SIM
  elas::soc::SimConfig c;
  c.pairs = o.pairs;
  c.wait_prob = o.sim_wait_states;
  return std::make_unique<elas::soc::SimPlatform>(c);
#else
  throw UsageError("--backend " + o.backend + ": not in this build");
#endif
}

int run(const BoardOptions& o, const elas::PipelineParams& base) {
  const elas::PipelineParams p = elas::cli::params_for(o.pipeline, base, o.disparities);
  const Job job = plan(o);
  if (job.sequence) elas::make_dirs(o.out);
  else if (!fs::path(o.out).parent_path().empty()) elas::make_dirs(fs::path(o.out).parent_path().string());

  elas::PipelineInputs tmpl;
  tmpl.triangulate = [](const std::vector<elas::SupportPoint>& pts, std::vector<elas::Triangle>& out) { elas::delaunay_triangulate(pts, out); };
  std::vector<FrameRow> rows;
  std::string csv = kCsvHeader;
  Progress progress(job.sequence && !o.quiet, job.frames.size());
  std::size_t next = 0;
  double wall_ms = 0;
  json hardware;
  std::vector<drv::FrameFigures> figures;

  auto finish = [&](std::size_t index, const elas::PipelineResult& r, FrameRow row) {
    elas::board::write_png16(output_of(o, job, job.frames[index]), elas::kitti_from_disp16(r.dense.disp, r.width, r.height));
    csv += csv_row(row);
    if (row.hw) figures.push_back(*row.hw);
    rows.push_back(std::move(row));
    progress.frame(rows.size(), job.frames[index].name);
  };

  std::printf("elas-board: %zu frame(s), backend %s", job.frames.size(), o.backend.c_str());
  if (o.backend != "ref")
    std::printf(", %d pair(s), %s", o.pairs,
                o.no_pipeline ? "unpipelined" : (std::to_string(o.host_threads) + " host thread(s), pipelined").c_str());
  std::printf("\n");
  std::fflush(stdout);

  const auto t0 = std::chrono::steady_clock::now();
  std::optional<std::size_t> failed;
  // Frame after frame (ref, --no-pipeline): load, run, finish.
  auto one_by_one = [&](const std::function<void(const drv::StereoFrame&, const elas::PipelineInputs&)>& run_one) {
    for (; next < job.frames.size(); ++next) {
      failed = next;
      const drv::StereoFrame f = load(job.frames[next]);
      elas::PipelineInputs in = tmpl;
      in.left = &f.left;
      in.right = &f.right;
      run_one(f, in);
    }
    failed.reset();
  };
  try {
    if (o.backend == "ref") {
      one_by_one([&](const drv::StereoFrame& f, const elas::PipelineInputs& in) {
        const auto a = std::chrono::steady_clock::now();
        const elas::PipelineResult r = elas::run_pipeline(in, p);
        FrameRow row = row_of(next, f.name, r);
        row.host_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count();
        finish(next, r, std::move(row));
      });
    } else {
      std::unique_ptr<drv::Platform> plat = make_platform(o);
      std::vector<std::unique_ptr<drv::ElasDriver>> drivers;
      std::vector<drv::ElasDriver*> ptrs;
      for (int k = 0; k < o.pairs; ++k) {
        drv::DriverOptions d;
        d.pair = k;
        d.timeout = std::chrono::microseconds(static_cast<long long>(o.timeout_ms * 1000));
        drivers.push_back(std::make_unique<drv::ElasDriver>(*plat, d));
        drivers.back()->open();
        const elas::PipelineParams hw = drivers.back()->adopt_hardware(p);
        if (hw.synth.incon_win != p.synth.incon_win)
          throw UsageError("--incon-win " + std::to_string(p.synth.incon_win) + ": the support core is built with INCON_WIN " +
                           std::to_string(hw.synth.incon_win) + " (PARAM_A)");
        drivers.back()->configure(hw);
        ptrs.push_back(drivers.back().get());
      }
      if (o.no_pipeline) {
        one_by_one([&](const drv::StereoFrame& f, const elas::PipelineInputs& in) {
          drv::DriverResult r = drivers.front()->run_frame(in);
          FrameRow row = row_of(next, f.name, r.pipeline);
          row.hw = drv::frame_figures(r);
          finish(next, r.pipeline, std::move(row));
          drivers.front()->recycle(std::move(r));
        });
      } else {
        drv::PipelineOptions po;
        po.host_threads = o.host_threads;
        drv::FramePipeline pipe(ptrs, tmpl, po);
        try {
          pipe.run(
              [&](drv::StereoFrame& f) {
                if (next == job.frames.size()) return false;
                f = load(job.frames[next++]);
                return true;
              },
              [&](drv::PipelinedFrame&& r) {
                FrameRow row = row_of(r.index, r.name, r.result.pipeline);
                row.hw = drv::frame_figures(r.result);
                row.timeline = r.timeline;
                finish(r.index, r.result.pipeline, std::move(row));
                ptrs[static_cast<std::size_t>(r.timeline.pair)]->recycle(std::move(r.result));
              });
        } catch (...) {
          failed = pipe.failed_frame();
          throw;
        }
      }
      if (auto* uio = dynamic_cast<drv::UioPlatform*>(plat.get())) {
        json irq = json::object();
        for (auto* d : ptrs)
          for (const std::string& dev : {d->support_irq(), d->dense_irq()}) {
            const auto n = uio->irq_counters(dev);
            irq[dev] = {{"node", uio->node_of(dev)}, {"events", n.waits},        {"timeouts", n.timeouts},
                        {"missed", n.missed},         {"duplicates", n.duplicates}, {"drained", n.drained}};
          }
        hardware["interrupts"] = irq;
      }
    }
  } catch (const std::exception& e) {
    if (failed && *failed < job.frames.size() && job.sequence) {
      // Name the frame; keep the exception's kind for the exit status.
      std::fprintf(stderr, "\nelas-board: frame %zu (%s) failed\n", *failed, job.frames[*failed].name.c_str());
    }
    throw;
  }
  wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  const double nf = static_cast<double>(rows.size());
  const double fps = wall_ms > 0 ? 1000.0 * nf / wall_ms : 0;
  std::printf("%zu frame(s) in %.1f ms: %.2f fps measured (%s)\n", rows.size(), wall_ms, fps, o.backend.c_str());
  json report = {{"backend", o.backend},
                 {"frames", rows.size()},
                 {"disparities", p.dense.disp_num},
                 {"wall_ms", wall_ms},
                 {"fps_measured", fps}};
  if (o.backend != "ref") {
    report["pairs"] = o.pairs;
    report["pipelined"] = !o.no_pipeline;
    report["host_threads"] = o.no_pipeline ? 1 : o.host_threads;
    // On the board the figures are the A9's own: factor 1. Elsewhere the
    // host stages are scaled to the Cortex-A9.
    drv::Zc706Assumptions a;
    a.a9_factor = o.a9_factor > 0 ? o.a9_factor : (o.backend == "uio" ? 1.0 : a.a9_factor);
    const drv::Zc706Model m = drv::model_zc706(figures, a);
    hardware["model_zc706"] = zc706_json(m);
    std::printf("per frame: support %.3f ms, dense %.3f ms (cycles at %.0f MHz), host %.3f ms measured x %.2f = %.3f ms\n",
                m.support_ms, m.dense_ms, a.clock_hz / 1e6, m.host_ms_here, a.a9_factor, m.host_ms_a9);
    for (const auto& x : m.schedules) std::printf("  %-54s %8.2f ms  %7.1f fps\n", x.name.c_str(), x.period_ms, x.fps());
    report["hardware"] = hardware;
  }
  json per = json::array();
  for (const auto& r : rows) per.push_back(row_json(r));
  report["per_frame"] = per;
  if (job.sequence || !o.csv.empty())
    elas::write_text(o.csv.empty() ? (fs::path(o.out) / "times.csv").string() : o.csv, csv);
  if (!o.report.empty()) elas::write_text(o.report, report.dump(2) + "\n");
  std::printf("wrote %s\n", o.out.c_str());
  return 0;
}

// --probe: the devices each pair needs, the cores' identification, and
// whether the u-dma-buf holds two buffer sets at MaxWidth x MaxHeight.
int probe(const BoardOptions& o, elas::PipelineParams p) {
  std::unique_ptr<drv::Platform> plat = make_platform(o);
  auto* uio = dynamic_cast<drv::UioPlatform*>(plat.get());
  if (uio) {
    std::printf("UIO devices:");
    for (const auto& n : uio->nodes()) std::printf(" %s=%s", n.node.c_str(), n.name.c_str());
    std::printf("\n");
  }
  for (int k = 0; k < o.pairs; ++k) {
    drv::DriverOptions d;
    d.pair = k;
    const drv::PairDevices dev = drv::PairDevices::of(k);
    if (uio)
      for (const std::string& n : {dev.support, dev.dense, dev.dma_support, dev.dma_dense, dev.dma_grid})
        std::printf("  %-18s %s\n", n.c_str(), uio->node_of(n).c_str());
    drv::ElasDriver drv(*plat, d);
    drv.open();
    for (const drv::CoreInfo* c : {&drv.support_info(), &drv.dense_info()})
      std::printf("  %-18s ID 0x%08X VERSION 0x%08X MAX_WIDTH %u MAX_HEIGHT %u NUM_DISP %u WINDOW %u\n",
                  c->device.c_str(), c->id, c->version, c->max_width, c->max_height, c->num_disp, c->window);
    drv.configure(drv.adopt_hardware(p));
    const elas::PipelineParams& hw = drv.params();
    drv.reserve(hw.synth.max_width, hw.synth.max_height, 2);
    std::printf("  %-18s two buffer sets for %dx%d fit\n", dev.buffer_pool.c_str(), hw.synth.max_width,
                hw.synth.max_height);
  }
  std::printf("probe: ok\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"elas-board: ELAS stereo matching on the ZC706 (UIO + u-dma-buf), docs/board.md"};
  app.set_version_flag("--version", "elas-board 0.1.0");
  BoardOptions o;
  elas::PipelineParams p;
  app.add_option("LEFT", o.left, "left image (PNG or binary PGM), or a KITTI sequence directory (image_2/, image_3/)");
  app.add_option("RIGHT", o.right, "right image (not with a sequence directory)");
  app.add_option("-o,--output", o.out, "disparity PNG (KITTI 16-bit: 256 d, 0 = invalid); a directory for a sequence");
  app.add_flag("--probe", o.probe, "check the board: devices, the cores' ID registers, the u-dma-buf sizes; no frame");
  app.add_option("--report", o.report, "write per-frame figures, the measured and modeled frame rates as JSON");
  app.add_option("--csv", o.csv, "per-frame CSV of times (a sequence writes OUT/times.csv by default)");
#ifdef ELAS_HAVE_SIM
  app.add_option("--backend", o.backend, "uio = the board; sim = the simulated SoC; ref = the reference model")
      ->check(CLI::IsMember({"uio", "sim", "ref"}))
      ->capture_default_str();
  app.add_option("--sim-wait-states", o.sim_wait_states, "sim: probability of a memory wait state per DMA cycle")
      ->check(CLI::Range(0.0, 0.95));
#else
  app.add_option("--backend", o.backend, "uio = the board; ref = the reference model on the ARM")
      ->check(CLI::IsMember({"uio", "ref"}))
      ->capture_default_str();
#endif
  app.add_option("--uio-config", o.uio_config, "device and u-dma-buf names of another board (docs/board.md)");
  app.add_option("--pairs", o.pairs, "accelerator pairs (1, or 2 on the dual build)")->check(CLI::Range(1, 2))->capture_default_str();
  app.add_option("--host-threads", o.host_threads, "threads for the host stages of consecutive frames (1..2)")
      ->check(CLI::Range(1, 2))
      ->capture_default_str();
  app.add_flag("--no-pipeline", o.no_pipeline, "one frame at a time on pair 0 (support, host, dense)");
  app.add_option("--timeout-ms", o.timeout_ms, "longest wait for a pass's completion interrupt")->capture_default_str();
  app.add_option("--a9-factor", o.a9_factor, "Cortex-A9 time per measured host time in the modeled rates (default 1 on uio)");
  app.add_option("--limit", o.limit, "sequence: at most this many frames (0 = all)")->capture_default_str();
  app.add_flag("--quiet", o.quiet, "no progress line");
  app.add_option("--threads", p.threads, "ref: worker threads of the model (0 = all cores)")->capture_default_str();
  elas::cli::add_disparities_option(app, o.disparities);
  elas::cli::add_pipeline_options(app, p, o.pipeline);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    const int rc = app.exit(err);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (o.probe) return probe(o, p);
    if (o.left.empty() || o.out.empty()) throw UsageError("LEFT and -o,--output are required (or --probe)");
    return run(o, p);
  } catch (const drv::PlatformError& e) {
    std::fprintf(stderr, "elas-board: hardware: %s\n", e.what());
    return kExitHardware;
  } catch (const std::exception& e) {
    const bool param = dynamic_cast<const elas::ParamError*>(&e) != nullptr;
    const bool bad = param || dynamic_cast<const elas::FileError*>(&e) ||
                     dynamic_cast<const std::invalid_argument*>(&e);
    std::fprintf(stderr, "elas-board: %s%s\n", param ? "invalid parameter: " : bad ? "" : "internal error: ", e.what());
    return bad ? kExitBadInput : 1;
  }
}
