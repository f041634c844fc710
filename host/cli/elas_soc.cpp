// elas-soc: ELAS stereo matching on the bit-exact reference model of the
// Zynq pipeline or on the simulated SoC (the driver, AXI DMA models and the
// verilated cores), host post-processing, evaluation of one map or of a
// whole dataset, and synthetic test scenes.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <unistd.h>
#include <filesystem>
#include <fmt/core.h>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>

#include "elas/delaunay.hpp"
#include "elas/driver/elas_driver.hpp"
#include "elas/driver/frame_rate_model.hpp"
#include "elas/pipeline.hpp"
#include "elas/synth_scene.hpp"
#include "eval_set.hpp"
#include "evaluate.hpp"
#include "image_io.hpp"
#include "pipeline_options.hpp"
#include "postprocess.hpp"
#ifdef ELAS_HAVE_SIM
#include "sim_platform.hpp"
#endif

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr int kExitBadInput = 2;
constexpr int kExitHardware = 3;

// Bad input from the user: printed as "elas-soc: <message>", exit status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Options of the pipeline shared by `match` and `eval-set`: those
// elas-board takes too (pipeline_options.hpp), and the OpenCV edge's.
struct PipelineOptions {
  elas::cli::PipelineOptionValues regs;
  double scale = 1.0;
  std::string speckle;   // "SIZE,DIFF"
  std::string gap_fill;  // "N" or "full"
  elas::EvalOptions eval;
};

struct MatchOptions {
  std::string left, right, out;
  std::string backend = "ref";
  int disparities = 128;
  std::string color, gt, report, prior, dump;
  double gt_scale = 0;
  PipelineOptions pipe;
  // --backend sim
  bool model_zc706 = false;
  double sim_wait_states = 0;
  double a9_factor = elas::driver::Zc706Assumptions{}.a9_factor;
};

// What the backends return beyond the PipelineResult.
struct BackendRun {
  elas::PipelineResult result;
  std::optional<elas::driver::FrameStats> hw;  // sim: counters of the passes
  json sim;                                    // sim: DMA channels, simulation figures
  bool internal_maps = true;                   // F2/F3 maps and dL before LR available
};

// Host stages after the hardware (H5), in this order: speckle removal, gap
// interpolation.
struct HostPost {
  int speckle_size = 0;  // 0 = off
  double speckle_diff = 0;
  int gap = 0;           // 0 = off
  bool fill_all = false;
};

json eval_json(const elas::EvalResult& e) {
  return {{"density_pct", e.density_pct()},
          {"error_estimated_pct", e.error_estimated_pct()},
          {"error_interpolated_pct", e.error_interpolated_pct()},
          {"mae", e.mae()},
          {"bad1_pct", e.bad1_pct()},
          {"bad2_pct", e.bad2_pct()},
          {"gt_pixels", e.gt_pixels},
          {"estimates", e.estimates}};
}

void print_eval(const elas::EvalResult& e) {
  fmt::print("density {:.2f} %  error (estimated) {:.2f} %  error (interpolated) {:.2f} %  MAE {:.3f} px  "
             "bad-1 {:.2f} %  bad-2 {:.2f} %\n",
             e.density_pct(), e.error_estimated_pct(), e.error_interpolated_pct(), e.mae(), e.bad1_pct(), e.bad2_pct());
}

std::string grid_text(const elas::GridMasks& g) {
  std::string s;
  for (int gy = 0; gy < g.rows(); ++gy)
    for (int gx = 0; gx < g.cols(); ++gx) {
      s += fmt::format("{} {}", gx, gy);
      const std::uint64_t* c = g.cell(gx, gy);
      for (int w = 0; w < g.words_per_cell(); ++w) s += fmt::format(" {:016x}", c[w]);
      s += '\n';
    }
  return s;
}

std::string records_text(const std::vector<elas::SupportPoint>& pts) {
  std::string s;
  s.reserve(pts.size() * 12);
  for (const auto& p : pts) s += fmt::format("{} {} {}\n", p.x, p.y, p.d);
  return s;
}

