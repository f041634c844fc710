// The board tool's file formats without OpenCV: the strict PGM reader,
// PNG grey conversion (the weights of cv::cvtColor; host/tests/cv checks
// the same files against OpenCV itself), 16-bit PNG output, the KITTI
// sequence layout.
#include <catch2/catch.hpp>
#include <png.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "board_io.hpp"

namespace fs = std::filesystem;
using elas::board::FileError;
using Catch::Matchers::Contains;

namespace {

struct TempDir {
  TempDir() {
    std::string t = (fs::temp_directory_path() / "elas-board-io-XXXXXX").string();
    REQUIRE(::mkdtemp(t.data()) != nullptr);
    path = t;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& f) const { return (fs::path(path) / f).string(); }
  std::string path;
};

void write_bytes(const std::string& f, const std::string& bytes) {
  std::ofstream o(f, std::ios::binary);
  o << bytes;
}

std::string error_of(const std::string& path) {
  try {
    elas::board::read_gray(path);
  } catch (const FileError& e) {
    return e.what();
  }
  return "read";
}

// An RGB(A) PNG through libpng's simplified API (the test's own writer).
void write_rgb_png(const std::string& f, int w, int h, const std::vector<std::uint8_t>& px, bool alpha) {
  png_image img{};
  img.version = PNG_IMAGE_VERSION;
  img.width = static_cast<png_uint_32>(w);
  img.height = static_cast<png_uint_32>(h);
  img.format = alpha ? PNG_FORMAT_RGBA : PNG_FORMAT_RGB;
  REQUIRE(png_image_write_to_file(&img, f.c_str(), 0, px.data(), 0, nullptr) != 0);
}

}  // namespace

TEST_CASE("board io: binary PGM, strictly", "[board]") {
  TempDir d;
  write_bytes(d / "a.pgm", std::string("P5\n# a comment\n3 2\n255\n") + std::string("\x01\x02\x03\x04\x05\xff", 6));
  const elas::ImageU8 a = elas::board::read_gray(d / "a.pgm");
  REQUIRE(a.width == 3);
  REQUIRE(a.height == 2);
  CHECK(a.px == std::vector<std::uint8_t>{1, 2, 3, 4, 5, 255});
  // 16-bit samples, big-endian, to 8 bits by / 257 rounded.
  write_bytes(d / "b.pgm", std::string("P5 2 1 65535\n") + std::string("\x01\x00\xff\xff", 4));
  CHECK(elas::board::read_gray(d / "b.pgm").px == std::vector<std::uint8_t>{1, 255});
  write_bytes(d / "ascii.pgm", "P2\n3 2\n255\n1 2 3 4 5 6\n");
  CHECK_THAT(error_of(d / "ascii.pgm"), Contains("neither a PNG nor a binary PGM"));
  write_bytes(d / "max.pgm", std::string("P5\n3 2\n100\n") + std::string(6, '\x01'));
  CHECK_THAT(error_of(d / "max.pgm"), Contains("maxval 100 (255 or 65535 accepted)"));
  write_bytes(d / "short.pgm", std::string("P5\n3 2\n255\n") + std::string(5, '\x01'));
  CHECK_THAT(error_of(d / "short.pgm"), Contains("5 bytes of samples, 3x2 needs 6"));
  write_bytes(d / "long.pgm", std::string("P5\n3 2\n255\n") + std::string(7, '\x01'));
  CHECK_THAT(error_of(d / "long.pgm"), Contains("7 bytes of samples"));
  write_bytes(d / "nohdr.pgm", "P5\n3\n");
  CHECK_THAT(error_of(d / "nohdr.pgm"), Contains("no height in the header"));
  CHECK_THAT(error_of(d / "missing.pgm"), Contains("missing.pgm: no such file"));
  CHECK_THAT(error_of(d.path), Contains("is a directory"));
  write_bytes(d / "junk.png", "\x89PNG\r\n\x1a\n garbage");
  CHECK_THAT(error_of(d / "junk.png"), Contains("junk.png: not a readable PNG"));
}

