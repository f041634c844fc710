// F4 — support records (SPEC §6): [31:20] x, [19:8] y, [7:0] d, then the
// trailer 0xFFF00000 | min(count, 0xFFFFF) which carries TLAST.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/image.hpp"

namespace elas {

struct SupportPoint {
  int x = 0, y = 0, d = 0;
  bool operator==(const SupportPoint& o) const { return x == o.x && y == o.y && d == o.d; }
};

constexpr std::uint32_t kTrailerTag = 0xFFF00000u;
constexpr std::uint32_t kTrailerCountMax = 0xFFFFFu;

inline std::uint32_t pack_record(const SupportPoint& p) {
  return (static_cast<std::uint32_t>(p.x & 0xFFF) << 20) | (static_cast<std::uint32_t>(p.y & 0xFFF) << 8) |
         static_cast<std::uint32_t>(p.d & 0xFF);
}
inline SupportPoint unpack_record(std::uint32_t w) {
  return {static_cast<int>(w >> 20), static_cast<int>((w >> 8) & 0xFFF), static_cast<int>(w & 0xFF)};
}
inline bool is_trailer(std::uint32_t w) { return (w & kTrailerTag) == kTrailerTag; }
inline std::uint32_t make_trailer(std::size_t count) {
  return kTrailerTag | static_cast<std::uint32_t>(count < kTrailerCountMax ? count : kTrailerCountMax);
}

// Kept points of a map in raster order.
std::vector<SupportPoint> points_of(const SparseMap& kept);
// The m_axis_sup stream of a frame: records, then the trailer.
std::vector<std::uint32_t> pack_records(const std::vector<SupportPoint>& pts);
// Parses a stream up to and including the trailer (the last word).
// Throws std::runtime_error if the trailer is missing or a record lies
// outside width x height.
std::vector<SupportPoint> unpack_records(const std::vector<std::uint32_t>& words, int width, int height);
// The same into `pts`, reusing its storage.
void unpack_records(const std::vector<std::uint32_t>& words, int width, int height, std::vector<SupportPoint>& pts);
// Worst-case stream length: (W - 2 rs)(H - 2 rs) + 1 words.
std::size_t max_record_words(int width, int height, int support_window);

}  // namespace elas