elas::Image<float> load_gt(const std::string& path, double gt_scale, double scale, int w, int h) {
  elas::Image<float> gt = elas::read_ground_truth(path, gt_scale);
  if (scale != 1.0) {
    const int sw = std::max(1, static_cast<int>(std::lround(gt.width * scale)));
    const int sh = std::max(1, static_cast<int>(std::lround(gt.height * scale)));
    gt = elas::rescale_ground_truth(gt, sw, sh, scale);
  }
  if (gt.width != w || gt.height != h)
    throw UsageError(fmt::format("{}: ground truth is {}x{} (after --scale), images are {}x{}", path, gt.width,
                                 gt.height, w, h));
  return gt;
}

json hardware_json(const elas::driver::FrameStats& hw, const json& sim) {
  auto pass = [](const elas::driver::PassStats& s) {
    return json{{"core", s.core},
                {"cycles", s.cycles},
                {"in_stalls", s.in_stalls},
                {"out_stalls", s.out_stalls},
                {"frames", s.frames},
                {"points", s.points},
                {"fpga_ms_200mhz", s.cycles / 200e3},
                {"platform_ms", s.ms}};
  };
  json j = {{"support", pass(hw.support)}, {"dense", pass(hw.dense)}, {"dma_bytes", hw.dma_bytes()}};
  if (!sim.is_null()) j["sim"] = sim;
  return j;
}

void print_hardware(const elas::driver::FrameStats& hw, const json& sim) {
  fmt::print("{:<14} {:>10} {:>10} {:>10} {:>9} {:>12}\n", "core", "cycles", "in stalls", "out stalls", "points",
             "ms @200 MHz");
  for (const auto* s : {&hw.support, &hw.dense})
    fmt::print("{:<14} {:>10} {:>10} {:>10} {:>9} {:>12.3f}\n", s->core, s->cycles, s->in_stalls, s->out_stalls,
               s->points, s->cycles / 200e3);
  if (sim.contains("dma")) {
    fmt::print("{:<26} {:>10} {:>12}\n", "DMA channel", "bytes", "busy cycles");
    for (const auto& c : sim["dma"])
      fmt::print("{:<26} {:>10} {:>12}\n", c["channel"].get<std::string>(), c["bytes"].get<std::uint64_t>(),
                 c["busy_cycles"].get<std::uint64_t>());
  }
  if (sim.contains("wall_s"))
    fmt::print("simulation: {} cycles in {:.2f} s ({:.0f} cycles/s; {:.2f} s CPU with the host stages)\n",
               sim["cycles"].get<std::uint64_t>(), sim["wall_s"].get<double>(), sim["cycles_per_s"].get<double>(),
               sim.value("cpu_s", 0.0));
}

json zc706_json(const elas::driver::Zc706Model& m) {
  json s = json::array();
  for (const auto& x : m.schedules) s.push_back({{"schedule", x.name}, {"period_ms", x.period_ms}, {"fps", x.fps()}});
  return {{"clock_mhz", m.assumptions.clock_hz / 1e6},
          {"hp_port_gbps", m.assumptions.hp_bytes_per_s / 1e9},
          {"a9_factor", m.assumptions.a9_factor},
          {"support_ms", m.support_ms},
          {"dense_ms", m.dense_ms},
          {"host_ms_here", m.host_ms_here},
          {"host_ms_a9", m.host_ms_a9},
          {"schedules", s}};
}

void print_zc706(const elas::driver::Zc706Model& m) {
  fmt::print("ZC706 model: support {:.2f} ms, dense {:.2f} ms (PL {:.0f} MHz, HP port {:.1f} GB/s), host {:.2f} ms "
             "here x {:.1f} = {:.2f} ms on the Cortex-A9\n",
             m.support_ms, m.dense_ms, m.assumptions.clock_hz / 1e6, m.assumptions.hp_bytes_per_s / 1e9,
             m.host_ms_here, m.assumptions.a9_factor, m.host_ms_a9);
  for (const auto& x : m.schedules) fmt::print("  {:<54} {:>8.2f} ms  {:>7.1f} fps\n", x.name, x.period_ms, x.fps());
}

