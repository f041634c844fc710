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
  if (words.empty() || !is_trailer(words.back()))
    throw std::runtime_error("support record stream does not end with a trailer word");
  std::vector<SupportPoint> pts;
  pts.reserve(words.size() - 1);
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {
    const SupportPoint p = unpack_record(words[i]);
    if (is_trailer(words[i]) || p.x >= width || p.y >= height) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(words[i]));
      throw std::runtime_error("support record " + std::to_string(i) + " (" + hex + ") lies outside the " +
                               std::to_string(width) + "x" + std::to_string(height) + " frame");
    }
    pts.push_back(p);
  }
  return pts;
}

std::size_t max_record_words(int width, int height, int support_window) {
  const int r = (support_window - 1) / 2;
  const long long iw = std::max(0, width - 2 * r), ih = std::max(0, height - 2 * r);
  return static_cast<std::size_t>(iw * ih + 1);
}

}  // namespace elas
