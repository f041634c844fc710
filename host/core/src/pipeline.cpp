#include "elas/pipeline.hpp"

#include <chrono>
#include <thread>

#include "elas/census.hpp"

namespace elas {
namespace {

class StageClock {
 public:
  explicit StageClock(std::vector<StageTime>& out) : out_(out), t0_(std::chrono::steady_clock::now()) {}
  // Forgets the time since the last lap (another clock timed it).
  void restart() { t0_ = std::chrono::steady_clock::now(); }
  void lap(const char* name) {
    const auto t1 = std::chrono::steady_clock::now();
    out_.push_back({name, std::chrono::duration<double, std::milli>(t1 - t0_).count()});
    t0_ = t1;
  }

 private:
  std::vector<StageTime>& out_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace

int resolve_threads(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

double PipelineResult::total_ms() const {
  double t = 0;
  for (const auto& s : stages) t += s.ms;
  return t;
}

PipelineResult run_pipeline(const PipelineInputs& in, const PipelineParams& p) {
  validate(p);
  if (!in.left || !in.right) throw std::invalid_argument("run_pipeline: left and right images are required");
  const int threads = resolve_threads(p.threads);
  PipelineResult r;
  r.width = in.left->width;
  r.height = in.left->height;
  StageClock clock(r.stages);

  r.frame = make_frame_buffer(*in.left, *in.right);
  validate_frame(r.width, r.height, p);
  clock.lap("frame buffer");

  // F1..F3
  const CensusImage csl = census_transform(*in.left, p.support.window, threads);
  const CensusImage csr = census_transform(*in.right, p.support.window, threads);
  clock.lap("F1 census (support)");
  r.support.support = support_match(csl, csr, p.support, threads);
  clock.lap("F2 support match");
  r.support.consistent =
      consistency_filter(r.support.support, p.synth.incon_win, p.support.incon_thresh, p.support.min_support, threads);
  r.support.kept = redundancy_filter(r.support.consistent, p.support.redun_dist, p.support.redun_thresh);
  clock.lap("F3 support filter");
  r.kept = points_of(r.support.kept);
  r.records = pack_records(r.kept);
  clock.lap("F4 records");

  run_host_stages(r, in, p, PriorInit::kAlreadyClear);  // r.frame: built above
  clock.restart();

  // F5
  const CensusImage cdl = census_transform(*in.left, p.dense.window, threads);
  const CensusImage cdr = census_transform(*in.right, p.dense.window, threads);
  clock.lap("F5 census (dense)");
  r.dense = dense_match(cdl, cdr, r.frame, r.grid, p.dense, threads);
  clock.lap("F5 dense match + LR");
  return r;
}

void run_host_stages(PipelineResult& r, const PipelineInputs& in, const PipelineParams& p, PriorInit init) {
  StageClock clock(r.stages);
  r.used.clear();
  r.triangles.clear();
  r.prior_stats = {};
  const bool triangulated = !in.prior_override && !p.grid_only && in.triangulate;
  // The bounded H2 rule shares H1's pass over the F4 points (one stage).
  const bool one_pass = triangulated && support_bound_applies(r.kept.size(), p.host);
  if (one_pass) {
    build_grid_and_subsample(r.kept, r.width, r.height, p.dense.grid_size, p.dense.disp_num, p.synth.num_disp,
                             p.host, r.grid, r.used);
    clock.lap("H1+H2 grid vectors + subsample");
  } else {
    build_grid(r.kept, r.width, r.height, p.dense.grid_size, p.dense.disp_num, p.synth.num_disp,
               p.host.grid_diffusion, r.grid);
    clock.lap("H1 grid vectors");
  }

  if (in.prior_override) {
    set_prior(r.frame, *in.prior_override);
    clock.lap("H4 prior (from file)");
  } else if (triangulated) {
    if (!one_pass) subsample(r.kept, p.host, r.width, r.height, r.used);
    if (p.host.corners) add_corners(r.used, r.width, r.height);
    if (!one_pass || p.host.corners) clock.lap(one_pass ? "H2 corners" : "H2 subsample");
    in.triangulate(r.used, r.triangles);
    clock.lap("H3 delaunay");
    r.prior_stats =
        rasterize_prior(r.frame, r.used, r.triangles, p.dense.disp_num, p.host, resolve_threads(p.threads), init);
    clock.lap("H4 planes + prior");
  } else if (init == PriorInit::kClearFirst) {
    r.frame.clear_prior();
  }
}

}  // namespace elas