#ifdef ELAS_HAVE_SIM
// One frame through the simulated SoC with the driver the board runs.
BackendRun run_sim(const elas::PipelineInputs& in, elas::PipelineParams p, const MatchOptions& o) {
  elas::soc::SimConfig cfg;
  cfg.wait_prob = o.sim_wait_states;
  elas::soc::SimPlatform plat(cfg);
  elas::driver::ElasDriver drv(plat);
  drv.open();
  const elas::PipelineParams hw = drv.adopt_hardware(p);
  if (hw.synth.incon_win != p.synth.incon_win)
    throw UsageError(fmt::format("--incon-win {}: the simulated support core is built with INCON_WIN {} (PARAM_A)",
                                 p.synth.incon_win, hw.synth.incon_win));
  drv.configure(hw);
  // Buffers and the frame's storage set up before the frame, as the board
  // tool does at start-up: the frame's stage times are then the per-frame
  // work of a stream, not first-touch page faults.
  drv.reserve(in.left->width, in.left->height, 1);
  drv.prepare_host(in.left->width, in.left->height, 1);
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  elas::driver::DriverResult dr = drv.run_frame(in);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // CPU of every thread of the process: the simulation and the host stages
  // between the passes (a loaded machine stretches the wall time, not this)
  const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  json dma = json::array();
  for (const auto& c : plat.dma_stats())
    dma.push_back({{"channel", c.channel}, {"bytes", c.stats.bytes}, {"busy_cycles", c.stats.busy_cycles}});
  json evaluated = json::object();
  for (const auto& [name, n] : plat.evaluated_cycles()) evaluated[name] = n;
  json sim = {{"dma", dma},
              {"cycles", plat.cycles()},
              {"evaluated_cycles", evaluated},
              {"wall_s", wall},
              {"cpu_s", cpu},
              {"cycles_per_s", wall > 0 ? plat.cycles() / wall : 0.0}};
  for (const auto& v : plat.violations()) throw std::runtime_error("DMA model: " + v);
  return {std::move(dr.pipeline), dr.stats, sim, false};
}
#else
BackendRun run_sim(const elas::PipelineInputs&, elas::PipelineParams, const MatchOptions&) {
  throw UsageError("--backend sim: this build has no simulated SoC (configure with the verilated models)");
}
#endif

HostPost parse_post(const PipelineOptions& o) {
  HostPost h;
  if (!o.speckle.empty()) {
    const std::size_t comma = o.speckle.find(',');
    bool ok = comma != std::string::npos;
    try {
      std::size_t a = 0, b = 0;
      if (ok) {
        h.speckle_size = std::stoi(o.speckle.substr(0, comma), &a);
        h.speckle_diff = std::stod(o.speckle.substr(comma + 1), &b);
        ok = a == comma && b == o.speckle.size() - comma - 1 && h.speckle_size >= 1 && h.speckle_diff >= 0;
      }
    } catch (const std::exception&) {
      ok = false;
    }
    if (!ok) throw UsageError("--speckle '" + o.speckle + "': expected SIZE,DIFF (SIZE >= 1 pixels, DIFF >= 0 px)");
  }
  if (!o.gap_fill.empty()) {
    if (o.gap_fill == "full") {
      h.fill_all = true;
    } else {
      bool ok = false;
      try {
        std::size_t used = 0;
        h.gap = std::stoi(o.gap_fill, &used);
        ok = used == o.gap_fill.size() && h.gap >= 1;
      } catch (const std::exception&) {
      }
      if (!ok) throw UsageError("--gap-fill '" + o.gap_fill + "': expected a gap width >= 1 or 'full'");
    }
  }
  return h;
}

std::vector<std::uint16_t> post_process(std::vector<std::uint16_t> disp, int w, int h, const HostPost& post) {
  elas::remove_speckles(disp, w, h, post.speckle_size, post.speckle_diff);
  if (post.fill_all) elas::fill_background(disp, w, h);
  else elas::interpolate_gaps(disp, w, h, post.gap);
  return disp;
}

