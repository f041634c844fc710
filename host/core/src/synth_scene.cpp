#include "elas/synth_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace elas {
namespace {

// Integer hash -> [0, 1): deterministic texture without global RNG state.
float lattice(std::uint32_t seed, int u, int v) {
  std::uint32_t h = seed * 0x9E3779B1u ^ static_cast<std::uint32_t>(u) * 0x85EBCA77u ^ static_cast<std::uint32_t>(v) * 0xC2B2AE3Du;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  h ^= h >> 12;
  h *= 0x297A2D39u;
  h ^= h >> 15;
  return static_cast<float>(h & 0xFFFFFF) / 16777216.f;
}

// Texture of one surface at continuous column u, row v: fine noise plus a
// coarser octave, linearly interpolated along u (rows are rectified, so v
// stays integer).
float texture(std::uint32_t seed, double u, int v) {
  const double fu = std::floor(u);
  const double t = u - fu;
  const int iu = static_cast<int>(fu);
  auto octave = [&](int step, std::uint32_t s) {
    const int a = static_cast<int>(std::floor(static_cast<double>(iu) / step));
    const double tt = (u - a * step) / step;
    const int vv = static_cast<int>(std::floor(static_cast<double>(v) / step));
    return lattice(s, a, vv) * (1 - tt) + lattice(s, a + 1, vv) * tt;
  };
  const double fine = lattice(seed, iu, v) * (1 - t) + lattice(seed, iu + 1, v) * t;
  return static_cast<float>(0.55 * fine + 0.3 * octave(4, seed + 1) + 0.15 * octave(16, seed + 2));
}

struct Layer {
  // d(x, y) = a x + b y + c over the region x0 <= x < x1, y0 <= y < y1
  double a, b, c;
  double x0, x1;
  int y0, y1;
  std::uint32_t seed;
  double disparity(double x, int y) const { return a * x + b * y + c; }
  bool covers_left(double x, int y) const { return y >= y0 && y < y1 && x >= x0 && x < x1; }
};

}  // namespace

SynthScene make_synth_scene(int width, int height, std::uint32_t seed) {
  if (width < 32 || height < 32 || width > 4095 || height > 4095)
    throw std::invalid_argument("synthetic scene size " + std::to_string(width) + "x" + std::to_string(height) +
                                " must be within 32..4095");
  const double s = width / 320.0;  // disparities scale with the width
  std::vector<Layer> layers;
  // Background: slanted plane, the farthest surface.
  layers.push_back({0.02, 0.01, 6 * s, -1e9, 1e9, 0, height, seed * 7 + 11});
  // A slanted strip (ground-like ramp across the lower part).
  layers.push_back({0.0, 0.08, 4 * s, -1e9, 1e9, height * 3 / 4, height, seed * 7 + 13});
  // Fronto-parallel boxes, nearer than the background.
  const double d1 = std::round(18 * s), d2 = std::round(28 * s);
  layers.push_back({0, 0, d1, width * 0.15, width * 0.45, height / 5, height * 3 / 5, seed * 7 + 17});
  layers.push_back({0, 0, d2, width * 0.55, width * 0.8, height / 3, height * 4 / 5, seed * 7 + 19});

  SynthScene sc;
  sc.left = ImageU8(width, height);
  sc.right = ImageU8(width, height);
  sc.gt = Image<float>(width, height, 0.f);
  sc.gt_right = Image<float>(width, height, 0.f);
  double dmax = 0;
  auto shade = [](float t) { return static_cast<std::uint8_t>(std::clamp(20.0 + 215.0 * t, 0.0, 255.0)); };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // Left view: the front-most layer (largest disparity) covering (x, y).
      int best = -1;
      double bd = -1;
      for (int i = 0; i < static_cast<int>(layers.size()); ++i) {
        const double d = layers[i].disparity(x, y);
        if (layers[i].covers_left(x, y) && d > bd) {
          bd = d;
          best = i;
        }
      }
      sc.gt.at(x, y) = static_cast<float>(bd);
      sc.left.at(x, y) = shade(texture(layers[best].seed, x, y));
      dmax = std::max(dmax, bd);
      // Right view: pixel xr sees the layer point at left column x with
      // x - d(x) = xr; the front-most such point wins.
      int rbest = -1;
      double rd = -1, rx = 0;
      for (int i = 0; i < static_cast<int>(layers.size()); ++i) {
        const Layer& L = layers[i];
        const double lx = (x + L.b * y + L.c) / (1 - L.a);  // solves lx - (a lx + b y + c) = x
        const double d = L.disparity(lx, y);
        if (L.covers_left(lx, y) && d > rd) {
          rd = d;
          rbest = i;
          rx = lx;
        }
      }
      sc.gt_right.at(x, y) = static_cast<float>(rd);
      sc.right.at(x, y) = shade(texture(layers[rbest].seed, rx, y));
    }
  }
  sc.max_disparity = static_cast<int>(std::ceil(dmax));
  return sc;
}

}  // namespace elas
