// `elas-soc eval-set DIR`: the stereo pairs of a dataset directory, run in
// parallel (one pair per worker), with a progress bar, a per-pair table, the
// mean, and CSV/JSON files. Layouts (docs/spec-decisions.md, "Dataset
// evaluation"): a manifest file, KITTI (image_2/image_3/disp_noc_0) or
// Middlebury folders (imK/imJ/dispK).
#pragma once

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "evaluate.hpp"

namespace elas {

struct EvalPair {
  std::string name;
  std::string left, right, gt;  // paths
  double gt_scale = 0;          // GT value per pixel of disparity (0: format default)
  int disparities = 0;          // D; 0 = from the ground truth (gt_disparities)
};

// The pairs of `dir`: from `manifest` if given, else from dir/pairs.txt if
// it exists, else from the KITTI or the Middlebury layout (the Middlebury
// layout needs gt_scale > 0: its folders do not say how the GT is scaled).
// Manifest lines: `NAME LEFT RIGHT GT GT_SCALE D` (D may be `auto`), paths
// relative to dir; '#' starts a comment. Throws FileError naming the file
// and the reason.
std::vector<EvalPair> discover_pairs(const std::string& dir, const std::string& manifest, double gt_scale);

// D for a ground truth whose largest disparity is max_gt: the next multiple
// of 16 above it (Middlebury's ndisp practice), 16..256.
int gt_disparities(double max_gt);

struct PairOutcome {
  int width = 0, height = 0, disparities = 0;
  EvalResult eval;
  double ms = 0;      // pipeline wall-clock time
  std::string error;  // non-empty: the pair failed (message)
};

// Runs fn on every pair with `threads` workers (each pair on one worker);
// `progress` gets a bar (a TTY: redrawn in place) or one line per pair.
std::vector<PairOutcome> run_pairs(const std::vector<EvalPair>& pairs, int threads,
                                   const std::function<PairOutcome(const EvalPair&)>& fn, std::ostream& progress,
                                   bool tty);

// The mean over the pairs without error of each figure.
struct EvalMean {
  int pairs = 0;
  double interpolated = 0, estimated = 0, density = 0, mae = 0, bad1 = 0, bad2 = 0, ms = 0;
};
EvalMean mean_of(const std::vector<PairOutcome>& outcomes);

std::string table_text(const std::vector<EvalPair>& pairs, const std::vector<PairOutcome>& outcomes);
std::string csv_text(const std::vector<EvalPair>& pairs, const std::vector<PairOutcome>& outcomes);

}  // namespace elas