TEST_CASE("board io: colour PNG to grey with cvtColor's weights, alpha ignored", "[board]") {
  TempDir d;
  std::mt19937 rng(3);
  const int w = 17, h = 9;
  std::vector<std::uint8_t> rgb(3 * w * h), rgba(4 * w * h);
  for (int i = 0; i < w * h; ++i)
    for (int c = 0; c < 4; ++c) {
      const auto v = static_cast<std::uint8_t>(rng());
      if (c < 3) rgb[3 * i + c] = v;
      rgba[4 * i + c] = c < 3 ? rgb[3 * i + c] : static_cast<std::uint8_t>(rng());
    }
  // Pixels where OpenCV's 14-bit YUV weights would give one grey level more
  // than cvtColor's 15-bit grey weights (R, G, B).
  const std::uint8_t differ[2][3] = {{0, 5, 119}, {0, 50, 168}};
  for (int i = 0; i < 2; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c] = differ[i][c];
  write_rgb_png(d / "rgb.png", w, h, rgb, false);
  write_rgb_png(d / "rgba.png", w, h, rgba, true);
  const elas::ImageU8 g = elas::board::read_gray(d / "rgb.png");
  const elas::ImageU8 ga = elas::board::read_gray(d / "rgba.png");
  for (int i = 0; i < w * h; ++i) {
    const unsigned r = rgb[3 * i], gr = rgb[3 * i + 1], b = rgb[3 * i + 2];
    CHECK(g.px[i] == ((r * 9798 + gr * 19235 + b * 3735 + 16384) >> 15));
  }
  CHECK(g.px[0] == 16);
  CHECK(g.px[1] == 48);
  CHECK(ga.px == g.px);
}

TEST_CASE("board io: 16-bit PNG written atomically and read back", "[board]") {
  TempDir d;
  elas::Image<std::uint16_t> img(5, 3, 0);
  for (std::size_t i = 0; i < img.px.size(); ++i) img.px[i] = static_cast<std::uint16_t>(i * 4111);
  elas::board::write_png16(d / "d.png", img);
  const auto back = elas::board::read_png16(d / "d.png");
  CHECK(back.width == 5);
  CHECK(back.px == img.px);
  // As an input image: 16 bits to 8 by / 257, rounded.
  const elas::ImageU8 g = elas::board::read_gray(d / "d.png");
  for (std::size_t i = 0; i < img.px.size(); ++i) CHECK(g.px[i] == static_cast<int>(std::lrint(img.px[i] / 257.0)));
  CHECK_THROWS_AS(elas::board::write_png16(d / "no/such/dir/x.png", img), FileError);
  CHECK_FALSE(fs::exists(d / "no/such/dir/x.png"));
  for (const auto& e : fs::directory_iterator(d.path)) CHECK(e.path().filename().string().rfind(".tmp-", 0) != 0);
}

TEST_CASE("board io: the KITTI sequence layout", "[board]") {
  TempDir d;
  fs::create_directories(d / "seq/image_2");
  fs::create_directories(d / "seq/image_3");
  for (const char* n : {"000002.png", "000000.png", "000001.pgm"}) {
    write_bytes(d / (std::string("seq/image_2/") + n), "x");
    write_bytes(d / (std::string("seq/image_3/") + n), "x");
  }
  write_bytes(d / "seq/image_2/notes.txt", "ignored");
  const auto f = elas::board::list_kitti_sequence(d / "seq");
  REQUIRE(f.size() == 3);
  CHECK(f[0].name == "000000");
  CHECK(f[1].name == "000001");
  CHECK(f[2].right == d / "seq/image_3/000002.png");
  write_bytes(d / "seq/image_2/000003.png", "x");
  CHECK_THROWS_WITH(elas::board::list_kitti_sequence(d / "seq"), Contains("image_3/000003.png: missing"));
  CHECK_THROWS_WITH(elas::board::list_kitti_sequence(d / "seq/image_2"), Contains("image_2/image_2: no such directory"));
}
