// What the whole-frame tests of the simulated SoC share: the reference
// run, the bit-for-bit comparison, random stereo frames.
#pragma once

#include <catch2/catch.hpp>
#include <algorithm>
#include <random>
#include <vector>

#include "elas/delaunay.hpp"
#include "elas/pipeline.hpp"

namespace elas::soc::test {

using elas::ImageU8;
using elas::PipelineParams;
using elas::PipelineResult;

inline void triangulate(const std::vector<elas::SupportPoint>& pts, std::vector<elas::Triangle>& out) {
  elas::delaunay_triangulate(pts, out);
}

inline PipelineResult run_ref(const ImageU8& l, const ImageU8& r, PipelineParams p) {
  p.threads = 1;
  elas::PipelineInputs in;
  in.left = &l;
  in.right = &r;
  in.triangulate = triangulate;
  return elas::run_pipeline(in, p);
}

// Sim against ref: the F4 stream, the points, the H1 masks, the prior the
// host wrote, the F5 stream.
inline void require_same(const PipelineResult& sim, const PipelineResult& ref) {
  REQUIRE(sim.records == ref.records);
  REQUIRE(sim.kept == ref.kept);
  REQUIRE(sim.grid == ref.grid);
  REQUIRE(sim.used == ref.used);
  REQUIRE(sim.frame.words == ref.frame.words);
  REQUIRE(sim.dense.disp.size() == ref.dense.disp.size());
  std::size_t first = 0, diff = 0;
  for (std::size_t i = 0; i < sim.dense.disp.size(); ++i)
    if (sim.dense.disp[i] != ref.dense.disp[i] && diff++ == 0) first = i;
  INFO("first differing pixel " << first % static_cast<std::size_t>(sim.width) << ","
                                << first / static_cast<std::size_t>(sim.width));
  REQUIRE(diff == 0);
}

inline ImageU8 noise_image(int w, int h, std::mt19937_64& rng, bool smooth) {
  ImageU8 img(w, h);
  std::uniform_int_distribution<int> v(0, 255);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int p = v(rng);
      if (smooth && x > 0) p = (img.at(x - 1, y) * 3 + p) / 4;
      img.at(x, y) = static_cast<std::uint8_t>(p);
    }
  return img;
}

// A right image: the left shifted by a random piecewise-constant disparity.
inline ImageU8 shifted(const ImageU8& l, std::mt19937_64& rng, int dmax) {
  ImageU8 r(l.width, l.height);
  std::uniform_int_distribution<int> dd(0, dmax), noise(-2, 2);
  std::uniform_real_distribution<double> u(0, 1);
  for (int y = 0; y < l.height; ++y) {
    int d = dd(rng);
    for (int x = 0; x < l.width; ++x) {
      if (u(rng) < 0.03) d = dd(rng);
      const int v = l.at(std::min(l.width - 1, x + d), y) + noise(rng);
      r.at(x, y) = static_cast<std::uint8_t>(std::clamp(v, 0, 255));
    }
  }
  return r;
}

}  // namespace elas::soc::test
