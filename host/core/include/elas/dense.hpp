// F5 — dense matching with plane prior and grid mask, and the one-pass
// left-right check (SPEC §9). Output words: DISP16 (0xFFFF invalid, 16 d).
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

struct DenseResult {
  SparseMap left_raw;                // dL before the LR check
  std::vector<std::uint16_t> disp;   // m_axis_disp: W*H DISP16 words
};

// cl/cr: census of L and R with the dense window; prior and mask per SPEC §9.
DenseResult dense_match(const CensusImage& cl, const CensusImage& cr, const FrameBuffer& fb, const GridMasks& grid,
                        const DenseParams& p, int threads = 1);
// Convenience: census from the frame buffer's L and R bytes.
DenseResult run_dense(const FrameBuffer& fb, const GridMasks& grid, const DenseParams& p, int threads = 1);

}  // namespace elas
