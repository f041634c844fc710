// Every parameter of the pipeline in one place, with the SPEC v2.1 §11 defaults
// and the validation rules of SPEC §2 and §10. The RTL register map
// (docs/registers.md, elas/regmap_generated.hpp, elas/regs.hpp) mirrors these fields.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace elas {

// Thrown for any parameter outside its legal range; the message names the
// parameter and the range so a CLI can print it as is.
class ParamError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Synthesis-time limits of the accelerators (and of the model's buffers).
struct SynthParams {
  int max_width = 2048;   // power of two
  int max_height = 2047;
  int num_disp = 128;     // D, 16..256
  int redun_dist_max = 8;
  int incon_win = 4;      // INCON_WIN: consistency window half-size q
  int max_plane_radius = 7;
};

// F1..F3 run-time registers of the support accelerator.
struct SupportParams {
  int window = 9;          // Ws (synthesis parameter SupportWindow), odd 3..13
  int disp_num = 128;      // DISP_NUM, 16..D
  int min_candidates = 10; // 2..D
  int m2_excl = 1;         // 0..2
  int ratio = 205;         // 8 bits; 0 = the paper's shift-sum test
  bool lr_en = true;       // SUPPORT_LR_EN: the support left-right check (SPEC v2.1 §4)
  int lr_thresh = 1;       // SUPPORT_LR_THRESH, 8 bits
  int incon_thresh = 1;
  int min_support = 12;
  int redun_dist = 0;      // 0 = off, up to SynthParams::redun_dist_max
  int redun_thresh = 0;
};

// Default penalty table (SPEC §9) for a dense window of size wd.
struct PenaltyTable {
  std::array<int, 8> pen{};
  int pen_out = 0;
};
PenaltyTable default_penalties(int dense_window);

// F5 run-time registers of the dense accelerator.
struct DenseParams {
  int window = 5;          // Wd (synthesis parameter DenseWindow), odd 3..9
  int disp_num = 128;      // DISP_NUM
  int grid_size = 8;       // GRID_SIZE, 4..64
  int plane_radius = 4;    // 0..7
  std::array<int, 8> pen{0, 5, 9, 13, 15, 16, 16, 16};  // 8-bit each
  int pen_out = 16;        // 8 bits
  bool lr_en = true;
  int lr_thresh = 0;
  // Post-processing stages of the core (docs/spec-decisions.md, amendments).
  bool subpixel_en = true;  // SUBPIXEL_EN: parabola offset in the 4 fraction bits
  int median = 3;           // MEDIAN: 0 = off, 3 = 3x3 median of the output
};

// Host-side options (H1, H2, H4).
struct HostParams {
  int subsample = 8;          // K (SPEC §8 rule), used when support_max_points = 0
  // H2 bound: 0 = SPEC §8 (every K-th record) always; N > 0 = at most N
  // points: SPEC §8's rule while it keeps at most N, otherwise one or two
  // per block of the smallest size that gives at most N points.
  int support_max_points = 0;
  bool corners = false;
  bool grid_diffusion = false;
  // Plane validity: -slope_neg < a < slope_pos, as exact fractions
  // (SPEC §8: -0.7 < a < 7/17).
  int slope_min_num = -7, slope_min_den = 10;
  int slope_max_num = 7, slope_max_den = 17;
};

struct PipelineParams {
  SynthParams synth;
  SupportParams support;
  DenseParams dense;
  HostParams host;
  bool grid_only = false;  // no triangulation: prior NONE everywhere
  int threads = 0;         // 0 = all hardware threads
};

// Sets D and DISP_NUM of both stages together (the usual CLI knob).
void set_disparities(PipelineParams& p, int d);

// Validation. Each throws ParamError naming the offending field.
void validate(const SynthParams& s);
void validate(const SupportParams& p, const SynthParams& s);
void validate(const DenseParams& p, const SynthParams& s);
void validate(const HostParams& p);
void validate(const PipelineParams& p);
// Frame size against the windows and the synthesis limits.
void validate_frame(int width, int height, const PipelineParams& p);

inline int window_radius(int w) { return (w - 1) / 2; }
// Number of 64-bit beats per grid cell: ceil(D / 64) for the synthesis D.
inline int grid_words(int num_disp) { return (num_disp + 63) / 64; }
inline int ceil_div(int a, int b) { return (a + b - 1) / b; }

}  // namespace elas
