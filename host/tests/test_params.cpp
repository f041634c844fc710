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

TEST_CASE("parameter ranges of SPEC §2, §10, §11 at their limits", "[params]") {
  auto ok = [](auto edit) {
    PipelineParams p;
    edit(p);
    validate(p);
  };
  // defaults of §11
  const PipelineParams d;
  CHECK(d.synth.num_disp == 128);
  CHECK(d.support.disp_num == 128);
  CHECK(d.support.window == 9);
  CHECK(d.dense.window == 5);
  CHECK(d.support.min_candidates == 10);
  CHECK(d.support.m2_excl == 1);
  CHECK(d.support.ratio == 205);
  CHECK(d.synth.incon_win == 4);
  CHECK(d.support.incon_thresh == 1);
  CHECK(d.support.lr_en);
  CHECK(d.support.lr_thresh == 1);
  CHECK(d.support.min_support == 12);
  CHECK(d.support.redun_dist == 0);
  CHECK(d.synth.redun_dist_max == 8);
  CHECK(d.support.redun_thresh == 0);
  CHECK(d.dense.grid_size == 8);
  CHECK_FALSE(d.host.grid_diffusion);
  CHECK(d.host.subsample == 8);
  CHECK_FALSE(d.host.corners);
  CHECK(d.dense.plane_radius == 4);
  CHECK(d.dense.lr_en);
  CHECK(d.dense.lr_thresh == 0);

  CHECK_NOTHROW(ok([](PipelineParams& p) { set_disparities(p, 16); }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { set_disparities(p, 256); }));
  CHECK_THROWS_AS(ok([](PipelineParams& p) { set_disparities(p, 15); }), ParamError);
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.disp_num = 16; }));  // DISP_NUM 16..D
  CHECK_THROWS_AS(ok([](PipelineParams& p) { p.support.disp_num = 15; }), ParamError);
  CHECK_THROWS_AS(ok([](PipelineParams& p) { p.support.disp_num = 129; }), ParamError);
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.min_candidates = 2; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.min_candidates = 128; }));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.support.min_candidates = 1; }), Catch::Contains("MIN_CANDIDATES"));
  CHECK_THROWS_AS(ok([](PipelineParams& p) { p.support.min_candidates = 129; }), ParamError);
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.m2_excl = 2; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.ratio = 0; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.ratio = 255; }));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.support.ratio = 256; }), Catch::Contains("RATIO"));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.lr_thresh = 0; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.lr_thresh = 255; }));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.support.lr_thresh = 256; }), Catch::Contains("SUPPORT_LR_THRESH"));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.support.lr_thresh = -1; }), Catch::Contains("SUPPORT_LR_THRESH"));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.redun_dist = 8; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.dense.grid_size = 4; }));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.dense.grid_size = 64; }));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.dense.grid_size = 65; }), Catch::Contains("GRID_SIZE"));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.dense.plane_radius = 7; }));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.dense.pen[3] = 256; }), Catch::Contains("PEN[3]"));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.dense.pen_out = -1; }), Catch::Contains("PEN_OUT"));
  CHECK_NOTHROW(ok([](PipelineParams& p) { p.support.window = 3; }));
  CHECK_THROWS_AS(ok([](PipelineParams& p) { p.support.window = 15; }), ParamError);
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.dense.window = 4; }), Catch::Contains("dense window"));
  CHECK_THROWS_WITH(ok([](PipelineParams& p) { p.synth.max_width = 1000; }), Catch::Contains("power of two"));
  // frame sizes: W, H >= the largest window and <= MAX_WIDTH x MAX_HEIGHT
  PipelineParams p;
  CHECK_NOTHROW(validate_frame(2048, 2047, p));
  CHECK_THROWS_AS(validate_frame(2049, 100, p), ParamError);
  CHECK_THROWS_AS(validate_frame(100, 2048, p), ParamError);
  CHECK_THROWS_AS(validate_frame(100, 8, p), ParamError);
  p.dense.window = 9;
  p.support.window = 5;
  CHECK_THROWS_AS(validate_frame(8, 100, p), ParamError);  // the dense window is the larger here
}
