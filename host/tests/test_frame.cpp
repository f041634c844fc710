// SPEC §10 frame-buffer words: byte 0 = L, byte 1 = R, byte 2 = prior value,
// byte 3 = prior flags (bit 0 = present).
#include <catch2/catch.hpp>

#include <stdexcept>

#include "elas/frame.hpp"
#include "test_helpers.hpp"

using namespace elas;

TEST_CASE("frame-buffer word layout", "[frame]") {
  ImageU8 l(3, 2), r(3, 2);
  l.at(0, 0) = 0x12;
  r.at(0, 0) = 0x34;
  l.at(2, 1) = 0xFF;
  r.at(2, 1) = 0x01;
  FrameBuffer fb = make_frame_buffer(l, r);
  REQUIRE(fb.words.size() == 6u);
  CHECK(fb.words[0] == 0x00003412u);
  CHECK(fb.words[5] == 0x000001FFu);  // (2, 1) is word 1 * 3 + 2
  CHECK(fb.words[1] == 0u);
  CHECK(fb.left(2, 1) == 0xFF);
  CHECK(fb.right(2, 1) == 0x01);
  CHECK(fb.prior(0, 0) == kNone);

  fb.set_prior(0, 0, 0x56);
  CHECK(fb.words[0] == 0x01563412u);
  CHECK(fb.prior(0, 0) == 0x56);
  fb.set_prior(0, 0, 0);  // d = 0 is a prior, distinct from NONE by the flag
  CHECK(fb.words[0] == 0x01003412u);
  CHECK(fb.prior(0, 0) == 0);
  fb.set_prior(0, 0, 255);
  CHECK(fb.words[0] == 0x01FF3412u);
  fb.set_prior(0, 0, kNone);
  CHECK(fb.words[0] == 0x00003412u);

  // the value byte without the flag is NONE
  fb.words[1] = 0x00560000u;
  CHECK(fb.prior(1, 0) == kNone);
  fb.words[1] = 0x01560000u;
  CHECK(fb.prior(1, 0) == 0x56);
  fb.words[1] = 0x02560000u;  // only bit 0 of the flags byte means "present"
  CHECK(fb.prior(1, 0) == kNone);

  fb.set_prior(2, 1, 7);
  fb.clear_prior();
  CHECK(fb.words[1] == 0u);
  CHECK(fb.words[5] == 0x000001FFu);
}

TEST_CASE("frame buffer round trip of L, R and the prior", "[frame]") {
  const ImageU8 l = elas_test::random_image(9, 7, 1), r = elas_test::random_image(9, 7, 2);
  FrameBuffer fb = make_frame_buffer(l, r);
  CHECK(left_of(fb) == l);
  CHECK(right_of(fb) == r);
  SparseMap prior(9, 7, kNone);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 9; ++x)
      if ((x + y) % 3) prior.at(x, y) = static_cast<std::int16_t>((x * 37 + y * 11) % 256);
  set_prior(fb, prior);
  CHECK(prior_of(fb) == prior);
  CHECK(left_of(fb) == l);
  CHECK(right_of(fb) == r);
  for (std::size_t i = 0; i < fb.words.size(); ++i) CHECK((fb.words[i] >> 25) == 0u);  // other flag bits 0
}

TEST_CASE("make_frame_buffer into a used frame buffer equals a fresh one", "[frame]") {
  ImageU8 l(7, 5), r(7, 5);
  for (std::size_t i = 0; i < l.px.size(); ++i) {
    l.px[i] = static_cast<std::uint8_t>(i * 13);
    r.px[i] = static_cast<std::uint8_t>(255 - i * 7);
  }
  FrameBuffer fb = make_frame_buffer(ImageU8(9, 8), ImageU8(9, 8));
  for (auto& w : fb.words) w = 0xFFFFFFFFu;  // a prior and stale pixels everywhere
  make_frame_buffer(l, r, fb);
  const FrameBuffer fresh = make_frame_buffer(l, r);
  CHECK(fb.width == 7);
  CHECK(fb.height == 5);
  CHECK(fb.words == fresh.words);
}

TEST_CASE("frame buffer size mismatches throw", "[frame]") {
  CHECK_THROWS_WITH(make_frame_buffer(ImageU8(9, 7), ImageU8(9, 8)),
                    Catch::Contains("9x7") && Catch::Contains("9x8"));
  FrameBuffer fb = make_frame_buffer(ImageU8(9, 7), ImageU8(9, 7));
  CHECK_THROWS_AS(set_prior(fb, SparseMap(8, 7)), std::invalid_argument);
}
