// F4 support records (SPEC §6): bit fields, trailer, empty frame, unpacking.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <vector>

#include "elas/records.hpp"
#include "elas/support.hpp"
#include "test_helpers.hpp"

using namespace elas;

TEST_CASE("record bit fields: [31:20] x, [19:8] y, [7:0] d", "[records]") {
  CHECK(pack_record({0xABC, 0x123, 0x45}) == 0xABC12345u);
  CHECK(pack_record({0, 0, 0}) == 0u);
  CHECK(pack_record({1, 0, 0}) == 0x00100000u);
  CHECK(pack_record({0, 1, 0}) == 0x00000100u);
  CHECK(pack_record({0, 0, 255}) == 0x000000FFu);
  CHECK(pack_record({4094, 4094, 255}) == 0xFFEFFEFFu);
  CHECK(unpack_record(0xABC12345u) == SupportPoint{0xABC, 0x123, 0x45});
  CHECK_FALSE(is_trailer(pack_record({4094, 4095, 255})));
}

TEST_CASE("trailer: 0xFFF00000 | min(count, 0xFFFFF)", "[records]") {
  CHECK(make_trailer(0) == 0xFFF00000u);
  CHECK(make_trailer(7) == 0xFFF00007u);
  CHECK(make_trailer(0xFFFFE) == 0xFFFFFFFEu);
  CHECK(make_trailer(0xFFFFF) == 0xFFFFFFFFu);
  CHECK(make_trailer(0x100000) == 0xFFFFFFFFu);
  CHECK(make_trailer(5000000) == 0xFFFFFFFFu);
  CHECK(is_trailer(0xFFF00000u));
  CHECK(is_trailer(0xFFFFFFFFu));
}

TEST_CASE("record stream: records in order, then the trailer", "[records]") {
  CHECK(pack_records({}) == std::vector<std::uint32_t>{0xFFF00000u});
  const std::vector<SupportPoint> pts{{5, 1, 3}, {7, 1, 0}, {2, 9, 127}};
  const std::vector<std::uint32_t> w = pack_records(pts);
  CHECK(w == std::vector<std::uint32_t>{0x00500103u, 0x00700100u, 0x0020097Fu, 0xFFF00003u});
  CHECK(unpack_records(w, 8, 10) == pts);
  CHECK(unpack_records({0xFFF00000u}, 8, 10).empty());
  // the trailer count is informative: the host counts words up to TLAST
  CHECK(unpack_records({0x00500103u, 0xFFF00009u}, 8, 10) == std::vector<SupportPoint>{{5, 1, 3}});
}

TEST_CASE("unpack_records into a vector reuses it and matches the value form", "[records]") {
  const std::vector<SupportPoint> pts{{5, 1, 3}, {7, 1, 0}, {2, 9, 127}};
  std::vector<SupportPoint> into(10, SupportPoint{1, 1, 1});  // stale content, more of it
  unpack_records(pack_records(pts), 8, 10, into);
  CHECK(into == pts);
  unpack_records({0xFFF00000u}, 8, 10, into);
  CHECK(into.empty());
  // an error leaves no half-filled result
  into = pts;
  CHECK_THROWS_WITH(unpack_records({0x00100100u, 0x00800100u, 0xFFF00002u}, 8, 8, into), Catch::Contains("record 1"));
  CHECK(into.empty());
  // a trailer inside the stream is refused even when its x, y fit the frame
  CHECK_THROWS_WITH(unpack_records({0xFFF00000u, 0xFFF00001u}, 4096, 4095, into), Catch::Contains("record 0"));
}

TEST_CASE("unpack_records errors", "[records]") {
  CHECK_THROWS_AS(unpack_records({}, 8, 8), std::runtime_error);
  CHECK_THROWS_WITH(unpack_records({0x00500103u}, 8, 8), Catch::Contains("trailer"));
  // x = 8 in an 8-wide frame, y = 8 in an 8-high frame
  CHECK_THROWS_WITH(unpack_records({0x00100100u, 0x00800100u, 0xFFF00002u}, 8, 8),
                    Catch::Contains("record 1") && Catch::Contains("0x00800100") && Catch::Contains("8x8"));
  CHECK_THROWS_AS(unpack_records({0x00100800u, 0xFFF00001u}, 8, 8), std::runtime_error);
  // a trailer before the last word
  CHECK_THROWS_AS(unpack_records({0xFFF00000u, 0xFFF00000u}, 8, 8), std::runtime_error);
}

TEST_CASE("points_of is raster order, max_record_words", "[records]") {
  SparseMap m(4, 3, kNone);
  m.at(3, 0) = 1;
  m.at(0, 2) = 2;
  m.at(1, 0) = 0;
  CHECK(points_of(m) == std::vector<SupportPoint>{{1, 0, 0}, {3, 0, 1}, {0, 2, 2}});
  CHECK(max_record_words(20, 10, 9) == 12u * 2u + 1u);
  CHECK(max_record_words(640, 480, 9) == 632u * 472u + 1u);
  CHECK(max_record_words(8, 8, 9) == 1u);
  CHECK(max_record_words(4095, 4095, 3) == 4093ull * 4093ull + 1u);

  // the bound holds on a frame where nearly every interior pixel is kept
  const ImageU8 img = elas_test::random_image(40, 20, 5);
  const CensusImage c = census_transform(img, 9);
  SupportParams p;
  p.disp_num = 16;
  p.min_candidates = 2;
  p.m2_excl = 0;
  const SparseMap s = support_match(c, c, p);
  const std::vector<std::uint32_t> w = pack_records(points_of(consistency_filter(s, 4, 1, 0)));
  // at most every interior pixel but column x = rs (one candidate); random
  // texture leaves a few pixels ambiguous (equal descriptors: m2 = 0)
  CHECK(w.size() <= 31u * 12u + 1u);
  CHECK(w.size() >= 31u * 12u * 9u / 10u);
  CHECK(w.size() <= max_record_words(40, 20, 9));
}
