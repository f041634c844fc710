#include "image_io.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "elas/dense.hpp"

namespace elas {
namespace fs = std::filesystem;

namespace {

void require_readable(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw FileError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw FileError(path + ": is a directory, not an image");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw FileError(path + ": cannot open for reading");
}

cv::Mat read_any(const std::string& path, int flags) {
  require_readable(path);
  cv::Mat m;
  try {
    m = cv::imread(path, flags);
  } catch (const cv::Exception& e) {
    throw FileError(path + ": cannot decode image (" + e.what() + ")");
  }
  if (m.empty()) throw FileError(path + ": not a readable image (unknown format or corrupt)");
  return m;
}

Image<float> read_pfm(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string magic;
  int w = 0, h = 0;
  double scale = 0;
  f >> magic >> w >> h >> scale;
  if (!f || magic != "Pf" || w <= 0 || h <= 0) throw FileError(path + ": not a grey PFM file (header 'Pf W H scale')");
  f.get();
  std::vector<float> data(static_cast<std::size_t>(w) * h);
  f.read(reinterpret_cast<char*>(data.data()), static_cast<std::streamsize>(data.size() * sizeof(float)));
  if (!f) throw FileError(path + ": PFM file is truncated");
  const bool little = scale < 0;
  const bool host_little = [] {
    const std::uint16_t one = 1;
    return *reinterpret_cast<const std::uint8_t*>(&one) == 1;
  }();
  if (little != host_little)
    for (float& v : data) {
      auto* b = reinterpret_cast<std::uint8_t*>(&v);
      std::swap(b[0], b[3]);
      std::swap(b[1], b[2]);
    }
  Image<float> gt(w, h, 0.f);
  for (int y = 0; y < h; ++y)  // PFM rows are stored bottom to top
    for (int x = 0; x < w; ++x) {
      const float v = data[static_cast<std::size_t>(h - 1 - y) * w + x];
      gt.at(x, y) = std::isfinite(v) && v > 0 ? v : 0.f;
    }
  return gt;
}

void write_encoded(const std::string& path, const cv::Mat& m) {
  std::vector<std::uint8_t> buf;
  try {
    if (!cv::imencode(".png", m, buf)) throw FileError(path + ": PNG encoding failed");
  } catch (const cv::Exception& e) {
    throw FileError(path + ": PNG encoding failed (" + e.what() + ")");
  }
  write_file_atomic(path, std::string(buf.begin(), buf.end()));
}

}  // namespace

ImageU8 read_gray(const std::string& path) {
  // Decode as colour and convert with cvtColor: IMREAD_GRAYSCALE lets some
  // codecs (libpng, libjpeg) convert with their own rounding, so the same
  // file would give different grey values by format.
  cv::Mat m = read_any(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_ANYCOLOR);
  if (m.depth() == CV_16U) m.convertTo(m, CV_8U, 1.0 / 257.0);
  if (m.depth() != CV_8U) m.convertTo(m, CV_8U);
  if (m.channels() == 3) cv::cvtColor(m, m, cv::COLOR_BGR2GRAY);
  else if (m.channels() == 4) cv::cvtColor(m, m, cv::COLOR_BGRA2GRAY);
  ImageU8 img(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) std::memcpy(img.row(y), m.ptr<std::uint8_t>(y), static_cast<std::size_t>(m.cols));
  return img;
}

ImageU8 rescale(const ImageU8& img, double scale) {
  if (!(scale > 0)) throw std::invalid_argument("scale must be > 0");
  if (scale == 1.0) return img;
  cv::Mat src(img.height, img.width, CV_8U, const_cast<std::uint8_t*>(img.px.data()));
  const int w = std::max(1, static_cast<int>(std::lround(img.width * scale)));
  const int h = std::max(1, static_cast<int>(std::lround(img.height * scale)));
  cv::Mat dst;
  cv::resize(src, dst, cv::Size(w, h), 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  ImageU8 out(w, h);
  for (int y = 0; y < h; ++y) std::memcpy(out.row(y), dst.ptr<std::uint8_t>(y), static_cast<std::size_t>(w));
  return out;
}

Image<float> read_ground_truth(const std::string& path, double gt_scale) {
  const std::string ext = fs::path(path).extension().string();
  if (ext == ".pfm" || ext == ".PFM") {
    require_readable(path);
    Image<float> gt = read_pfm(path);
    if (gt_scale > 0 && gt_scale != 1)
      for (float& v : gt.px) v = static_cast<float>(v / gt_scale);
    return gt;
  }
  cv::Mat m = read_any(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  double s = gt_scale;
  if (s <= 0) s = m.depth() == CV_16U ? 256.0 : 1.0;
  Image<float> gt(m.cols, m.rows, 0.f);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const double v = m.depth() == CV_16U ? m.at<std::uint16_t>(y, x) : m.at<std::uint8_t>(y, x);
      gt.at(x, y) = static_cast<float>(v / s);
    }
  return gt;
}

Image<float> rescale_ground_truth(const Image<float>& gt, int w, int h, double scale) {
  if (gt.width == w && gt.height == h && scale == 1.0) return gt;
  Image<float> out(w, h, 0.f);
  for (int y = 0; y < h; ++y) {
    const int sy = std::min(gt.height - 1, static_cast<int>((y + 0.5) * gt.height / h));
    for (int x = 0; x < w; ++x) {
      const int sx = std::min(gt.width - 1, static_cast<int>((x + 0.5) * gt.width / w));
      out.at(x, y) = static_cast<float>(gt.at(sx, sy) * scale);
    }
  }
  return out;
}

Image<float> read_kitti_disparity(const std::string& path) {
  cv::Mat m = read_any(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (m.depth() != CV_16U) throw FileError(path + ": a disparity map must be a 16-bit PNG (KITTI: 256 d, 0 = invalid)");
  Image<float> d(m.cols, m.rows, 0.f);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) d.at(x, y) = m.at<std::uint16_t>(y, x) / 256.f;
  return d;
}

void write_png16(const std::string& path, const Image<std::uint16_t>& img) {
  cv::Mat m(img.height, img.width, CV_16U, const_cast<std::uint16_t*>(img.px.data()));
  write_encoded(path, m);
}

void write_gray(const std::string& path, const ImageU8& img) {
  cv::Mat m(img.height, img.width, CV_8U, const_cast<std::uint8_t*>(img.px.data()));
  write_encoded(path, m);
}

Image<std::uint16_t> png_from_sparse(const SparseMap& m) {
  Image<std::uint16_t> img(m.width, m.height, 0);
  for (std::size_t i = 0; i < m.px.size(); ++i)
    if (m.px[i] != kNone) img.px[i] = static_cast<std::uint16_t>(m.px[i] + 1);
  return img;
}

SparseMap read_sparse_png(const std::string& path, int expect_w, int expect_h) {
  cv::Mat m = read_any(path, cv::IMREAD_ANYDEPTH | cv::IMREAD_GRAYSCALE);
  if (m.depth() != CV_16U) throw FileError(path + ": must be a 16-bit PNG (value d + 1, 0 = none)");
  if (m.cols != expect_w || m.rows != expect_h)
    throw FileError(path + ": is " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", expected " +
                    std::to_string(expect_w) + "x" + std::to_string(expect_h));
  SparseMap s(m.cols, m.rows, kNone);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const int v = m.at<std::uint16_t>(y, x);
      if (v > 256) throw FileError(path + ": value " + std::to_string(v) + " at (" + std::to_string(x) + ", " +
                                   std::to_string(y) + ") is above 256 (d + 1 with d <= 255)");
      s.at(x, y) = static_cast<std::int16_t>(v - 1);
    }
  return s;
}

void write_color(const std::string& path, const std::vector<std::uint16_t>& disp, int w, int h, int max_disp) {
  cv::Mat grey(h, w, CV_8U, cv::Scalar(0));
  cv::Mat valid(h, w, CV_8U, cv::Scalar(0));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::uint16_t v = disp[static_cast<std::size_t>(y) * w + x];
      if (v == kDispInvalid) continue;
      grey.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::min(255, v / 16 * 255 / std::max(1, max_disp - 1)));
      valid.at<std::uint8_t>(y, x) = 255;
    }
  cv::Mat colour;
  cv::applyColorMap(grey, colour, cv::COLORMAP_JET);
  colour.setTo(cv::Scalar(0, 0, 0), valid == 0);
  write_encoded(path, colour);
}


}  // namespace elas
