// Evaluation (KITTI rule, background interpolation) and ground-truth I/O.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "elas/dense.hpp"
#include "evaluate.hpp"
#include "image_io.hpp"

using namespace elas;
namespace fs = std::filesystem;

namespace {
Image<float> row_of(std::initializer_list<float> v) {
  Image<float> img(static_cast<int>(v.size()), 1, -1.f);
  int i = 0;
  for (float x : v) img.px[i++] = x;
  return img;
}

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/elas-test-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};
}  // namespace

TEST_CASE("KITTI outlier rule is strict in both terms", "[eval]") {
  CHECK_FALSE(kitti_bad(13.0, 10.0));  // |e| = 3: not > 3
  CHECK(kitti_bad(13.5, 10.0));
  CHECK_FALSE(kitti_bad(103.0, 100.0));
  CHECK_FALSE(kitti_bad(105.0, 100.0));  // |e| = 5 = 5 % of 100: not > 5 %
  CHECK(kitti_bad(105.5, 100.0));
  CHECK(kitti_bad(6.5, 10.0));
}

TEST_CASE("row gaps take the smaller bounding value, row ends the nearest", "[eval]") {
  const Image<float> in = row_of({-1, -1, 7, -1, -1, 4, 9, -1, 2, -1});
  const Image<float> out = interpolate_background(in);
  const std::vector<float> expect = {7, 7, 7, 4, 4, 4, 9, 2, 2, 2};
  CHECK(out.px == expect);
}

TEST_CASE("empty rows take the nearest filled row, ties upwards, optional", "[eval]") {
  Image<float> in(3, 5, -1.f);
  in.at(1, 1) = 5;  // row 1 -> all 5
  in.at(0, 4) = 8;  // row 4 -> all 8
  const Image<float> out = interpolate_background(in);
  for (int x = 0; x < 3; ++x) {
    CHECK(out.at(x, 0) == 5);  // above the first filled row
    CHECK(out.at(x, 2) == 5);  // distance 1 to row 1, 2 to row 4
    CHECK(out.at(x, 3) == 8);
  }
  EvalOptions no_fill;
  no_fill.column_fill = false;
  const Image<float> raw = interpolate_background(in, no_fill);
  CHECK(raw.at(0, 0) < 0);
  CHECK(raw.at(2, 2) < 0);
  CHECK(raw.at(2, 1) == 5);
  // Tie: row 2 between filled rows 1 and 3.
  Image<float> tie(1, 5, -1.f);
  tie.at(0, 1) = 3;
  tie.at(0, 3) = 6;
  CHECK(interpolate_background(tie).at(0, 2) == 3);
}

TEST_CASE("evaluate counts density, both errors and MAE", "[eval]") {
  // 2 x 2: GT known at three pixels.
  Image<float> gt(2, 2, 0.f);
  gt.px = {10, 20, 0, 30};
  Image<float> d(2, 2, -1.f);
  d.px = {10.5f, -1, 4, 40};  // good, missing, (no GT), bad
  const EvalResult r = evaluate(d, gt);
  CHECK(r.pixels == 4);
  CHECK(r.estimates == 3);
  CHECK(r.gt_pixels == 3);
  CHECK(r.gt_with_estimate == 2);
  CHECK(r.bad_estimated == 1);
  CHECK(r.error_estimated_pct() == Approx(50.0));
  CHECK(r.mae() == Approx((0.5 + 10.0) / 2));
  CHECK(r.bad1_estimated == 1);  // 0.5 is within 1 px, 10 is not
  CHECK(r.bad2_pct() == Approx(50.0));
  Image<float> d2 = d;
  d2.px[0] = 11.5f;  // 1.5 px off: bad-1, not bad-2
  const EvalResult r2 = evaluate(d2, gt);
  CHECK(r2.bad1_pct() == Approx(100.0));
  CHECK(r2.bad2_pct() == Approx(50.0));
  // Interpolated: pixel (1,0) takes 10.5 (row end) against GT 20: bad.
  CHECK(r.bad_interpolated == 2);
  CHECK(r.density_pct() == Approx(75.0));
  REQUIRE_THROWS_AS(evaluate(Image<float>(3, 2, -1.f), gt), std::invalid_argument);
}

TEST_CASE("no estimate at all: every GT pixel is bad", "[eval]") {
  Image<float> gt(4, 3, 7.f);
  const EvalResult r = evaluate(Image<float>(4, 3, -1.f), gt);
  CHECK(r.bad_interpolated == 12);
  CHECK(r.error_interpolated_pct() == Approx(100.0));
  CHECK(r.gt_with_estimate == 0);
}

