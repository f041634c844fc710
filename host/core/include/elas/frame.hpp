// SPEC §10 frame-buffer words: byte 0 = L, byte 1 = R, byte 2 = prior value,
// byte 3 = prior flags (bit 0: prior present). Both accelerators read this
// format, so the model's stages read it too.
#pragma once

#include <cstdint>
#include <vector>

#include "elas/image.hpp"

namespace elas {

struct FrameBuffer {
  int width = 0;
  int height = 0;
  std::vector<std::uint32_t> words;

  std::uint8_t left(int x, int y) const { return words[idx(x, y)] & 0xFF; }
  std::uint8_t right(int x, int y) const { return (words[idx(x, y)] >> 8) & 0xFF; }
  // Prior disparity or kNone.
  std::int16_t prior(int x, int y) const {
    const std::uint32_t w = words[idx(x, y)];
    return (w >> 24) & 1 ? static_cast<std::int16_t>((w >> 16) & 0xFF) : kNone;
  }
  void set_prior(int x, int y, std::int16_t mu) {
    std::uint32_t& w = words[idx(x, y)];
    w &= 0x0000FFFFu;
    if (mu != kNone) w |= (static_cast<std::uint32_t>(mu & 0xFF) << 16) | (1u << 24);
  }
  void clear_prior() {
    for (auto& w : words) w &= 0x0000FFFFu;
  }
  std::size_t idx(int x, int y) const { return static_cast<std::size_t>(y) * width + x; }
};

// Throws std::invalid_argument if the images differ in size.
FrameBuffer make_frame_buffer(const ImageU8& left, const ImageU8& right);
// The same into `fb`, reusing its storage (no allocation when its words
// already hold a frame of this size: the driver's frames).
void make_frame_buffer(const ImageU8& left, const ImageU8& right, FrameBuffer& fb);
void set_prior(FrameBuffer& fb, const SparseMap& prior);
SparseMap prior_of(const FrameBuffer& fb);
ImageU8 left_of(const FrameBuffer& fb);
ImageU8 right_of(const FrameBuffer& fb);

}  // namespace elas
