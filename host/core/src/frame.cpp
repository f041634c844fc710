#include "elas/frame.hpp"

#include <stdexcept>
#include <string>

namespace elas {

FrameBuffer make_frame_buffer(const ImageU8& left, const ImageU8& right) {
  FrameBuffer fb;
  make_frame_buffer(left, right, fb);
  return fb;
}

void make_frame_buffer(const ImageU8& left, const ImageU8& right, FrameBuffer& fb) {
  if (left.width != right.width || left.height != right.height)
    throw std::invalid_argument("left image is " + std::to_string(left.width) + "x" + std::to_string(left.height) +
                                " but right image is " + std::to_string(right.width) + "x" +
                                std::to_string(right.height));
  fb.width = left.width;
  fb.height = left.height;
  fb.words.resize(left.size());
  std::uint32_t* out = fb.words.data();
  const std::uint8_t* l = left.px.data();
  const std::uint8_t* r = right.px.data();
  for (std::size_t i = 0, n = left.size(); i < n; ++i)
    out[i] = static_cast<std::uint32_t>(l[i]) | (static_cast<std::uint32_t>(r[i]) << 8);
}

void set_prior(FrameBuffer& fb, const SparseMap& prior) {
  if (prior.width != fb.width || prior.height != fb.height)
    throw std::invalid_argument("prior is " + std::to_string(prior.width) + "x" + std::to_string(prior.height) +
                                ", frame is " + std::to_string(fb.width) + "x" + std::to_string(fb.height));
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) fb.set_prior(x, y, prior.at(x, y));
}

SparseMap prior_of(const FrameBuffer& fb) {
  SparseMap m(fb.width, fb.height, kNone);
  for (int y = 0; y < fb.height; ++y)
    for (int x = 0; x < fb.width; ++x) m.at(x, y) = fb.prior(x, y);
  return m;
}

ImageU8 left_of(const FrameBuffer& fb) {
  ImageU8 img(fb.width, fb.height);
  for (std::size_t i = 0; i < fb.words.size(); ++i) img.px[i] = fb.words[i] & 0xFF;
  return img;
}

ImageU8 right_of(const FrameBuffer& fb) {
  ImageU8 img(fb.width, fb.height);
  for (std::size_t i = 0; i < fb.words.size(); ++i) img.px[i] = (fb.words[i] >> 8) & 0xFF;
  return img;
}

}  // namespace elas
