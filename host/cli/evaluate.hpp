// Accuracy against ground truth with KITTI's outlier rule.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/image.hpp"

namespace elas {

struct EvalResult {
  long long pixels = 0;          // W * H
  long long estimates = 0;       // pixels with an estimate
  long long gt_pixels = 0;       // pixels with ground truth
  long long gt_with_estimate = 0;
  long long bad_estimated = 0;   // bad among gt_with_estimate
  long long bad_interpolated = 0;  // bad among gt_pixels after interpolation
  long long bad1_estimated = 0;  // |d - gt| > 1 among gt_with_estimate
  long long bad2_estimated = 0;  // |d - gt| > 2 among gt_with_estimate
  double abs_error_sum = 0;      // over gt_with_estimate

  double density_pct() const { return pixels ? 100.0 * estimates / pixels : 0; }
  double error_estimated_pct() const { return gt_with_estimate ? 100.0 * bad_estimated / gt_with_estimate : 0; }
  double error_interpolated_pct() const { return gt_pixels ? 100.0 * bad_interpolated / gt_pixels : 0; }
  double mae() const { return gt_with_estimate ? abs_error_sum / gt_with_estimate : 0; }
  // Middlebury-style bad-1 / bad-2 over the pixels with an estimate.
  double bad1_pct() const { return gt_with_estimate ? 100.0 * bad1_estimated / gt_with_estimate : 0; }
  double bad2_pct() const { return gt_with_estimate ? 100.0 * bad2_estimated / gt_with_estimate : 0; }
};

// KITTI devkit: bad iff |d - gt| > 3 and |d - gt| > 0.05 gt (strict).
inline bool kitti_bad(double d, double gt) {
  const double e = d > gt ? d - gt : gt - d;
  return e > 3.0 && e > 0.05 * gt;
}

struct EvalOptions {
  // Fill rows that have no estimate at all from the nearest row that has
  // one (../shared/datasets/README.md, KITTI devkit). Off: such rows stay
  // empty and their GT pixels count as bad, which is what the independent
  // model behind SPEC §12's figures did (docs/spec-decisions.md).
  bool column_fill = true;
};

// Estimates < 0 are missing. KITTI-style background interpolation: each gap
// in a row takes the smaller of its bounding values, row ends the nearest
// valid value, and pixels still empty the nearest valid value in the column.
Image<float> interpolate_background(const Image<float>& disp, const EvalOptions& opt = {});

// disp: estimate per pixel (< 0 = none); gt: ground truth (<= 0 = unknown).
// Both must be the same size (std::invalid_argument otherwise).
EvalResult evaluate(const Image<float>& disp, const Image<float>& gt, const EvalOptions& opt = {});

// DISP16 words as float disparities (-1 = none), read the way the KITTI PNG
// stores them: 0xFFFF and d = 0 (PNG value 0) are both "no estimate", so
// `match --gt` and `eval` of the written file agree.
Image<float> disparity_of(const std::vector<std::uint16_t>& disp16, int w, int h);

}  // namespace elas
