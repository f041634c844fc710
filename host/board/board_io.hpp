// Files of the board tool, without OpenCV: grey images from PNG (libpng)
// and binary PGM (a strict reader), 16-bit disparity PNGs, text, and the
// KITTI sequence layout. Colour becomes grey exactly as the OpenCV edge of
// elas-soc converts it (cv::cvtColor BGR2GRAY's fixed-point weights, 16-bit
// samples to 8 bits by /257 with rounding), so both tools match the same
// pixels.
#pragma once

#include <string>
#include <vector>

#include "elas/files.hpp"
#include "elas/image.hpp"

namespace elas::board {

using elas::FileError;  // every error here names its file

// A PNG (grey, grey+alpha, RGB, RGBA, palette; 1..16 bits) or a binary
// PGM (P5, maxval 255 or 65535) as 8-bit grey.
ImageU8 read_gray(const std::string& path);
// A 16-bit grey PNG, written atomically (elas/files.hpp): a failed write
// leaves no file under `path`.
void write_png16(const std::string& path, const Image<std::uint16_t>& img);
// A 16-bit grey PNG as written by write_png16 or OpenCV (for the tests).
Image<std::uint16_t> read_png16(const std::string& path);

// A KITTI sequence directory: image_2/ (left) and image_3/ (right) with
// the same file names (.png or .pgm), sorted by name.
struct SequenceFrame {
  std::string name, left, right;
};
std::vector<SequenceFrame> list_kitti_sequence(const std::string& dir);

}  // namespace elas::board