elas::PipelineInputs pipeline_inputs(const elas::ImageU8& left, const elas::ImageU8& right,
                                     const elas::SparseMap* prior) {
  elas::PipelineInputs in;
  in.left = &left;
  in.right = &right;
  in.prior_override = prior;
  // H3 triangulator
  in.triangulate = [](const std::vector<elas::SupportPoint>& pts, std::vector<elas::Triangle>& out) { elas::delaunay_triangulate(pts, out); };
  return in;
}

void read_pair(const std::string& lpath, const std::string& rpath, double scale, elas::ImageU8& left,
               elas::ImageU8& right) {
  left = elas::rescale(elas::read_gray(lpath), scale);
  right = elas::rescale(elas::read_gray(rpath), scale);
  if (left.width != right.width || left.height != right.height)
    throw UsageError(fmt::format("{} is {}x{} but {} is {}x{}", lpath, left.width, left.height, rpath, right.width,
                                 right.height));
}

int run_match(MatchOptions& o, const elas::PipelineParams& base) {
  if (!(o.pipe.scale > 0)) throw UsageError(fmt::format("--scale {} must be > 0", o.pipe.scale));
  const elas::PipelineParams p = elas::cli::params_for(o.pipe.regs, base, o.disparities);
  const HostPost post = parse_post(o.pipe);

  elas::ImageU8 left, right;
  read_pair(o.left, o.right, o.pipe.scale, left, right);
  elas::validate_frame(left.width, left.height, p);

  std::optional<elas::Image<float>> gt;
  if (!o.gt.empty()) gt = load_gt(o.gt, o.gt_scale, o.pipe.scale, left.width, left.height);
  std::optional<elas::SparseMap> prior;
  if (!o.prior.empty()) prior = elas::read_sparse_png(o.prior, left.width, left.height);
  const elas::PipelineInputs in = pipeline_inputs(left, right, prior ? &*prior : nullptr);

  fmt::print("elas-soc match: {}x{}, D = {}, backend {}, {} thread(s)\n", left.width, left.height,
             p.synth.num_disp, o.backend, elas::resolve_threads(p.threads));
  BackendRun run = o.backend == "sim" ? run_sim(in, p, o) : BackendRun{elas::run_pipeline(in, p), {}, {}, true};
  elas::PipelineResult& r = run.result;
  const auto t0 = std::chrono::steady_clock::now();
  // Moved, not copied: a fresh copy of the frame costs a page fault per
  // 4 KiB here (2.4 ms of 2.4 ms at 1242x375 with both stages off).
  const std::vector<std::uint16_t> disp = post_process(std::move(r.dense.disp), r.width, r.height, post);
  r.stages.push_back({"H5 host post-processing",
                      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()});

  std::optional<elas::EvalResult> ev;
  if (gt) ev = elas::evaluate(elas::disparity_of(disp, r.width, r.height), *gt, o.pipe.eval);

  // Outputs only after everything succeeded.
  auto parent_dirs = [](const std::string& f) {
    const fs::path dir = fs::path(f).parent_path();
    if (!dir.empty()) elas::make_dirs(dir.string());
  };
  const elas::Image<std::uint16_t> kitti = elas::kitti_from_disp16(disp, r.width, r.height);
  parent_dirs(o.out);
  elas::write_png16(o.out, kitti);
  if (!o.color.empty()) {
    parent_dirs(o.color);
    elas::write_color(o.color, disp, r.width, r.height, p.dense.disp_num);
  }
  if (!o.dump.empty()) {
    elas::make_dirs(o.dump);
    const fs::path d(o.dump);
    // The F2/F3 maps and dL before the LR check stay inside the
    // accelerators: a hardware backend has only the streams.
    if (run.internal_maps) {
      elas::write_png16((d / "support.png").string(), elas::png_from_sparse(r.support.support));
      elas::write_png16((d / "consistent.png").string(), elas::png_from_sparse(r.support.consistent));
      elas::write_png16((d / "dense_raw.png").string(), elas::png_from_sparse(r.dense.left_raw));
    } else {
      fmt::print("dump: support.png, consistent.png and dense_raw.png are internal to the accelerators "
                 "(backend {}); records, grid, prior and disparity written\n", o.backend);
    }
    elas::write_text((d / "records.txt").string(), records_text(r.kept));
    elas::write_text((d / "grid.txt").string(), grid_text(r.grid));
    elas::write_png16((d / "prior.png").string(), elas::png_from_sparse(elas::prior_of(r.frame)));
    elas::write_png16((d / "disparity.png").string(), kitti);
  }

  fmt::print("{:<24} {:>10}\n", "stage", "ms");
  json stages = json::object();
  for (const auto& s : r.stages) {
    fmt::print("{:<24} {:>10.2f}\n", s.name, s.ms);
    stages[s.name] = s.ms;
  }
  fmt::print("{:<24} {:>10.2f}\n", "total", r.total_ms());
  stages["total"] = r.total_ms();
  long long valid = 0;
  for (auto v : disp) valid += v != elas::kDispInvalid;
  fmt::print("support points {} (used {}), triangles {}, prior pixels {}, dense valid {} ({:.1f} %)\n",
             r.kept.size(), r.used.size(), r.triangles.size(), r.prior_stats.pixels, valid,
             100.0 * valid / (static_cast<double>(r.width) * r.height));
  if (ev) print_eval(*ev);
  json hw_json;
  if (run.hw) {
    hw_json = hardware_json(*run.hw, run.sim);
    print_hardware(*run.hw, run.sim);
    if (o.model_zc706) {
      elas::driver::Zc706Assumptions a;
      a.a9_factor = o.a9_factor;
      const auto m = elas::driver::model_zc706(*run.hw, elas::driver::host_stage_ms(r), a);
      hw_json["model_zc706"] = zc706_json(m);
      print_zc706(m);
    }
  }
  if (!o.report.empty()) {
    json j = {{"width", r.width},
              {"height", r.height},
              {"backend", o.backend},
              {"disparities", p.dense.disp_num},
              {"support_points", r.kept.size()},
              {"support_points_used", r.used.size()},
              {"triangles", r.triangles.size()},
              {"prior_pixels", r.prior_stats.pixels},
              {"dense_valid", valid},
              {"threads", elas::resolve_threads(p.threads)},
              {"stages_ms", stages}};
    if (ev) j["error"] = eval_json(*ev);
    if (run.hw) j["hardware"] = hw_json;
    parent_dirs(o.report);
    elas::write_text(o.report, j.dump(2) + "\n");
  }
  fmt::print("wrote {}\n", o.out);
  return 0;
}

