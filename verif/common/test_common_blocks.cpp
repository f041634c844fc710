// Each reusable RTL block of rtl/common against its reference stage (or a
// direct implementation of the SPEC rule where the block is a sub-step).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include "Vaxil_regs.h"
#include "Vmin_tree100.h"
#include "Vpopcount24.h"
#include "Vpopcount80.h"
#include "Vpopcount_array24.h"
#include "Vpopcount_array24x.h"
#include "Vpopcount_array80.h"
#include "Vpopcount_split24.h"
#include "Vpopcount_split24l.h"
#include "Vsecond_min.h"
#include "Vskid.h"
#include "Vstereo_census5.h"
#include "Vstereo_census9.h"
#include "axil.hpp"
#include "axis.hpp"
#include "elas/census.hpp"
#include "elas/support.hpp"
#include "sim.hpp"
#include "wide.hpp"

using namespace elas::verif;

TEST_CASE("axis_skid_buffer passes every beat in order under random gaps and back-pressure", "[common][block]") {
  for (double pv : {1.0, 0.7, 0.3}) {
    for (double pr : {1.0, 0.6, 0.2}) {
      Vskid m;
      Sim<Vskid> sim(m);
      AxisSource<std::uint64_t> src(m.s_valid_i, m.s_ready_o, m.s_data_i, nullptr, 11, pv);
      AxisSink<std::uint64_t> snk(m.m_valid_o, m.m_ready_i, m.m_data_o, nullptr, 12, pr);
      sim.add(src);
      sim.add(snk);
      sim.reset();
      std::mt19937_64 rng(static_cast<std::uint64_t>(pv * 100 + pr * 10));
      std::vector<std::uint64_t> sent;
      for (int i = 0; i < 2000; ++i) sent.push_back(rng() & 0x1FFFFFFFFull);
      src.push_frame(sent, false);
      const std::uint64_t start = sim.cycles();
      sim.run_until([&] { return snk.beats().size() == sent.size(); }, 100000, "skid buffer drain");
      const std::uint64_t took = sim.cycles() - start;
      sim.step(20);
      REQUIRE(snk.beats().size() == sent.size());
      for (std::size_t i = 0; i < sent.size(); ++i) REQUIRE(snk.beats()[i].data == sent[i]);
      REQUIRE(snk.violations().empty());
      if (pv == 1.0 && pr == 1.0) REQUIRE(took <= sent.size() + 3);  // one beat per cycle
    }
  }
}

namespace {

// stereo_census against census_transform of both views: different random
// images for L and R (few grey levels: many equal neighbours, which must
// give 0 bits), random en_i gaps, every interior centre of both views.
template <class M, class DescFn>
void stereo_census_test(int window, int width, int height, std::uint64_t seed, DescFn desc_of) {
  std::mt19937 rng(static_cast<unsigned>(seed));
  elas::ImageU8 left(width, height), right(width, height);
  for (auto* img : {&left, &right})
    for (auto& p : img->px) p = static_cast<std::uint8_t>(rng() % 2 ? rng() % 4 : rng() % 256);
  const elas::CensusImage ref_l = elas::census_transform(left, window);
  const elas::CensusImage ref_r = elas::census_transform(right, window);
  M m;
  Sim<M> sim(m);
  const int r = (window - 1) / 2;
  constexpr int kLatency = 3;
  std::vector<std::pair<std::vector<std::uint64_t>, std::vector<std::uint64_t>>> out;
  std::bernoulli_distribution stall(0.2);
  const int n = width * height;
  for (int t = 0; t < n + kLatency - 1;) {
    const bool en = !stall(rng);
    m.en_i = en;
    m.addr_i = static_cast<std::remove_reference_t<decltype(m.addr_i)>>(t < n ? t % width : 0);
    m.pix_l_i = t < n ? left.px[static_cast<std::size_t>(t)] : 0;
    m.pix_r_i = t < n ? right.px[static_cast<std::size_t>(t)] : 0;
    sim.step();
    if (en) {
      out.push_back({desc_of(m, true), desc_of(m, false)});
      ++t;
    }
  }
  int checked = 0;
  for (int p = 0; p < n; ++p) {
    const int x = p % width, y = p / width, xc = x - r, yc = y - r;
    if (!ref_l.interior(xc, yc)) continue;
    const auto& got = out[static_cast<std::size_t>(p + kLatency - 1)];
    for (int w = 0; w < ref_l.words(); ++w) {
      INFO("centre (" << xc << ", " << yc << ") word " << w);
      REQUIRE(got.first[static_cast<std::size_t>(w)] == ref_l.at(xc, yc)[w]);
      REQUIRE(got.second[static_cast<std::size_t>(w)] == ref_r.at(xc, yc)[w]);
    }
    ++checked;
  }
  REQUIRE(checked == (width - 2 * r) * (height - 2 * r));
}

}  // namespace

