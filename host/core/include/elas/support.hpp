// F2 — support matching (SPEC §4) and F3 — support filter (SPEC §5).
#pragma once

#include "elas/census.hpp"
#include "elas/frame.hpp"
#include "elas/params.hpp"

namespace elas {

// The ambiguity test on the best and second-best cost: RATIO > 0 accepts iff
// 256 m1 < RATIO m2; RATIO = 0 is the paper's shift-sum.
bool support_accept(int m1, int m2, int ratio);

// Result of the minimum search over one pixel's candidate costs.
struct MinPair {
  int d1 = -1;  // smallest d with C(d) = m1; -1 if no candidate
  int m1 = 0;
  int m2 = -1;  // minimum outside d1 +- m2_excl; -1 if no such candidate
};
MinPair min_pair(const int* cost, int count, int m2_excl);

// F2 on census images of L and R (same size, window Ws), with the support
// left-right check when p.lr_en: an accepted d1 is kept only if the
// right-view winner dRs(x - d1) over the same costs is within
// p.lr_thresh of it.
SparseMap support_match(const CensusImage& cl, const CensusImage& cr, const SupportParams& p, int threads = 1);

// F3 consistency with half-size q (synthesis INCON_WIN).
SparseMap consistency_filter(const SparseMap& s, int q, int incon_thresh, int min_support, int threads = 1);

// F3 backward-only redundancy; redun_dist = 0 returns c unchanged.
SparseMap redundancy_filter(const SparseMap& c, int redun_dist, int redun_thresh);

// All of F1..F3 for one frame buffer, with every intermediate kept.
struct SupportResult {
  SparseMap support;     // F2
  SparseMap consistent;  // after consistency
  SparseMap kept;        // after redundancy
};
SupportResult run_support(const FrameBuffer& fb, const SupportParams& p, const SynthParams& s, int threads = 1);

}  // namespace elas
