// F5 — dense matching with plane prior and grid mask, and the one-pass
// left-right check (SPEC §9), sub-pixel refinement and the median stage
// (docs/spec-decisions.md). Output words: DISP16 (0xFFFF invalid, 16 d + f).
#pragma once

#include <cstdint>
#include <vector>

#include "elas/census.hpp"
#include "elas/frame.hpp"
#include "elas/grid.hpp"
#include "elas/params.hpp"

namespace elas {

constexpr std::uint16_t kDispInvalid = 0xFFFF;
inline std::uint16_t disp16(int d) { return d < 0 ? kDispInvalid : static_cast<std::uint16_t>(d * 16); }
// DISP16 words -> KITTI PNG values (256 d, 0 invalid): what every tool writes.
inline Image<std::uint16_t> kitti_from_disp16(const std::vector<std::uint16_t>& disp, int w, int h) {
  Image<std::uint16_t> img(w, h, 0);
  for (std::size_t i = 0; i < disp.size(); ++i)
    if (disp[i] != kDispInvalid) img.px[i] = static_cast<std::uint16_t>(disp[i] * 16);  // 16 d + f -> 256 d
  return img;
}
// The integer disparity of a valid DISP16 word 16 d + f (f = -8..7).
inline int disp16_integer(std::uint16_t v) { return (v + 8) >> 4; }

struct DenseResult {
  SparseMap left_raw;                // dL before the LR check
  std::vector<std::uint16_t> disp;   // m_axis_disp: W*H DISP16 words
};

// cl/cr: census of L and R with the dense window; prior and mask per SPEC §9.
DenseResult dense_match(const CensusImage& cl, const CensusImage& cr, const FrameBuffer& fb, const GridMasks& grid,
                        const DenseParams& p, int threads = 1);
// Convenience: census from the frame buffer's L and R bytes.
DenseResult run_dense(const FrameBuffer& fb, const GridMasks& grid, const DenseParams& p, int threads = 1);

// Sub-pixel refinement (SUBPIXEL_EN, docs/spec-decisions.md): the offset in
// sixteenths, -8..7, of the parabola through the energies at d - 1, d, d + 1
// of the winning d; 0 when a neighbour is no candidate (kNoCost).
constexpr int kNoCost = -1;
int subpixel_offset(int e_minus, int e, int e_plus);

// The MEDIAN stage: 3 x 3 median (k = 3) of a DISP16 frame, invalid pixels
// and pixels outside the frame counted as the lowest value.
std::vector<std::uint16_t> median_filter(const std::vector<std::uint16_t>& disp, int w, int h, int k);

}  // namespace elas