TEST_CASE("stereo_census matches census_transform of L and R (Ws = 9)", "[common][block]") {
  for (auto [w, h] : {std::pair{9, 9}, {17, 12}, {64, 20}, {33, 15}}) {
    stereo_census_test<Vstereo_census9>(9, w, h, static_cast<std::uint64_t>(w * 100 + h),
                                        [](Vstereo_census9& m, bool left) {
                                          const auto& d = left ? m.desc_l_o : m.desc_r_o;
                                          return std::vector<std::uint64_t>{get_bits(d, 0, 64), get_bits(d, 64, 16)};
                                        });
  }
}

TEST_CASE("stereo_census matches census_transform of L and R (Wd = 5)", "[common][block]") {
  for (auto [w, h] : {std::pair{5, 5}, {32, 9}, {19, 14}}) {
    stereo_census_test<Vstereo_census5>(5, w, h, static_cast<std::uint64_t>(w * 7 + h),
                                        [](Vstereo_census5& m, bool left) {
                                          return std::vector<std::uint64_t>{left ? m.desc_l_o : m.desc_r_o};
                                        });
  }
}

namespace {

template <class M, class SetFn>
void popcount_test(int width, int latency, SetFn set_bits_fn) {
  M m;
  Sim<M> sim(m);
  std::mt19937_64 rng(static_cast<std::uint64_t>(width));
  std::vector<int> expect;
  std::bernoulli_distribution stall(0.25);
  int outputs = 0;
  std::vector<std::uint16_t> tags_seen;
  for (int t = 0; t < 3000; ++t) {
    std::vector<std::uint64_t> words(2, 0);
    const int kind = static_cast<int>(rng() % 4);
    for (auto& w : words) w = kind == 0 ? ~0ull : kind == 1 ? 0ull : rng() & rng();
    if (kind == 3) words[0] = rng();
    if (width < 64) words[0] &= (1ull << width) - 1;
    if (width - 64 < 64 && width > 64) words[1] &= (1ull << (width - 64)) - 1;
    if (width <= 64) words[1] = 0;
    expect.push_back(__builtin_popcountll(words[0]) + __builtin_popcountll(words[1]));
    const bool en = !stall(rng);
    set_bits_fn(m, words);
    m.user_i = static_cast<std::uint16_t>(expect.size() - 1);
    m.en_i = en;
    sim.step();
    if (!en) {
      expect.pop_back();
      continue;
    }
    tags_seen.push_back(m.user_o);
    const int tag = static_cast<int>(expect.size()) - latency;
    if (tag >= 0) {
      REQUIRE(m.user_o == tag);
      REQUIRE(static_cast<int>(m.count_o) == expect[static_cast<std::size_t>(tag)]);
      ++outputs;
    }
  }
  REQUIRE(outputs > 2000);
}

}  // namespace

TEST_CASE("popcount: 80 bits (AddLevels 2), latency 3, counts exact", "[common][block]") {
  popcount_test<Vpopcount80>(80, 3, [](Vpopcount80& m, const std::vector<std::uint64_t>& w) {
    set_bits(m.bits_i, 0, 64, w[0]);
    set_bits(m.bits_i, 64, 16, w[1]);
  });
}

