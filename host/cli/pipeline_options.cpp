#include "pipeline_options.hpp"

#include <sstream>

namespace elas::cli {

void add_disparities_option(CLI::App& cmd, int& d) {
  cmd.add_option("--disparities", d, "D: disparity range 0..D-1 (16..256); sets DISP_NUM too")->capture_default_str();
}

void add_pipeline_options(CLI::App& c, PipelineParams& p, PipelineOptionValues& o) {
  c.add_option("--disp-num", o.disp_num, "DISP_NUM register below D (16..D)");
  c.add_option("--support-window", p.support.window, "census window of the support stage (odd, 3..13)")->capture_default_str();
  c.add_option("--dense-window", o.dense_window, "census window of the dense stage (odd, 3..9; default 5; sets the default PEN table)");
  c.add_option("--subsample", p.host.subsample, "K: keep every K-th support point for the triangulation")->capture_default_str();
  c.add_option("--max-points", p.host.support_max_points,
               "H2 bound: at most N points for the triangulation: every K-th while that keeps to N, else one per block of a uniform grid (0 = every K-th always)")
      ->capture_default_str();
  c.add_option("--grid", p.dense.grid_size, "G: grid cell size (GRID_SIZE, 4..64)")->capture_default_str();
  c.add_flag("--grid-only", p.grid_only, "no triangulation: prior NONE everywhere");
  auto* adv = c.add_option_group("pipeline registers", "SPEC §11 run-time parameters and the dense core's stages");
  adv->add_option("--min-candidates", p.support.min_candidates, "MIN_CANDIDATES (2..D)")->capture_default_str();
  adv->add_option("--m2-excl", p.support.m2_excl, "M2_EXCL: neighbours of d1 excluded from m2 (0..2)")->capture_default_str();
  adv->add_option("--ratio", p.support.ratio, "RATIO: accept iff 256 m1 < RATIO m2; 0 = shift-sum test")->capture_default_str();
  adv->add_flag("--no-support-lr", o.support_lr_off, "SUPPORT_LR_EN = 0: no support left-right check");
  adv->add_option("--support-lr-thresh", p.support.lr_thresh, "SUPPORT_LR_THRESH: |dRs(x - d1) - d1| allowed")->capture_default_str();
  adv->add_option("--incon-win", p.synth.incon_win, "INCON_WIN: consistency window half-size (synthesis)")->capture_default_str();
  adv->add_option("--incon-thresh", p.support.incon_thresh, "INCON_THRESH")->capture_default_str();
  adv->add_option("--min-support", p.support.min_support, "MIN_SUPPORT")->capture_default_str();
  adv->add_option("--redun-dist", p.support.redun_dist, "REDUN_DIST (0 = off, max 8)")->capture_default_str();
  adv->add_option("--redun-thresh", p.support.redun_thresh, "REDUN_THRESH")->capture_default_str();
  adv->add_option("--plane-radius", p.dense.plane_radius, "PLANE_RADIUS (0..7)")->capture_default_str();
  adv->add_option("--pen", o.pen, "PEN[0..7] as 8 comma-separated values (default 0,5,9,13,15,16,16,16 for Wd 5)");
  adv->add_option("--pen-out", p.dense.pen_out, "PEN_OUT: cost added outside the plane band")->capture_default_str();
  adv->add_flag("--no-lr", o.lr_off, "LR_EN = 0: no left-right check");
  adv->add_option("--lr-thresh", p.dense.lr_thresh, "LR_THRESH")->capture_default_str();
  adv->add_flag("--no-subpixel", o.no_subpixel, "SUBPIXEL_EN = 0: integer disparities (16 d)");
  adv->add_option("--median", p.dense.median, "MEDIAN: 3 = 3x3 median of the dense output, 0 = off")->capture_default_str();
  adv->add_flag("--corners", p.host.corners, "add the four image corners to the support set");
  adv->add_flag("--grid-diffusion", p.host.grid_diffusion, "OR each grid mask with its 3x3 neighbours");
}

void parse_pen(const std::string& text, DenseParams& d) {
  std::stringstream ss(text);
  std::string item;
  int i = 0;
  while (std::getline(ss, item, ',')) {
    if (i >= 8) throw OptionError("--pen takes 8 comma-separated values, got more");
    try {
      std::size_t used = 0;
      d.pen[i] = std::stoi(item, &used);
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw OptionError("--pen: '" + item + "' is not an integer");
    }
    ++i;
  }
  if (i != 8) throw OptionError("--pen takes 8 comma-separated values, got " + std::to_string(i));
}

PipelineParams params_for(const PipelineOptionValues& o, PipelineParams p, int disparities) {
  set_disparities(p, disparities);
  if (o.disp_num) p.support.disp_num = p.dense.disp_num = *o.disp_num;
  if (o.dense_window) {
    p.dense.window = *o.dense_window;
    if (o.pen.empty() && p.dense.window % 2 == 1 && p.dense.window >= 3) {
      const PenaltyTable t = default_penalties(p.dense.window);
      p.dense.pen = t.pen;
      p.dense.pen_out = t.pen_out;
    }
  }
  if (!o.pen.empty()) parse_pen(o.pen, p.dense);
  p.dense.lr_en = !o.lr_off;
  p.support.lr_en = !o.support_lr_off;
  p.dense.subpixel_en = !o.no_subpixel;
  validate(p);
  return p;
}

}  // namespace elas::cli
