#include "elas/params.hpp"

#include <string>

namespace elas {
namespace {

void require_range(const char* name, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw ParamError(std::string(name) + " = " + std::to_string(v) + " is outside " + std::to_string(lo) + ".." +
                     std::to_string(hi));
}

void require_odd_window(const char* name, int w, int lo, int hi) {
  require_range(name, w, lo, hi);
  if (w % 2 == 0) throw ParamError(std::string(name) + " = " + std::to_string(w) + " must be odd");
}

}  // namespace

PenaltyTable default_penalties(int wd) {
  static constexpr int kR0[8] = {16, 11, 7, 3, 1, 0, 0, 0};
  PenaltyTable t;
  const int r0 = kR0[0] * wd * wd / 25;
  for (int i = 0; i < 8; ++i) t.pen[i] = r0 - kR0[i] * wd * wd / 25;
  t.pen_out = r0;
  return t;
}

void set_disparities(PipelineParams& p, int d) {
  p.synth.num_disp = d;
  p.support.disp_num = d;
  p.dense.disp_num = d;
}

void validate(const SynthParams& s) {
  require_range("max_width", s.max_width, 16, 4096);
  if (s.max_width & (s.max_width - 1)) throw ParamError("max_width = " + std::to_string(s.max_width) + " must be a power of two");
  require_range("max_height", s.max_height, 16, 4095);
  require_range("disparities (D)", s.num_disp, 16, 256);
  require_range("redun_dist_max", s.redun_dist_max, 0, 64);
  require_range("incon_win", s.incon_win, 0, 16);
  require_range("max_plane_radius", s.max_plane_radius, 0, 7);
}

void validate(const SupportParams& p, const SynthParams& s) {
  require_odd_window("support window", p.window, 3, 13);
  require_range("DISP_NUM (support)", p.disp_num, 16, s.num_disp);
  require_range("MIN_CANDIDATES", p.min_candidates, 2, s.num_disp);
  require_range("M2_EXCL", p.m2_excl, 0, 2);
  require_range("RATIO", p.ratio, 0, 255);
  require_range("SUPPORT_LR_THRESH", p.lr_thresh, 0, 255);
  require_range("INCON_THRESH", p.incon_thresh, 0, 255);
  require_range("MIN_SUPPORT", p.min_support, 0, (2 * s.incon_win + 1) * (2 * s.incon_win + 1));
  require_range("REDUN_DIST", p.redun_dist, 0, s.redun_dist_max);
  require_range("REDUN_THRESH", p.redun_thresh, 0, 255);
}

void validate(const DenseParams& p, const SynthParams& s) {
  require_odd_window("dense window", p.window, 3, 9);
  require_range("DISP_NUM (dense)", p.disp_num, 16, s.num_disp);
  require_range("GRID_SIZE", p.grid_size, 4, 64);
  require_range("PLANE_RADIUS", p.plane_radius, 0, s.max_plane_radius);
  for (int i = 0; i < 8; ++i) require_range(("PEN[" + std::to_string(i) + "]").c_str(), p.pen[i], 0, 255);
  require_range("PEN_OUT", p.pen_out, 0, 255);
  require_range("LR_THRESH", p.lr_thresh, 0, 255);
}

void validate(const HostParams& p) {
  require_range("subsample", p.subsample, 1, 1 << 20);
  require_range("support_max_points (H2 bound)", p.support_max_points, 0, 1 << 24);
  if (p.support_max_points == 1) throw ParamError("support_max_points (H2 bound) = 1 must be 0 (off) or at least 2");
  if (p.slope_min_den <= 0 || p.slope_max_den <= 0) throw ParamError("slope thresholds need positive denominators");
}

void validate(const PipelineParams& p) {
  validate(p.synth);
  validate(p.support, p.synth);
  validate(p.dense, p.synth);
  validate(p.host);
  if (p.threads < 0) throw ParamError("threads = " + std::to_string(p.threads) + " must be >= 0");
}

void validate_frame(int width, int height, const PipelineParams& p) {
  const int wmin = p.support.window > p.dense.window ? p.support.window : p.dense.window;
  if (width < wmin || height < wmin)
    throw ParamError("image " + std::to_string(width) + "x" + std::to_string(height) +
                     " is smaller than the largest window (" + std::to_string(wmin) + ")");
  if (width > p.synth.max_width || height > p.synth.max_height)
    throw ParamError("image " + std::to_string(width) + "x" + std::to_string(height) + " exceeds the maximum " +
                     std::to_string(p.synth.max_width) + "x" + std::to_string(p.synth.max_height));
  const int cells = ceil_div(width, p.dense.grid_size);
  const int max_cells = ceil_div(p.synth.max_width, 4);
  if (cells > max_cells)
    throw ParamError("GRID_SIZE " + std::to_string(p.dense.grid_size) + " leaves " + std::to_string(cells) +
                     " cells per row, more than the buffer's " + std::to_string(max_cells));
}

}  // namespace elas
