#include "board_io.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

namespace elas::board {
namespace fs = std::filesystem;
namespace {

// cv::cvtColor(BGR2GRAY) on 8-bit samples: weights 0.299 / 0.587 / 0.114
// in 15-bit fixed point summing to 1 << 15, rounded (OpenCV 4's RY15,
// GY15, BY15 with gray_shift 15; the 14-bit yuv weights differ by one
// grey level on some pixels).
std::uint8_t gray_of(unsigned r, unsigned g, unsigned b) {
  return static_cast<std::uint8_t>((r * 9798u + g * 19235u + b * 3735u + (1u << 14)) >> 15);
}

// 16-bit sample -> 8 bits as Mat::convertTo(CV_8U, 1 / 257.0): rounded to
// nearest, ties to even (cvRound).
std::uint8_t to8(unsigned v) {
  return static_cast<std::uint8_t>(std::clamp(std::lrint(static_cast<double>(v) / 257.0), 0L, 255L));
}

void require_readable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw FileError(path + ": is a directory, not an image");
}

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through a callback that must not return: the
// message is kept and control jumps back to the setjmp in the caller.
struct PngError {
  char message[256] = "";
};
[[noreturn]] void on_png_error(png_structp png, png_const_charp msg) {
  auto* e = static_cast<PngError*>(png_get_error_ptr(png));
  std::snprintf(e->message, sizeof e->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_png_warning(png_structp, png_const_charp) {}

bool little_endian() {
  const std::uint16_t one = 1;
  return *reinterpret_cast<const std::uint8_t*>(&one) == 1;
}

// Decodes into 8- or 16-bit samples (native order), 1..4 channels, alpha
// dropped (BGRA2GRAY ignores it). Returns false on a libpng error.
bool decode_png(std::FILE* f, PngError& err, int& w, int& h, int& depth, int& channels, std::vector<std::uint8_t>& data) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    return false;
  }
  png_init_io(png, f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int type = png_get_color_type(png, info);
  if (type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (type & PNG_COLOR_MASK_ALPHA) png_set_strip_alpha(png);
  if (png_get_bit_depth(png, info) == 16 && little_endian()) png_set_swap(png);
  png_read_update_info(png, info);
  w = static_cast<int>(png_get_image_width(png, info));
  h = static_cast<int>(png_get_image_height(png, info));
  depth = png_get_bit_depth(png, info);
  channels = png_get_channels(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  data.resize(row_bytes * static_cast<std::size_t>(h));
  rows.resize(static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y) rows[static_cast<std::size_t>(y)] = data.data() + row_bytes * static_cast<std::size_t>(y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return true;
}

ImageU8 read_png_gray(const std::string& path, std::FILE* f) {
  PngError err;
  int w = 0, h = 0, depth = 0, channels = 0;
  std::vector<std::uint8_t> data;
  if (!decode_png(f, err, w, h, depth, channels, data))
    throw FileError(path + ": not a readable PNG (" + (err.message[0] ? err.message : "out of memory") + ")");
  if (w <= 0 || h <= 0 || (channels != 1 && channels != 3) || (depth != 8 && depth != 16))
    throw FileError(path + ": unsupported PNG layout (" + std::to_string(channels) + " channels, " +
                    std::to_string(depth) + " bits)");
  ImageU8 img(w, h);
  const std::size_t n = static_cast<std::size_t>(w) * h;
  for (std::size_t i = 0; i < n; ++i) {
    unsigned s[3];
    for (int c = 0; c < channels; ++c) {
      const std::size_t k = i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c);
      if (depth == 16) {
        std::uint16_t v;
        std::memcpy(&v, data.data() + 2 * k, 2);
        s[c] = to8(v);
      } else {
        s[c] = data[k];
      }
    }
    img.px[i] = channels == 1 ? static_cast<std::uint8_t>(s[0]) : gray_of(s[0], s[1], s[2]);
  }
  return img;
}

// Binary PGM, strictly: "P5", width, height, maxval (255 or 65535) as
// decimal fields separated by whitespace (comments from '#' to the end of
// a line), one whitespace byte, then exactly width * height samples.
ImageU8 read_pgm(const std::string& path, std::FILE* f) {
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  std::fseek(f, 0, SEEK_SET);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(std::max(0L, size)));
  if (size <= 0 || std::fread(bytes.data(), 1, bytes.size(), f) != bytes.size())
    throw FileError(path + ": cannot read");
  std::size_t pos = 2;
  auto bad = [&](const std::string& why) { return FileError(path + ": not a binary PGM: " + why); };
  auto field = [&](const char* what) {
    for (;;) {
      while (pos < bytes.size() && std::isspace(bytes[pos])) ++pos;
      if (pos < bytes.size() && bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
        continue;
      }
      break;
    }
    if (pos >= bytes.size() || !std::isdigit(bytes[pos])) throw bad(std::string("no ") + what + " in the header");
    long v = 0;
    while (pos < bytes.size() && std::isdigit(bytes[pos])) {
      v = v * 10 + (bytes[pos++] - '0');
      if (v > 1 << 20) throw bad(std::string(what) + " too large");
    }
    return static_cast<int>(v);
  };
  const int w = field("width"), h = field("height"), maxval = field("maxval");
  if (w <= 0 || h <= 0) throw bad("width and height must be positive");
  if (maxval != 255 && maxval != 65535) throw bad("maxval " + std::to_string(maxval) + " (255 or 65535 accepted)");
  if (pos >= bytes.size() || !std::isspace(bytes[pos])) throw bad("no whitespace after maxval");
  ++pos;
  const std::size_t bps = maxval == 255 ? 1 : 2;
  const std::size_t want = static_cast<std::size_t>(w) * h * bps;
  if (bytes.size() - pos != want)
    throw bad(std::to_string(bytes.size() - pos) + " bytes of samples, " + std::to_string(w) + "x" +
              std::to_string(h) + " needs " + std::to_string(want));
  ImageU8 img(w, h);
  for (std::size_t i = 0; i < img.px.size(); ++i)
    img.px[i] = bps == 1 ? bytes[pos + i] : to8((bytes[pos + 2 * i] << 8) | bytes[pos + 2 * i + 1]);  // big-endian
  return img;
}

void append_bytes(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void flush_nothing(png_structp) {}

bool encode_png16(std::string& out, PngError& err, const Image<std::uint16_t>& img) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, on_png_error, on_png_warning);
  if (!png) return false;
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint16_t> row;
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, info ? &info : nullptr);
    return false;
  }
  png_set_write_fn(png, &out, append_bytes, flush_nothing);
  png_set_IHDR(png, info, static_cast<png_uint_32>(img.width), static_cast<png_uint_32>(img.height), 16,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (little_endian()) png_set_swap(png);
  row.resize(static_cast<std::size_t>(img.width));
  for (int y = 0; y < img.height; ++y) {
    std::memcpy(row.data(), img.px.data() + static_cast<std::size_t>(y) * img.width, 2 * row.size());
    png_write_row(png, reinterpret_cast<png_bytep>(row.data()));
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

ImageU8 read_gray(const std::string& path) {
  require_readable(path);
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path + ": cannot open for reading (" + std::strerror(errno) + ")");
  std::uint8_t sig[8] = {};
  const std::size_t got = std::fread(sig, 1, sizeof sig, f.get());
  if (got == sizeof sig && png_sig_cmp(sig, 0, sizeof sig) == 0) return read_png_gray(path, f.get());
  if (got >= 2 && sig[0] == 'P' && sig[1] == '5') return read_pgm(path, f.get());
  throw FileError(path + ": neither a PNG nor a binary PGM (P5) image");
}

void write_png16(const std::string& path, const Image<std::uint16_t>& img) {
  std::string bytes;
  PngError err;
  if (!encode_png16(bytes, err, img)) throw FileError(path + ": PNG encoding failed (" + err.message + ")");
  write_file_atomic(path, bytes);
}

Image<std::uint16_t> read_png16(const std::string& path) {
  require_readable(path);
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw FileError(path + ": cannot open for reading");
  std::uint8_t sig[8] = {};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0) throw FileError(path + ": not a PNG");
  PngError err;
  int w = 0, h = 0, depth = 0, channels = 0;
  std::vector<std::uint8_t> data;
  if (!decode_png(f.get(), err, w, h, depth, channels, data)) throw FileError(path + ": " + err.message);
  if (depth != 16 || channels != 1) throw FileError(path + ": not a 16-bit grey PNG");
  Image<std::uint16_t> img(w, h, 0);
  std::memcpy(img.px.data(), data.data(), 2 * img.px.size());
  return img;
}

std::vector<SequenceFrame> list_kitti_sequence(const std::string& dir) {
  const fs::path left = fs::path(dir) / "image_2", right = fs::path(dir) / "image_3";
  std::error_code ec;
  for (const auto& d : {left, right})
    if (!fs::is_directory(d, ec))
      throw FileError(d.string() + ": no such directory (a KITTI sequence has image_2/ and image_3/)");
  std::vector<SequenceFrame> frames;
  for (const auto& e : fs::directory_iterator(left)) {
    const std::string ext = e.path().extension().string();
    if (!e.is_regular_file() || (ext != ".png" && ext != ".pgm")) continue;
    const std::string name = e.path().filename().string();
    const fs::path r = right / name;
    if (!fs::is_regular_file(r, ec)) throw FileError(r.string() + ": missing (the right image of " + e.path().string() + ")");
    frames.push_back({e.path().stem().string(), e.path().string(), r.string()});
  }
  if (frames.empty()) throw FileError(left.string() + ": no .png or .pgm images");
  std::sort(frames.begin(), frames.end(), [](const SequenceFrame& a, const SequenceFrame& b) { return a.left < b.left; });
  return frames;
}

}  // namespace elas::board
