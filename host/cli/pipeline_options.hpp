// The command-line options of the pipeline's parameters, shared by
// elas-soc match and elas-board so that both take the same names: D, the
// windows, the grid, and every run-time register of SPEC §11 (group
// "pipeline registers"). OpenCV-free: the board tool cross-compiles.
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
  int disparities = 128;
  std::optional<int> disp_num;
  std::optional<int> dense_window;
  std::string pen;
  bool lr_off = false;
  bool support_lr_off = false;
};

// --disparities, --disp-num, --support-window, --dense-window,
// --subsample, --grid, --grid-only and the "pipeline registers" group,
// writing into `p` and `o` (both must outlive parsing).
void add_pipeline_options(CLI::App& cmd, PipelineParams& p, PipelineOptionValues& o);

// After parsing: D and DISP_NUM, the dense window with its default PEN
// table, --pen, the LR flags; then validate(p) (ParamError on a bad value).
void apply_pipeline_options(const PipelineOptionValues& o, PipelineParams& p);

// "a,b,..." -> PEN[0..7]; OptionError naming --pen otherwise.
void parse_pen(const std::string& text, DenseParams& d);

}  // namespace elas::cli
