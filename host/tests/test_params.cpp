#include <catch2/catch.hpp>

#include "elas/params.hpp"

using namespace elas;

TEST_CASE("default penalties follow the ELAS_SoC reward table", "[params]") {
  const PenaltyTable t5 = default_penalties(5);
  CHECK(t5.pen == std::array<int, 8>{0, 5, 9, 13, 15, 16, 16, 16});
  CHECK(t5.pen_out == 16);
  const DenseParams d;
  CHECK(d.pen == t5.pen);
  CHECK(d.pen_out == t5.pen_out);
  // Wd = 9: R[i] = floor(R0[i] * 81 / 25) = {51, 35, 22, 9, 3, 0, 0, 0}
  const PenaltyTable t9 = default_penalties(9);
  CHECK(t9.pen == std::array<int, 8>{0, 16, 29, 42, 48, 51, 51, 51});
  CHECK(t9.pen_out == 51);
}

TEST_CASE("parameter validation names the field", "[params]") {
  PipelineParams p;
  REQUIRE_NOTHROW(validate(p));
  p.support.window = 8;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("support window") && Catch::Contains("odd"));
  p = {};
  p.support.m2_excl = 3;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("M2_EXCL"));
  p = {};
  p.dense.disp_num = 129;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("DISP_NUM"));
  p = {};
  p.dense.grid_size = 3;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("GRID_SIZE"));
  p = {};
  p.dense.plane_radius = 8;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("PLANE_RADIUS"));
  p = {};
  p.support.redun_dist = 9;
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("REDUN_DIST"));
  p = {};
  set_disparities(p, 300);
  REQUIRE_THROWS_WITH(validate(p), Catch::Contains("disparities"));
  p = {};
  REQUIRE_THROWS_WITH(validate_frame(8, 100, p), Catch::Contains("smaller than the largest window"));
  REQUIRE_THROWS_WITH(validate_frame(4000, 100, p), Catch::Contains("exceeds the maximum"));
  REQUIRE_NOTHROW(validate_frame(9, 9, p));
}