struct EvalSetOptions {
  std::string dir, manifest, csv, json_out;
  double gt_scale = 0;
  std::optional<int> disparities;  // overrides every pair's D
  int threads = 0;                 // pairs in parallel; 0 = all cores
  PipelineOptions pipe;
};

int run_eval_set(EvalSetOptions& o, const elas::PipelineParams& base) {
  if (!(o.pipe.scale > 0)) throw UsageError(fmt::format("--scale {} must be > 0", o.pipe.scale));
  if (o.threads < 0) throw UsageError(fmt::format("--threads {} must be >= 0", o.threads));
  const HostPost post = parse_post(o.pipe);
  elas::cli::params_for(o.pipe.regs, base, o.disparities.value_or(base.synth.num_disp));  // options checked before any run
  std::vector<elas::EvalPair> pairs = elas::discover_pairs(o.dir, o.manifest, o.gt_scale);
  for (auto& pr : pairs) {
    if (o.gt_scale > 0) pr.gt_scale = o.gt_scale;
    if (o.disparities) pr.disparities = *o.disparities;
    for (const std::string* f : {&pr.left, &pr.right, &pr.gt})
      if (!fs::is_regular_file(*f)) throw elas::FileError(*f + ": no such file (pair " + pr.name + ")");
  }
  const int workers = elas::resolve_threads(o.threads);
  fmt::print("elas-soc eval-set: {} pair(s) in {}, {} worker(s)\n", pairs.size(), o.dir, workers);
  std::fflush(stdout);

  auto run_one = [&](const elas::EvalPair& pr) {
    elas::ImageU8 left, right;
    read_pair(pr.left, pr.right, o.pipe.scale, left, right);
    const elas::Image<float> gt = load_gt(pr.gt, pr.gt_scale, o.pipe.scale, left.width, left.height);
    float max_gt = 0;
    for (float g : gt.px) max_gt = std::max(max_gt, g);
    elas::PipelineParams p = elas::cli::params_for(o.pipe.regs, base, pr.disparities ? pr.disparities : elas::gt_disparities(max_gt));
    p.threads = 1;  // the workers run pairs in parallel
    elas::validate_frame(left.width, left.height, p);
    const auto t0 = std::chrono::steady_clock::now();
    elas::PipelineResult r = elas::run_pipeline(pipeline_inputs(left, right, nullptr), p);
    const std::vector<std::uint16_t> disp = post_process(std::move(r.dense.disp), r.width, r.height, post);
    elas::PairOutcome out;
    out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    out.width = r.width;
    out.height = r.height;
    out.disparities = p.dense.disp_num;
    out.eval = elas::evaluate(elas::disparity_of(disp, r.width, r.height), gt, o.pipe.eval);
    return out;
  };
  const std::vector<elas::PairOutcome> res = elas::run_pairs(pairs, workers, run_one, std::cerr, isatty(2) != 0);

  fmt::print("{}", elas::table_text(pairs, res));
  std::string first_error;
  for (std::size_t i = 0; i < res.size() && first_error.empty(); ++i)
    if (!res[i].error.empty()) first_error = pairs[i].name + ": " + res[i].error;
  if (!first_error.empty()) throw UsageError(first_error);  // no output file

  if (!o.csv.empty()) elas::write_text(o.csv, elas::csv_text(pairs, res));
  if (!o.json_out.empty()) {
    json jp = json::array();
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      json e = eval_json(res[i].eval);
      e["pair"] = pairs[i].name;
      e["width"] = res[i].width;
      e["height"] = res[i].height;
      e["disparities"] = res[i].disparities;
      e["time_ms"] = res[i].ms;
      jp.push_back(e);
    }
    const elas::EvalMean m = elas::mean_of(res);
    const json mean = {{"pairs", m.pairs},          {"error_interpolated_pct", m.interpolated},
                       {"error_estimated_pct", m.estimated}, {"density_pct", m.density},
                       {"mae", m.mae},              {"bad1_pct", m.bad1},
                       {"bad2_pct", m.bad2},        {"time_ms", m.ms}};
    elas::write_text(o.json_out, json{{"dir", o.dir}, {"pairs", jp}, {"mean", mean}}.dump(2) + "\n");
  }
  return 0;
}