TEST_CASE("popcount: 24 bits (AddLevels 1), latency 3, counts exact", "[common][block]") {
  popcount_test<Vpopcount24>(24, 3, [](Vpopcount24& m, const std::vector<std::uint64_t>& w) {
    m.bits_i = static_cast<std::uint32_t>(w[0]);
  });
}

namespace {

// Every lane gets its own random pair (all bits differ, none, few, random)
// each cycle; the Hamming distances the counts must come out per lane, Latency enabled cycles
// later, with the side band, under random stalls.
template <class M>
void popcount_array_test(int lanes, int width, int latency) {
  M m;
  Sim<M> sim(m);
  std::mt19937_64 rng(static_cast<std::uint64_t>(lanes * 1000 + width));
  std::vector<std::vector<int>> expect;
  std::bernoulli_distribution stall(0.25);
  int outputs = 0;
  for (int t = 0; t < 3000; ++t) {
    std::vector<int> counts;
    for (int l = 0; l < lanes; ++l) {
      int count = 0;
      for (int b0 = 0; b0 < width; b0 += 64) {
        const int n = std::min(64, width - b0);
        const int kind = static_cast<int>(rng() % 5);
        std::uint64_t a = rng(), b;
        switch (kind) {
          case 0: b = ~a; break;                 // all bits differ
          case 1: b = a; break;                  // none differ
          case 2: b = a ^ (rng() & rng() & rng()); break;
          default: b = rng(); break;
        }
        if (n < 64) {
          a &= (1ull << n) - 1;
          b &= (1ull << n) - 1;
        }
        count += __builtin_popcountll(a ^ b);
        if constexpr (sizeof(m.a_i) <= 8) {
          const std::uint64_t keep = ~(((1ull << n) - 1) << (l * width + b0));
          m.a_i = (m.a_i & keep) | (a << (l * width + b0));
          m.b_i = (m.b_i & keep) | (b << (l * width + b0));
        } else {
          set_bits(m.a_i, l * width + b0, n, a);
          set_bits(m.b_i, l * width + b0, n, b);
        }
      }
      counts.push_back(count);
    }
    expect.push_back(counts);
    const bool en = !stall(rng);
    m.user_i = static_cast<std::uint16_t>(expect.size() - 1);
    m.en_i = en;
    sim.step();
    if (!en) {
      expect.pop_back();
      continue;
    }
    const int tag = static_cast<int>(expect.size()) - latency;
    if (tag >= 0) {
      REQUIRE(m.user_o == tag);
      const int ow = 32 - __builtin_clz(static_cast<unsigned>(width));  // clog2(width + 1)
      for (int l = 0; l < lanes; ++l) {
        std::uint64_t got;
        if constexpr (sizeof(m.count_o) <= 8) {
          got = (static_cast<std::uint64_t>(m.count_o) >> (l * ow)) & ((1ull << ow) - 1);
        } else {
          got = get_bits(m.count_o, l * ow, ow);
        }
        REQUIRE(static_cast<int>(got) == expect[static_cast<std::size_t>(tag)][static_cast<std::size_t>(l)]);
      }
      ++outputs;
    }
  }
  REQUIRE(outputs > 2000);
}

}  // namespace

TEST_CASE("popcount_array: 5 lanes x 80 bits in DSP SIMD fields, latency 6, counts exact per lane",
          "[common][block]") {
  popcount_array_test<Vpopcount_array80>(5, 80, 6);
}

TEST_CASE("popcount_array: 7 lanes x 24 bits, latency 4, counts exact per lane", "[common][block]") {
  popcount_array_test<Vpopcount_array24>(7, 24, 4);
}

TEST_CASE("popcount_array DspXor: 7 lanes x 24 bits, XOR in DSP logic units, latency 6", "[common][block]") {
  popcount_array_test<Vpopcount_array24x>(7, 24, 6);
}

TEST_CASE("popcount_split: 7 lanes x 24 bits, 3 in LUT full adders, 4 in DSP XOR, latency 6", "[common][block]") {
  popcount_array_test<Vpopcount_split24>(7, 24, 6);
}

