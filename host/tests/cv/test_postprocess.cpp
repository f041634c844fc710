// Host post-processing (speckle removal, gap interpolation, background fill)
// and the dataset evaluation's pieces (layouts, manifest, D from the GT, mean).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "elas/dense.hpp"
#include "eval_set.hpp"
#include "image_io.hpp"
#include "postprocess.hpp"

using namespace elas;
namespace fs = std::filesystem;

namespace {
constexpr std::uint16_t n = kDispInvalid;

struct TempDir {
  fs::path path;
  TempDir() {
    char tmpl[] = "/tmp/elas-pp-XXXXXX";
    path = mkdtemp(tmpl);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  void touch(const std::string& rel) const {
    fs::create_directories((path / rel).parent_path());
    std::ofstream(path / rel) << "x";
  }
};
}  // namespace

TEST_CASE("speckles: small regions within DIFF become invalid, large ones stay", "[post]") {
  // 8 x 3: a 2-pixel island of 40 inside a field of 100; 100 region is 20 pixels.
  std::vector<std::uint16_t> d(24, 100 * 16);
  d[9] = d[10] = 40 * 16;
  d[23] = n;
  SECTION("size 2 removes the island") {
    remove_speckles(d, 8, 3, 2, 1.0);
    CHECK(d[9] == n);
    CHECK(d[10] == n);
    CHECK(d[0] == 100 * 16);
    CHECK(d[23] == n);
  }
  SECTION("size 1 keeps it") {
    remove_speckles(d, 8, 3, 1, 1.0);
    CHECK(d[9] == 40 * 16);
  }
  SECTION("DIFF joins the island to the field: one large region") {
    remove_speckles(d, 8, 3, 2, 60.0);
    CHECK(d[9] == 40 * 16);
  }
  SECTION("fractions: neighbours within DIFF = 1 px are connected (16 sixteenths)") {
    std::vector<std::uint16_t> e = {16 * 5, 16 * 5 + 16, 16 * 5 + 33, n};
    remove_speckles(e, 4, 1, 2, 1.0);
    CHECK(e[0] == n);  // {5, 6} is a region of 2
    CHECK(e[1] == n);
    CHECK(e[2] == n);  // 7.06 is 1.06 px from 6: a region of 1
  }
  SECTION("size 0 is off") {
    const auto before = d;
    remove_speckles(d, 8, 3, 0, 1.0);
    CHECK(d == before);
  }
}

TEST_CASE("gap interpolation: mean across small steps, background across large ones", "[post]") {
  // one row: gaps of 1 (160 | 176: mean 168), 2 (160 | 320: the smaller),
  // 4 (too wide for N = 3), and open row ends.
  std::vector<std::uint16_t> r = {n, 160, n, 176, n, n, 320, n, n, n, n, 320, n};
  std::vector<std::uint16_t> a = r;
  interpolate_gaps(a, 13, 1, 3);
  CHECK(a == std::vector<std::uint16_t>{n, 160, 168, 176, 176, 176, 320, n, n, n, n, 320, n});
  std::vector<std::uint16_t> b = r;
  interpolate_gaps(b, 13, 1, 0);
  CHECK(b == r);
  // columns after rows: a 1 x 3 column with a hole
  std::vector<std::uint16_t> c = {32, n, 48};
  interpolate_gaps(c, 1, 3, 1);
  CHECK(c == std::vector<std::uint16_t>{32, 40, 48});
}

TEST_CASE("background fill: every pixel gets a value, an empty frame stays empty", "[post]") {
  std::vector<std::uint16_t> d = {n, 160, n, n, 96, n};
  fill_background(d, 6, 1);
  CHECK(d == std::vector<std::uint16_t>{160, 160, 96, 96, 96, 96});
  std::vector<std::uint16_t> e(4, n);
  fill_background(e, 2, 2);
  CHECK(e == std::vector<std::uint16_t>(4, n));
}

TEST_CASE("eval-set: D from the ground truth is the next multiple of 16 above it", "[evalset]") {
  CHECK(gt_disparities(14) == 16);
  CHECK(gt_disparities(15.9) == 16);
  CHECK(gt_disparities(16) == 32);
  CHECK(gt_disparities(19.75) == 32);
  CHECK(gt_disparities(55) == 64);
  CHECK(gt_disparities(0) == 16);
  CHECK(gt_disparities(300) == 256);
}

TEST_CASE("eval-set: layouts and manifests", "[evalset]") {
  TempDir t;
  SECTION("manifest: paths relative to DIR, comments, D auto") {
    std::ofstream(t.path / "m.txt") << "# pairs\n\none a/l.png a/r.png a/g.png 4 64  # trailing\ntwo l r g 1 auto\n";
    const auto p = discover_pairs(t.path.string(), (t.path / "m.txt").string(), 0);
    REQUIRE(p.size() == 2);
    CHECK(p[0].name == "one");
    CHECK(p[0].left == (t.path / "a/l.png").string());
    CHECK(p[0].gt_scale == 4);
    CHECK(p[0].disparities == 64);
    CHECK(p[1].disparities == 0);
  }
  SECTION("manifest errors name file and line") {
    std::ofstream(t.path / "m.txt") << "one l r g 4 64\ntwo l r g x 64\n";
    CHECK_THROWS_WITH(discover_pairs(t.path.string(), (t.path / "m.txt").string(), 0),
                      Catch::Contains("m.txt:2: GT_SCALE 'x'"));
    std::ofstream(t.path / "d.txt") << "one l r g 4 300\n";
    CHECK_THROWS_WITH(discover_pairs(t.path.string(), (t.path / "d.txt").string(), 0),
                      Catch::Contains("d.txt:1: D '300'"));
    std::ofstream(t.path / "e.txt") << "# nothing\n";
    CHECK_THROWS_WITH(discover_pairs(t.path.string(), (t.path / "e.txt").string(), 0),
                      Catch::Contains("names no pair"));
  }
  SECTION("pairs.txt in DIR wins over the folders") {
    t.touch("x/im2.png");
    std::ofstream(t.path / "pairs.txt") << "p l r g 2 32\n";
    const auto p = discover_pairs(t.path.string(), "", 0);
    REQUIRE(p.size() == 1);
    CHECK(p[0].name == "p");
  }
  SECTION("KITTI: every disp_noc_0 file with both images, sorted") {
    for (const char* f : {"000001_10.png", "000000_10.png", "000002_10.png"}) t.touch(std::string("disp_noc_0/") + f);
    for (const char* f : {"000000_10.png", "000001_10.png"}) {
      t.touch(std::string("image_2/") + f);
      t.touch(std::string("image_3/") + f);
    }
    const auto p = discover_pairs(t.path.string(), "", 0);
    REQUIRE(p.size() == 2);
    CHECK(p[0].name == "000000_10");
    CHECK(p[1].name == "000001_10");
    CHECK(p[0].gt_scale == 256);
    CHECK(p[0].right == (t.path / "image_3/000000_10.png").string());
  }
  SECTION("Middlebury: imK / next imJ / dispK per folder, needs the GT scale") {
    for (const char* f : {"tsukuba/im3.png", "tsukuba/im4.png", "tsukuba/im5.png", "tsukuba/disp3.pgm",
                          "cones/im2.png", "cones/im6.png", "cones/disp2.png", "cones/disp6.png", "empty/im2.png"})
      t.touch(f);
    CHECK_THROWS_WITH(discover_pairs(t.path.string(), "", 0), Catch::Contains("--gt-scale"));
    const auto p = discover_pairs(t.path.string(), "", 4);
    REQUIRE(p.size() == 2);
    CHECK(p[0].name == "cones");
    CHECK(p[0].left == (t.path / "cones/im2.png").string());
    CHECK(p[0].right == (t.path / "cones/im6.png").string());
    CHECK(p[0].gt == (t.path / "cones/disp2.png").string());
    CHECK(p[1].right == (t.path / "tsukuba/im4.png").string());
    CHECK(p[1].gt == (t.path / "tsukuba/disp3.pgm").string());
  }
  SECTION("nothing found / no directory") {
    CHECK_THROWS_WITH(discover_pairs(t.path.string(), "", 4), Catch::Contains("no pairs found"));
    CHECK_THROWS_WITH(discover_pairs((t.path / "nope").string(), "", 4), Catch::Contains("no such directory"));
  }
}

TEST_CASE("eval-set: workers, progress, failures and the mean", "[evalset]") {
  std::vector<EvalPair> pairs;
  for (int i = 0; i < 5; ++i) pairs.push_back({"p" + std::to_string(i), "", "", "", 1, 16 + i});
  auto fn = [](const EvalPair& p) {
    if (p.name == "p3") throw std::runtime_error("broken");
    PairOutcome o;
    o.disparities = p.disparities;
    o.eval.pixels = o.eval.estimates = 100;
    o.eval.gt_pixels = o.eval.gt_with_estimate = 10;
    o.eval.bad_interpolated = o.eval.bad_estimated = p.disparities - 16;  // 0, 1, 2, -, 4 of 10
    return o;
  };
  for (int threads : {1, 3}) {
    std::ostringstream progress;
    const auto out = run_pairs(pairs, threads, fn, progress, false);
    REQUIRE(out.size() == 5);
    for (int i = 0; i < 5; ++i) CHECK(out[static_cast<std::size_t>(i)].disparities == (i == 3 ? 0 : 16 + i));
    CHECK(out[3].error == "broken");
    CHECK(progress.str().find("5/5") != std::string::npos);
    const EvalMean m = mean_of(out);
    CHECK(m.pairs == 4);
    CHECK(m.interpolated == Approx((0 + 10 + 20 + 40) / 4.0));
    CHECK(m.density == Approx(100));
    const std::string table = table_text(pairs, out);
    CHECK(table.find("p3 ") != std::string::npos);
    CHECK(table.find("failed: broken") != std::string::npos);
    CHECK(table.find("mean (4)") != std::string::npos);
    CHECK(csv_text(pairs, out).find("\nmean,") != std::string::npos);
  }
}