int run_eval(const std::string& disp_path, const std::string& gt_path, double gt_scale, bool as_json,
             const elas::EvalOptions& opt) {
  const elas::Image<float> kitti = elas::read_kitti_disparity(disp_path);
  elas::Image<float> disp(kitti.width, kitti.height, -1.f);
  for (std::size_t i = 0; i < kitti.size(); ++i)
    if (kitti.px[i] > 0) disp.px[i] = kitti.px[i];
  const elas::Image<float> gt = load_gt(gt_path, gt_scale, 1.0, disp.width, disp.height);
  const elas::EvalResult e = elas::evaluate(disp, gt, opt);
  if (as_json)
    fmt::print("{}\n", eval_json(e).dump(2));
  else
    print_eval(e);
  return 0;
}

int run_synth(const std::string& dir, int w, int h, unsigned seed) {
  const elas::SynthScene sc = elas::make_synth_scene(w, h, seed);
  elas::make_dirs(dir);
  const fs::path d(dir);
  auto gt_png = [](const elas::Image<float>& g) {
    elas::Image<std::uint16_t> out(g.width, g.height, 0);
    for (std::size_t i = 0; i < g.size(); ++i)
      out.px[i] = static_cast<std::uint16_t>(std::clamp(std::lround(g.px[i] * 256.0), 0L, 65535L));
    return out;
  };
  elas::write_gray((d / "left.png").string(), sc.left);
  elas::write_gray((d / "right.png").string(), sc.right);
  elas::write_png16((d / "gt.png").string(), gt_png(sc.gt));
  elas::write_png16((d / "gt_right.png").string(), gt_png(sc.gt_right));
  fmt::print("wrote {}/left.png, right.png, gt.png, gt_right.png ({}x{}, disparities up to {}; GT is KITTI 256 d)\n",
             dir, w, h, sc.max_disparity);
  return 0;
}

}  // namespace

