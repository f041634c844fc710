// The command-line options of the pipeline's parameters, shared by
// elas-soc match / eval-set and elas-board so that all take the same
// names: D, the windows, the grid, the H2 bound, and every run-time
// register of SPEC §11 with the dense core's stages (group "pipeline
// registers"). OpenCV-free: the board tool cross-compiles. The host
// post-processing, --scale and the evaluation options need OpenCV and stay
// in elas-soc.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <stdexcept>
#include <string>

#include "elas/params.hpp"

namespace elas::cli {

// A malformed option value (exit status 2 in both tools).
class OptionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// The option values that are not PipelineParams fields as they stand.
struct PipelineOptionValues {
  std::optional<int> disp_num;
  std::optional<int> dense_window;
  std::string pen;
  bool lr_off = false;
  bool support_lr_off = false;
  bool no_subpixel = false;
};

// --disparities D into `d` (match, elas-board; eval-set has its own, per pair).
void add_disparities_option(CLI::App& cmd, int& d);

// --disp-num, --support-window, --dense-window, --subsample, --max-points,
// --grid, --grid-only and the "pipeline registers" group, writing into `p`
// and `o` (both must outlive parsing).
void add_pipeline_options(CLI::App& cmd, PipelineParams& p, PipelineOptionValues& o);

// After parsing: `base` with D = `disparities` and DISP_NUM, the dense
// window with its default PEN table, --pen, the LR and sub-pixel flags;
// validated (ParamError on a bad value, OptionError on a bad --pen).
PipelineParams params_for(const PipelineOptionValues& o, PipelineParams base, int disparities);

// "a,b,..." -> PEN[0..7]; OptionError naming --pen otherwise.
void parse_pen(const std::string& text, DenseParams& d);

}  // namespace elas::cli