TEST_CASE("DISP16 to disparities reads like the KITTI PNG", "[eval]") {
  const std::vector<std::uint16_t> w = {kDispInvalid, 0, 16 * 5, 16 * 5 + 8};
  const Image<float> d = disparity_of(w, 4, 1);
  CHECK(d.px[0] < 0);
  CHECK(d.px[1] < 0);  // d = 0 is PNG value 0 = invalid
  CHECK(d.px[2] == 5.f);
  CHECK(d.px[3] == 5.5f);
  const Image<std::uint16_t> k = kitti_from_disp16(w, 4, 1);
  CHECK(k.px == std::vector<std::uint16_t>{0, 0, 256 * 5, 256 * 5 + 128});
}

TEST_CASE("ground truth formats: 16-bit KITTI, 8-bit with scale, PFM", "[eval][io]") {
  TempDir tmp;
  Image<std::uint16_t> k(3, 2, 0);
  k.px = {0, 256, 512 + 64, 1024, 2560, 65535};
  write_png16((tmp.path / "k.png").string(), k);
  const Image<float> gk = read_ground_truth((tmp.path / "k.png").string(), 0);
  CHECK(gk.at(0, 0) == 0.f);
  CHECK(gk.at(1, 0) == 1.f);
  CHECK(gk.at(2, 0) == 2.25f);
  CHECK(gk.at(1, 1) == 10.f);

  ImageU8 m(2, 1);
  m.px = {80, 224};
  write_gray((tmp.path / "m.png").string(), m);
  const Image<float> gm = read_ground_truth((tmp.path / "m.png").string(), 16);
  CHECK(gm.at(0, 0) == 5.f);
  CHECK(gm.at(1, 0) == 14.f);

  // PFM: little-endian (negative scale), rows stored bottom to top, inf = unknown.
  {
    std::ofstream f(tmp.path / "g.pfm", std::ios::binary);
    f << "Pf\n2 2\n-1.0\n";
    const float rows[4] = {3.5f, INFINITY, 1.0f, 2.0f};  // bottom row first
    f.write(reinterpret_cast<const char*>(rows), sizeof rows);
  }
  const Image<float> gp = read_ground_truth((tmp.path / "g.pfm").string(), 0);
  CHECK(gp.at(0, 0) == 1.f);
  CHECK(gp.at(1, 0) == 2.f);
  CHECK(gp.at(0, 1) == 3.5f);
  CHECK(gp.at(1, 1) == 0.f);

  {
    std::ofstream f(tmp.path / "short.pfm", std::ios::binary);
    f << "Pf\n4 4\n-1.0\nxx";
  }
  REQUIRE_THROWS_WITH(read_ground_truth((tmp.path / "short.pfm").string(), 0), Catch::Contains("truncated"));
  REQUIRE_THROWS_WITH(read_ground_truth((tmp.path / "none.png").string(), 0), Catch::Contains("no such file"));
}

TEST_CASE("GT rescaling scales disparities and keeps unknowns", "[eval][io]") {
  Image<float> gt(4, 2, 0.f);
  gt.px = {10, 10, 0, 0, 20, 20, 30, 30};
  const Image<float> half = rescale_ground_truth(gt, 2, 1, 0.5);
  REQUIRE(half.width == 2);
  CHECK(half.at(0, 0) == 10.f);  // source (1, 1) = 20, halved
  CHECK(half.at(1, 0) == 15.f);
}

TEST_CASE("sparse PNG round trip and range check", "[io]") {
  TempDir tmp;
  SparseMap s(3, 1, kNone);
  s.px = {kNone, 0, 255};
  write_png16((tmp.path / "s.png").string(), png_from_sparse(s));
  CHECK(read_sparse_png((tmp.path / "s.png").string(), 3, 1) == s);
  REQUIRE_THROWS_WITH(read_sparse_png((tmp.path / "s.png").string(), 4, 1), Catch::Contains("expected 4x1"));
  Image<std::uint16_t> bad(1, 1, 300);
  write_png16((tmp.path / "b.png").string(), bad);
  REQUIRE_THROWS_WITH(read_sparse_png((tmp.path / "b.png").string(), 1, 1), Catch::Contains("above 256"));
}

TEST_CASE("writes are atomic: a failed write leaves no file", "[io]") {
  TempDir tmp;
  const fs::path target = tmp.path / "missing-dir" / "x.png";
  REQUIRE_THROWS_AS(write_png16(target.string(), Image<std::uint16_t>(2, 2, 1)), FileError);
  CHECK_FALSE(fs::exists(target));
  CHECK_FALSE(fs::exists(tmp.path / "missing-dir"));
}