TEST_CASE("popcount_split: 7 lanes x 24 bits, all in LUT full adders, side band delayed, latency 6",
          "[common][block]") {
  popcount_array_test<Vpopcount_split24l>(7, 24, 6);
}

TEST_CASE("min_tree: 100 lanes, 3 levels per stage: min, first argmin, valid, tap", "[common][block]") {
  Vmin_tree100 m;
  Sim<Vmin_tree100> sim(m);
  constexpr int kLanes = 100, kLat = 3, kVW = 9, kTap = 4;
  std::mt19937_64 rng(5);
  struct In {
    std::vector<int> val;
    std::vector<bool> valid;
  };
  std::vector<In> ins;
  std::bernoulli_distribution stall(0.2);
  int checked = 0;
  for (int t = 0; t < 2000; ++t) {
    In in;
    const int range = t % 3 == 0 ? 4 : 512;  // many ties or few
    const int mode = static_cast<int>(rng() % 5);
    for (int l = 0; l < kLanes; ++l) {
      in.val.push_back(static_cast<int>(rng() % static_cast<unsigned>(range)));
      in.valid.push_back(mode == 0 ? false : mode == 1 ? true : rng() % 3 != 0);
    }
    for (int l = 0; l < kLanes; ++l) {
      set_bits(m.val_i, l * kVW, kVW, static_cast<std::uint64_t>(in.val[static_cast<std::size_t>(l)]));
      set_bits(m.valid_i, l, 1, in.valid[static_cast<std::size_t>(l)]);
    }
    const bool en = !stall(rng);
    m.en_i = en;
    m.user_i = static_cast<std::uint16_t>(ins.size());
    sim.step();
    if (!en) continue;
    ins.push_back(in);
    const int tag = static_cast<int>(ins.size()) - kLat;
    if (tag < 0) continue;
    REQUIRE(m.user_o == tag);
    const In& e = ins[static_cast<std::size_t>(tag)];
    int best = -1;
    for (int l = 0; l < kLanes; ++l)
      if (e.valid[static_cast<std::size_t>(l)] &&
          (best < 0 || e.val[static_cast<std::size_t>(l)] < e.val[static_cast<std::size_t>(best)]))
        best = l;
    REQUIRE(static_cast<bool>(m.valid_o) == (best >= 0));
    if (best >= 0) {
      REQUIRE(static_cast<int>(m.idx_o) == best);
      REQUIRE(static_cast<int>(m.min_o) == e.val[static_cast<std::size_t>(best)]);
    }
    for (int b = 0; b < 128 / kTap; ++b) {
      int bm = -1;
      for (int l = b * kTap; l < std::min(kLanes, (b + 1) * kTap); ++l)
        if (e.valid[static_cast<std::size_t>(l)] && (bm < 0 || e.val[static_cast<std::size_t>(l)] < bm))
          bm = e.val[static_cast<std::size_t>(l)];
      REQUIRE(static_cast<bool>((m.tap_valid_o >> b) & 1) == (bm >= 0));
      if (bm >= 0) REQUIRE(static_cast<int>(get_bits(m.tap_min_o, b * kVW, kVW)) == bm);
    }
    ++checked;
  }
  REQUIRE(checked > 1500);
}

