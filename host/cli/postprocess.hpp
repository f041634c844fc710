// Host post-processing of DISP16 frames after the hardware stages (SPEC §1
// H5): OpenCV speckle removal and gap interpolation. Both are options of
// `elas-soc match` / `eval-set`, off by default (docs/spec-decisions.md).
#pragma once

#include <cstdint>
#include <vector>

namespace elas {

// cv::filterSpeckles on the DISP16 values: connected regions (4-neighbours
// whose disparities differ by at most max_diff_px) of at most max_size
// pixels become invalid. max_size 0 = off.
void remove_speckles(std::vector<std::uint16_t>& disp, int w, int h, int max_size, double max_diff_px);

// Gap interpolation in the manner of libelas: every run of at most
// max_gap invalid pixels in a row that has a valid pixel on both sides
// takes the mean of the two (in sixteenths, rounded down) when they differ
// by less than 3 px, otherwise the smaller one (the background); then the
// same over the columns of the result. Row and column ends stay as they are.
void interpolate_gaps(std::vector<std::uint16_t>& disp, int w, int h, int max_gap);

// The KITTI devkit's background fill (the evaluation's interpolation,
// evaluate.hpp) applied to the map itself: every pixel gets a value.
// A frame without any estimate stays empty. d = 0 counts as an estimate here.
void fill_background(std::vector<std::uint16_t>& disp, int w, int h);

}  // namespace elas
