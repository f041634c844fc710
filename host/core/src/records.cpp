#include "elas/records.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace elas {

std::vector<SupportPoint> points_of(const SparseMap& kept) {
  std::vector<SupportPoint> pts;
  for (int y = 0; y < kept.height; ++y)
    for (int x = 0; x < kept.width; ++x)
      if (kept.at(x, y) != kNone) pts.push_back({x, y, kept.at(x, y)});
  return pts;
}

std::vector<std::uint32_t> pack_records(const std::vector<SupportPoint>& pts) {
  std::vector<std::uint32_t> words;
  words.reserve(pts.size() + 1);
  for (const auto& p : pts) words.push_back(pack_record(p));
  words.push_back(make_trailer(pts.size()));
  return words;
}

std::vector<SupportPoint> unpack_records(const std::vector<std::uint32_t>& words, int width, int height) {
  std::vector<SupportPoint> pts;
  unpack_records(words, width, height, pts);
  return pts;
}

void unpack_records(const std::vector<std::uint32_t>& words, int width, int height, std::vector<SupportPoint>& pts) {
  if (words.empty() || !is_trailer(words.back()))
    throw std::runtime_error("support record stream does not end with a trailer word");
  const std::size_t n = words.size() - 1;
  pts.resize(n);
  SupportPoint* out = pts.data();
  const std::uint32_t* in = words.data();
  // The checks are OR-ed over the stream and the first failing record is
  // looked up afterwards: no branch per record.
  const auto w = static_cast<std::uint32_t>(width), h = static_cast<std::uint32_t>(height);
  std::uint32_t bad = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t x = in[i] >> 20, y = (in[i] >> 8) & 0xFFF;
    bad |= static_cast<std::uint32_t>(x >= w) | static_cast<std::uint32_t>(y >= h) |
           static_cast<std::uint32_t>(is_trailer(in[i]));
    out[i] = {static_cast<int>(x), static_cast<int>(y), static_cast<int>(in[i] & 0xFF)};
  }
  if (!bad) return;
  for (std::size_t i = 0; i < n; ++i) {
    const SupportPoint p = unpack_record(words[i]);
    if (is_trailer(words[i]) || p.x >= width || p.y >= height) {
      pts.clear();
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(words[i]));
      throw std::runtime_error("support record " + std::to_string(i) + " (" + hex + ") lies outside the " +
                               std::to_string(width) + "x" + std::to_string(height) + " frame");
    }
  }
}

std::size_t max_record_words(int width, int height, int support_window) {
  const int r = (support_window - 1) / 2;
  const long long iw = std::max(0, width - 2 * r), ih = std::max(0, height - 2 * r);
  return static_cast<std::size_t>(iw * ih + 1);
}

}  // namespace elas