TEST_CASE("min_tree + second_min give min_pair's m1, d1 and m2 (128 lanes)", "[common][block]") {
  Vsecond_min m;
  Sim<Vsecond_min> sim(m);
  constexpr int kLanes = 128, kVW = 7, kLat = 4 + 6;
  std::mt19937_64 rng(9);
  struct In {
    std::vector<int> cost;
    std::vector<bool> valid;
    int count, excl;
    bool prefix;
  };
  std::vector<In> ins;
  std::bernoulli_distribution stall(0.15);
  int checked = 0, with_m2 = 0;
  for (int t = 0; t < 4000; ++t) {
    In in;
    in.count = 1 + static_cast<int>(rng() % kLanes);
    in.excl = static_cast<int>(rng() % 3);
    in.prefix = t % 4 != 0;
    const int range = t % 2 ? 81 : 6;
    for (int l = 0; l < kLanes; ++l) {
      in.cost.push_back(static_cast<int>(rng() % static_cast<unsigned>(range)));
      in.valid.push_back(in.prefix ? l < in.count : rng() % 4 != 0);
    }
    // Plant a clear minimum near a block edge now and then.
    if (t % 5 == 0) in.cost[rng() % static_cast<unsigned>(in.count)] = 0;
    for (int l = 0; l < kLanes; ++l) {
      set_bits(m.val_i, l * kVW, kVW, static_cast<std::uint64_t>(in.cost[static_cast<std::size_t>(l)]));
      set_bits(m.valid_i, l, 1, in.valid[static_cast<std::size_t>(l)]);
    }
    m.excl_i = static_cast<std::uint8_t>(in.excl);
    m.tag_i = static_cast<std::uint16_t>(ins.size());
    const bool en = !stall(rng);
    m.en_i = en;
    sim.step();
    if (!en) continue;
    ins.push_back(in);
    const int tag = static_cast<int>(ins.size()) - kLat;
    if (tag < 0) continue;
    REQUIRE(m.tag_o == tag);
    const In& e = ins[static_cast<std::size_t>(tag)];
    elas::MinPair ref;
    if (e.prefix) {
      ref = elas::min_pair(e.cost.data(), e.count, e.excl);  // the reference stage
    } else {
      for (int l = 0; l < kLanes; ++l)
        if (e.valid[static_cast<std::size_t>(l)] && (ref.d1 < 0 || e.cost[static_cast<std::size_t>(l)] < ref.m1)) {
          ref.d1 = l;
          ref.m1 = e.cost[static_cast<std::size_t>(l)];
        }
      for (int l = 0; l < kLanes && ref.d1 >= 0; ++l)
        if (e.valid[static_cast<std::size_t>(l)] && std::abs(l - ref.d1) > e.excl &&
            (ref.m2 < 0 || e.cost[static_cast<std::size_t>(l)] < ref.m2))
          ref.m2 = e.cost[static_cast<std::size_t>(l)];
    }
    REQUIRE(static_cast<bool>(m.valid1_o) == (ref.d1 >= 0));
    if (ref.d1 < 0) continue;
    REQUIRE(static_cast<int>(m.d1_o) == ref.d1);
    REQUIRE(static_cast<int>(m.m1_o) == ref.m1);
    REQUIRE(static_cast<bool>(m.valid2_o) == (ref.m2 >= 0));
    if (ref.m2 >= 0) {
      REQUIRE(static_cast<int>(m.m2_o) == ref.m2);
      ++with_m2;
    }
    ++checked;
  }
  REQUIRE(checked > 3000);
  REQUIRE(with_m2 > 2500);
}

TEST_CASE("axil_slave: register writes, read-back, read side effects, under stream-like interleaving",
          "[common][block][regs]") {
  Vaxil_regs m;
  Sim<Vaxil_regs> sim(m);
  AxilMaster<std::uint8_t> axil(ELAS_AXIL_PORTS(m), [&] { sim.step(); });
  sim.add(axil);
  sim.reset();
  std::mt19937 rng(3);
  std::uint32_t regs[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) REQUIRE(axil.read(static_cast<std::uint32_t>(4 * i)) == 0);
  for (int n = 0; n < 200; ++n) {
    const int r = static_cast<int>(rng() % 4);
    regs[r] = rng();
    axil.write(static_cast<std::uint32_t>(4 * r), regs[r]);
    if (rng() % 2) sim.step(rng() % 5);
    const int q = static_cast<int>(rng() % 4);
    REQUIRE(axil.read(static_cast<std::uint32_t>(4 * q)) == regs[q]);
  }
  REQUIRE(axil.read(0x10) == 0xC0DE0001u);
  const std::uint32_t before = axil.read(0x14);
  REQUIRE(axil.read(0x14) == before + 1);  // exactly one rd_o per read
  axil.write(0x10, 0x12345678u);            // read-only: ignored
  REQUIRE(axil.read(0x10) == 0xC0DE0001u);
}
