// F1 census transform (SPEC §3): bit order, strict '>', interior only.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "elas/census.hpp"
#include "test_helpers.hpp"

using namespace elas;

TEST_CASE("census 3x3 of a known patch", "[census]") {
  // Centre 25. Offsets in order (row -1: 10 20 30), (row 0: 40 _ 25),
  // (row +1: 5 26 90): brighter are 30 (k2), 40 (k3), 26 (k6), 90 (k7);
  // 25 is equal, not brighter (strict >).  -> 0b1100'1100 = 0xCC.
  ImageU8 img(3, 3);
  const std::uint8_t v[9] = {10, 20, 30, 40, 25, 25, 5, 26, 90};
  for (int i = 0; i < 9; ++i) img.px[i] = v[i];
  const CensusImage c = census_transform(img, 3);
  REQUIRE(c.bits() == 8);
  REQUIRE(c.words() == 1);
  REQUIRE(c.interior(1, 1));
  CHECK(c.at(1, 1)[0] == 0xCCu);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (x != 1 || y != 1) {
        CHECK_FALSE(c.interior(x, y));
        CHECK(c.at(x, y)[0] == 0u);
      }
}

namespace {

// I(x, y) = x + 10 y on an n x n patch
ImageU8 gradient(int n) {
  ImageU8 img(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) img.at(x, y) = static_cast<std::uint8_t>(x + 10 * y);
  return img;
}

}  // namespace

TEST_CASE("census 5x5 and 9x9 of a gradient patch", "[census]") {
  // brighter than the centre are the pixels right of it in its row and every
  // pixel of the rows below.
  SECTION("w = 5: bits 12..23") {
    const CensusImage c = census_transform(gradient(5), 5);
    REQUIRE(c.bits() == 24);
    // row -2: k0-4, row -1: k5-9, row 0: k10,k11 | k12,k13, rows +1,+2: k14-23
    CHECK(c.at(2, 2)[0] == 0xFFF000u);
  }
  SECTION("w = 9: bits 40..79 across two words") {
    const CensusImage c = census_transform(gradient(9), 9);
    REQUIRE(c.bits() == 80);
    REQUIRE(c.words() == 2);
    // rows -4..-1: k0-35, row 0 left: k36-39, row 0 right: k40-43, rows below: k44-79
    CHECK(c.at(4, 4)[0] == 0xFFFFFF0000000000ull);
    CHECK(c.at(4, 4)[1] == 0xFFFFull);
  }
}

TEST_CASE("census: each single brighter neighbour sets exactly its bit", "[census]") {
  for (int w : {3, 5, 9}) {
    const int r = (w - 1) / 2;
    for (int i = -r; i <= r; ++i)
      for (int j = -r; j <= r; ++j) {
        if (i == 0 && j == 0) continue;
        ImageU8 img(w + 2, w + 2, 100);  // centre at (r + 1, r + 1), one ring of non-interior pixels
        const int cx = r + 1, cy = r + 1;
        img.at(cx + j, cy + i) = 101;
        // expected bit: raster position in the window, minus one after the centre
        const int pos = (i + r) * w + (j + r);
        const int k = pos < (w * w) / 2 ? pos : pos - 1;
        const CensusImage c = census_transform(img, w);
        const std::uint64_t* d = c.at(cx, cy);
        for (int word = 0; word < c.words(); ++word) {
          const std::uint64_t expect = (k >> 6) == word ? std::uint64_t{1} << (k & 63) : 0;
          INFO("w=" << w << " i=" << i << " j=" << j << " word " << word);
          CHECK(d[word] == expect);
        }
        // darker or equal neighbours never set a bit
        img.at(cx + j, cy + i) = 99;
        const CensusImage c2 = census_transform(img, w);
        for (int word = 0; word < c2.words(); ++word) CHECK(c2.at(cx, cy)[word] == 0u);
      }
  }
}

TEST_CASE("census: non-interior pixels have no descriptor", "[census]") {
  const ImageU8 img = elas_test::random_image(13, 11, 7);
  for (int w : {3, 5, 9}) {
    const int r = (w - 1) / 2;
    const CensusImage c = census_transform(img, w);
    int nonzero_interior = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        const bool inside = x >= r && x < img.width - r && y >= r && y < img.height - r;
        REQUIRE(c.interior(x, y) == inside);
        bool any = false;
        for (int word = 0; word < c.words(); ++word) any = any || c.at(x, y)[word] != 0;
        if (!inside) CHECK_FALSE(any);
        if (inside && any) ++nonzero_interior;
      }
    CHECK(nonzero_interior > 0);
  }
}

TEST_CASE("census of a random image matches the bit rule pixel by pixel", "[census]") {
  const ImageU8 img = elas_test::random_image(17, 15, 3);
  for (int w : {3, 5, 7, 9, 11, 13}) {
    const int r = (w - 1) / 2;
    const CensusImage c = census_transform(img, w);
    const CensusImage c2 = census_transform(img, w, 2);
    for (int y = r; y < img.height - r; ++y)
      for (int x = r; x < img.width - r; ++x) {
        int k = 0;
        for (int i = -r; i <= r; ++i)
          for (int j = -r; j <= r; ++j) {
            if (i == 0 && j == 0) continue;
            const bool bit = (c.at(x, y)[k / 64] >> (k % 64)) & 1u;
            REQUIRE(bit == (img.at(x + j, y + i) > img.at(x, y)));
            ++k;
          }
        for (int word = 0; word < c.words(); ++word) REQUIRE(c.at(x, y)[word] == c2.at(x, y)[word]);
      }
  }
}

TEST_CASE("census window must be odd and at most 13", "[census]") {
  const ImageU8 img(16, 16);
  CHECK_THROWS_AS(census_transform(img, 4), std::invalid_argument);
  CHECK_THROWS_AS(census_transform(img, 1), std::invalid_argument);
  CHECK_THROWS_AS(census_transform(img, 15), std::invalid_argument);
  CHECK(census_transform(img, 13).words() == 3);
}