// Options of the pipeline, its registers and the host post-processing,
// for `match` and `eval-set` alike.
void add_pipeline_options(CLI::App* c, PipelineOptions& o, elas::PipelineParams& p) {
  elas::cli::add_pipeline_options(*c, p, o.regs);
  c->add_option("--scale", o.scale, "resample both images (and the GT) by this factor first")->capture_default_str();
  c->add_flag("--no-column-fill", [&o](std::int64_t) { o.eval.column_fill = false; },
              "evaluation: leave rows without any estimate empty (bad), as SPEC §12's figures do");
  auto* host = c->add_option_group("host post-processing", "after the hardware stages; off by default");
  host->add_option("--speckle", o.speckle,
                   "SIZE,DIFF: cv::filterSpeckles, regions of at most SIZE pixels (4-neighbours within DIFF px) become invalid");
  host->add_option("--gap-fill", o.gap_fill,
                   "N: fill row/column gaps of at most N invalid pixels (libelas style); 'full': KITTI background fill");
}

int main(int argc, char** argv) {
  CLI::App app{"elas-soc: ELAS stereo matching, the reference model of the Zynq pipeline"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "elas-soc 0.1.0");
  elas::PipelineParams p;

  // ---- match ----
  MatchOptions o;
  auto* m = app.add_subcommand("match", "compute a disparity map (KITTI 16-bit PNG: 256 d, 0 = invalid)");
  m->add_option("LEFT", o.left, "left image (any OpenCV-readable format; colour becomes grey)")->required();
  m->add_option("RIGHT", o.right, "right image")->required();
  m->add_option("-o,--output", o.out, "output disparity PNG")->required();
#ifdef ELAS_HAVE_SIM
  m->add_option("--backend", o.backend,
                "ref = the C++ reference model; sim = the simulated SoC (driver, AXI DMA models, verilated cores)")
      ->check(CLI::IsMember({"ref", "sim"}))
      ->capture_default_str();
  m->add_flag("--model-zc706", o.model_zc706, "sim: print (and report) the frame rate these figures give on a ZC706");
  m->add_option("--a9-factor", o.a9_factor, "sim: Cortex-A9 time per time here for the host stages (--model-zc706)")
      ->capture_default_str();
  m->add_option("--sim-wait-states", o.sim_wait_states, "sim: probability of a memory wait state per DMA cycle")
      ->check(CLI::Range(0.0, 0.95))
      ->capture_default_str();
#else
  m->add_option("--backend", o.backend, "ref = the C++ reference model (built without the simulated SoC)")
      ->check(CLI::IsMember({"ref"}))
      ->capture_default_str();
#endif
  elas::cli::add_disparities_option(*m, o.disparities);
  m->add_option("--color", o.color, "also write a colour-mapped disparity PNG");
  m->add_option("--gt", o.gt, "ground truth to evaluate against (KITTI 16-bit PNG, Middlebury 8-bit PNG/PGM, PFM)");
  m->add_option("--gt-scale", o.gt_scale, "GT value per pixel of disparity (default: 256 for 16-bit, 1 for 8-bit/PFM)");
  m->add_option("--report", o.report, "write stage times, counts and errors as JSON");
  m->add_option("--threads", p.threads, "worker threads (0 = all cores)")->capture_default_str();
  m->add_option("--prior", o.prior, "read the prior from a 16-bit PNG (mu + 1, 0 = NONE) instead of computing it");
  m->add_option("--dump", o.dump, "write the intermediates (support, consistent, records, grid, prior, dense_raw, disparity)");
  add_pipeline_options(m, o.pipe, p);

  // ---- eval-set ----
  EvalSetOptions es;
  auto* es_cmd = app.add_subcommand(
      "eval-set", "run and evaluate every pair of a dataset directory (manifest pairs.txt, KITTI or Middlebury layout)");
  es_cmd->add_option("DIR", es.dir, "dataset directory")->required();
  es_cmd->add_option("--manifest", es.manifest, "pair list: lines 'NAME LEFT RIGHT GT GT_SCALE D|auto', paths relative to DIR");
  es_cmd->add_option("--gt-scale", es.gt_scale, "GT value per pixel of disparity for every pair (Middlebury layout: required)");
  es_cmd->add_option("--disparities", es.disparities, "D for every pair (default: the manifest's, else from the GT)");
  es_cmd->add_option("--threads", es.threads, "pairs run in parallel, one thread each (0 = all cores)")->capture_default_str();
  es_cmd->add_option("--csv", es.csv, "write the per-pair table and the mean as CSV");
  es_cmd->add_option("--json", es.json_out, "write the per-pair results and the mean as JSON");
  add_pipeline_options(es_cmd, es.pipe, p);

  // ---- eval ----
  std::string e_disp, e_gt;
  double e_scale = 0;
  bool e_json = false;
  auto* e = app.add_subcommand("eval", "evaluate a KITTI disparity PNG against ground truth (KITTI outlier rule)");
  e->add_option("DISP", e_disp, "disparity PNG (16-bit, 256 d, 0 = invalid)")->required();
  e->add_option("GT", e_gt, "ground truth")->required();
  e->add_option("--gt-scale", e_scale, "GT value per pixel of disparity (default: 256 for 16-bit, 1 for 8-bit/PFM)");
  e->add_flag("--json", e_json, "print JSON");
  elas::EvalOptions e_opt;
  e->add_flag("--no-column-fill", [&e_opt](std::int64_t) { e_opt.column_fill = false; },
              "leave rows without any estimate empty (bad), as SPEC §12's figures do");

  // ---- synth ----
  std::string s_out;
  int s_w = 320, s_h = 240;
  unsigned s_seed = 1;
  auto* s = app.add_subcommand("synth", "write a synthetic stereo pair with exact ground truth");
  s->add_option("--out", s_out, "output directory")->required();
  s->add_option("--width", s_w, "width")->capture_default_str();
  s->add_option("--height", s_h, "height")->capture_default_str();
  s->add_option("--seed", s_seed, "texture seed")->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& err) {
    const int rc = app.exit(err);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    if (*m) return run_match(o, p);
    if (*es_cmd) return run_eval_set(es, p);
    if (*e) return run_eval(e_disp, e_gt, e_scale, e_json, e_opt);
    if (*s) return run_synth(s_out, s_w, s_h, s_seed);
  } catch (const elas::driver::PlatformError& err) {
    // The (simulated) hardware refused or failed: the message names the
    // device, pass and register.
    fmt::print(stderr, "elas-soc: hardware: {}\n", err.what());
    return kExitHardware;
  } catch (const std::exception& err) {
    // Bad input (a file, an option, a size) exits 2; anything else is ours.
    const bool param = dynamic_cast<const elas::ParamError*>(&err) != nullptr;
    const bool bad_input = param || dynamic_cast<const UsageError*>(&err) ||
                           dynamic_cast<const elas::FileError*>(&err) ||
                           dynamic_cast<const std::invalid_argument*>(&err);
    fmt::print(stderr, "elas-soc: {}{}\n", param ? "invalid parameter: " : bad_input ? "" : "internal error: ",
               err.what());
    return bad_input ? kExitBadInput : 1;
  }
  return 0;
}
