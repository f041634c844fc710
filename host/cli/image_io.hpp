// Image files at the OpenCV edge: grey 8-bit inputs, 16-bit PNG maps,
// ground truth in KITTI / Middlebury / PFM formats, colour maps.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "elas/files.hpp"
#include "elas/image.hpp"

namespace elas {


// Any OpenCV-readable image, colour converted to grey.
ImageU8 read_gray(const std::string& path);
// Area-resamples by `scale` (> 0); scale 1 returns the image unchanged.
ImageU8 rescale(const ImageU8& img, double scale);

// Ground truth as float disparities, NaN-free: value <= 0 means unknown.
// Formats: 16-bit PNG (KITTI, value / 256 when gt_scale is 0), 8-bit
// PNG/PGM (value / gt_scale), PFM (Middlebury 2014; inf = unknown).
// gt_scale = 0 picks the format default (KITTI 256, 8-bit 1, PFM 1).
Image<float> read_ground_truth(const std::string& path, double gt_scale);
// Nearest-neighbour resize to w x h, disparities multiplied by `scale`.
Image<float> rescale_ground_truth(const Image<float>& gt, int w, int h, double scale);

// A KITTI disparity PNG: 16-bit, 256 d, 0 = invalid.
Image<float> read_kitti_disparity(const std::string& path);

// Writes a 16-bit PNG; creates no file when it fails. The write goes to a
// temporary name first so that a failed run leaves nothing half-written.
void write_png16(const std::string& path, const Image<std::uint16_t>& img);
// Writes an 8-bit grey PNG (atomically, like write_png16).
void write_gray(const std::string& path, const ImageU8& img);
// Sparse map -> 16-bit PNG values d + 1, 0 = none.
Image<std::uint16_t> png_from_sparse(const SparseMap& m);
// 16-bit PNG (d + 1, 0 = none) -> sparse map; checks the size.
SparseMap read_sparse_png(const std::string& path, int expect_w, int expect_h);
// Colour-mapped disparity (invalid black), scaled to max_disp.
void write_color(const std::string& path, const std::vector<std::uint16_t>& disp, int w, int h, int max_disp);


}  // namespace elas
