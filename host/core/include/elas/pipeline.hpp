// The whole ELAS pipeline on the CPU: the golden model that the accelerators
// are compared to, and the `ref` backend of elas-soc.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "elas/dense.hpp"
#include "elas/grid.hpp"
#include "elas/params.hpp"
#include "elas/prior.hpp"
#include "elas/support.hpp"

namespace elas {

// H3: points -> triangles (indices into the points), written into the
// second argument (replaced; its capacity reused, so that a recycled
// result allocates nothing). Empty when there is no triangulation (fewer
// than 3 points, all collinear).
using Triangulator = std::function<void(const std::vector<SupportPoint>&, std::vector<Triangle>&)>;

struct StageTime {
  std::string name;
  double ms = 0;
};

struct PipelineResult {
  int width = 0, height = 0;
  SupportResult support;                // F2, F3 maps
  std::vector<std::uint32_t> records;   // F4 stream, trailer included
  std::vector<SupportPoint> kept;       // F4 points
  std::vector<SupportPoint> used;       // H2: subsampled (+ corners)
  std::vector<Triangle> triangles;      // H3
  PriorStats prior_stats;               // H4
  GridMasks grid;                       // H1
  FrameBuffer frame;                    // with the prior bytes filled
  DenseResult dense;                    // F5
  std::vector<StageTime> stages;        // wall-clock per stage
  double total_ms() const;
};

struct PipelineInputs {
  const ImageU8* left = nullptr;
  const ImageU8* right = nullptr;
  // If set, used instead of H2..H4 (a prior read from a file).
  const SparseMap* prior_override = nullptr;
  // H3; empty function = no triangles (grid-only matching).
  Triangulator triangulate;
};

PipelineResult run_pipeline(const PipelineInputs& in, const PipelineParams& p);

// H1..H4, the host's share of a frame, from r.kept (F4 points) of an
// r.width x r.height frame: fills r.grid, r.used, r.triangles and
// r.prior_stats, writes the prior bytes of r.frame and appends the stage
// times to r.stages. The reference model and the driver both call it, so
// the accelerated pipeline runs exactly the model's host code.
// kAlreadyClear: r.frame is as make_frame_buffer left it (both callers:
// the frame buffer of this frame, built just before), so H4 does not clear
// its prior bytes again.
void run_host_stages(PipelineResult& r, const PipelineInputs& in, const PipelineParams& p,
                     PriorInit init = PriorInit::kClearFirst);

// Number of hardware threads for threads = 0.
int resolve_threads(int threads);

}  // namespace elas
