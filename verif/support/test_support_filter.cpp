// consistency_window and redundancy_check against the reference F3 stages
// (consistency_filter, redundancy_filter) on random sparse maps.
#include <catch2/catch.hpp>

#include <cstdint>
#include <random>

#include "Vsupport_filter.h"
#include "elas/support.hpp"
#include "sim.hpp"

using elas::verif::Sim;

namespace {

struct Maps {
  elas::SparseMap c, k;
};

// Streams s in raster order, from two rows above the image to well below
// it, with random enable gaps; collects the results by their coordinates.
Maps run_filter(Vsupport_filter& m, const elas::SparseMap& s, const elas::SupportParams& p, std::mt19937& rng) {
  Sim<Vsupport_filter> sim(m);
  const int w = s.width, h = s.height;
  m.w_i = static_cast<std::uint16_t>(w);
  m.h_i = static_cast<std::uint16_t>(h);
  m.incon_thresh_i = static_cast<std::uint8_t>(p.incon_thresh);
  m.min_support_i = static_cast<std::uint8_t>(p.min_support);
  m.redun_dist_i = static_cast<std::uint8_t>(p.redun_dist);
  m.redun_thresh_i = static_cast<std::uint8_t>(p.redun_thresh);
  Maps out{elas::SparseMap(w, h, -2), elas::SparseMap(w, h, -2)};
  std::bernoulli_distribution gap(0.2);
  for (int y = -2; y < h + 8; ++y) {
    for (int x = 0; x < w;) {
      const bool en = !gap(rng);
      const bool in = y >= 0 && y < h;
      m.en_i = en;
      m.x_i = static_cast<std::uint16_t>(x);
      m.y_i = static_cast<std::uint16_t>(y + 32);
      m.s_valid_i = in && s.at(x, y) != elas::kNone;
      m.s_d_i = static_cast<std::uint8_t>(in && s.at(x, y) != elas::kNone ? s.at(x, y) : rng() % 256);
      sim.step();
      if (!en) continue;
      ++x;
      const int cy = static_cast<int>(m.c_y_o) - 32, cx = m.c_x_o;
      if (cy >= 0 && cy < h) {
        REQUIRE(cx < w);
        out.c.at(cx, cy) = m.c_valid_o ? static_cast<std::int16_t>(m.c_d_o) : elas::kNone;
      }
      const int ky = static_cast<int>(m.k_y_o) - 32, kx = m.k_x_o;
      if (ky >= 0 && ky < h) {
        REQUIRE(kx < w);
        out.k.at(kx, ky) = m.k_valid_o ? static_cast<std::int16_t>(m.k_d_o) : elas::kNone;
      }
    }
  }
  return out;
}

elas::SparseMap random_support(int w, int h, std::mt19937& rng, double density, int spread) {
  elas::SparseMap s(w, h, elas::kNone);
  std::uniform_real_distribution<double> u(0, 1);
  const int base = static_cast<int>(rng() % 200);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (u(rng) < density) s.at(x, y) = static_cast<std::int16_t>(base + static_cast<int>(rng() % (spread + 1)));
  return s;
}

}  // namespace

TEST_CASE("consistency_window + redundancy_check match consistency_filter + redundancy_filter", "[support][block]") {
  std::mt19937 rng(17);
  struct Case {
    int w, h;
    double density;
    int spread, thresh, min_support, rdist, rthresh;
  };
  const Case cases[] = {
      {9, 9, 0.9, 2, 1, 20, 0, 0},   {64, 20, 0.7, 3, 1, 20, 0, 0},  {33, 17, 0.9, 1, 0, 10, 3, 0},
      {40, 25, 0.8, 4, 2, 30, 8, 1}, {17, 40, 0.95, 2, 1, 1, 8, 0},  {64, 12, 0.5, 8, 255, 5, 5, 2},
      {21, 21, 1.0, 0, 0, 81, 2, 0}, {50, 30, 0.6, 6, 3, 12, 8, 255}, {12, 50, 0.9, 3, 1, 0, 1, 0},
  };
  for (const auto& c : cases) {
    INFO(c.w << "x" << c.h << " density " << c.density << " thresh " << c.thresh << " min " << c.min_support
              << " redun " << c.rdist << "/" << c.rthresh);
    const elas::SparseMap s = random_support(c.w, c.h, rng, c.density, c.spread);
    elas::SupportParams p;
    p.incon_thresh = c.thresh;
    p.min_support = c.min_support;
    p.redun_dist = c.rdist;
    p.redun_thresh = c.rthresh;
    const elas::SparseMap want_c = elas::consistency_filter(s, 4, p.incon_thresh, p.min_support);
    const elas::SparseMap want_k = elas::redundancy_filter(want_c, p.redun_dist, p.redun_thresh);
    Vsupport_filter m;  // fresh: the pipeline holds no positions of the last case
    const Maps got = run_filter(m, s, p, rng);
    int kept = 0;
    for (int y = 0; y < c.h; ++y)
      for (int x = 0; x < c.w; ++x) {
        INFO("(" << x << ", " << y << ")");
        REQUIRE(got.c.at(x, y) == want_c.at(x, y));
        REQUIRE(got.k.at(x, y) == want_k.at(x, y));
        kept += want_k.at(x, y) != elas::kNone;
      }
    if (c.min_support <= 20 && c.density >= 0.7) REQUIRE(kept > 0);
  }
}
