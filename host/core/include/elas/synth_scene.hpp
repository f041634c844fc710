// A synthetic rectified stereo pair with exact ground truth: a slanted
// textured background, fronto-parallel boxes in front of it and a slanted
// strip, so the pair has slanted planes, depth edges and occlusions.
// Used by tests and as the demo fallback when opencv-doc is missing.
#pragma once

#include <cstdint>

#include "elas/image.hpp"

namespace elas {

struct SynthScene {
  ImageU8 left, right;
  Image<float> gt;        // left-view disparity, exact, > 0 everywhere
  Image<float> gt_right;  // right-view disparity
  int max_disparity = 0;  // ceil of the largest disparity in the scene
};

SynthScene make_synth_scene(int width, int height, std::uint32_t seed);

}  // namespace elas
