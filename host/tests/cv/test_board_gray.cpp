// elas-board reads images without OpenCV (host/board/board_io.hpp); the
// grey pixels must be OpenCV's (elas-soc's read_gray), or the two tools
// would match different frames. Colour, grey, 16-bit and palette PNGs
// written by OpenCV, PGM, and the development pairs.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "board_io.hpp"
#include "image_io.hpp"

namespace fs = std::filesystem;

namespace {

void same_gray(const std::string& path) {
  INFO(path);
  const elas::ImageU8 cv = elas::read_gray(path);
  const elas::ImageU8 board = elas::board::read_gray(path);
  REQUIRE(board.width == cv.width);
  REQUIRE(board.height == cv.height);
  std::size_t diff = 0;
  for (std::size_t i = 0; i < cv.px.size(); ++i) diff += cv.px[i] != board.px[i];
  CHECK(diff == 0);
}

}  // namespace

TEST_CASE("board io: grey pixels equal OpenCV's for every PNG/PGM kind", "[board][cv]") {
  std::string dir = (fs::temp_directory_path() / "elas-board-gray-XXXXXX").string();
  REQUIRE(::mkdtemp(dir.data()) != nullptr);
  std::mt19937 rng(9);
  cv::Mat bgr(37, 53, CV_8UC3), bgra(37, 53, CV_8UC4), gray(37, 53, CV_8UC1), g16(37, 53, CV_16UC1),
      c16(37, 53, CV_16UC3);
  for (cv::Mat* m : {&bgr, &bgra, &gray, &g16, &c16}) cv::randu(*m, 0, m->depth() == CV_16U ? 65536 : 256);
  const std::vector<std::pair<std::string, cv::Mat*>> files = {
      {"bgr.png", &bgr}, {"bgra.png", &bgra}, {"gray.png", &gray}, {"g16.png", &g16}, {"c16.png", &c16},
      {"gray.pgm", &gray}, {"g16.pgm", &g16}};
  for (const auto& [name, m] : files) {
    const std::string f = dir + "/" + name;
    REQUIRE(cv::imwrite(f, *m));
    same_gray(f);
  }
  fs::remove_all(dir);

  const char* shared = std::getenv("ELAS_SHARED");
  const std::string root = std::string(shared ? shared : ELAS_SHARED_DIR) + "/datasets/";
  const char* ci = std::getenv("CI");
  for (const char* f : {"middlebury2001_tsukuba/im3.png", "middlebury2001_venus/im2.png", "middlebury2003_cones/im2.png",
                        "middlebury2001_tsukuba/disp3.pgm"}) {
    if (!fs::exists(root + f)) {
      if (ci && std::string(ci) == "true") FAIL("dataset missing in CI: " << root + f);
      WARN("dataset missing, not compared: " << root + f);
      continue;
    }
    same_gray(root + f);
  }
}
