// Testbench for a verilated elas_dense: the three streams (verif/common BFMs
// with independent gaps and back-pressure), the AXI4-Lite master, and the
// frame vectors (frame buffer words, grid beats) that the reference model
// (elas::dense_match) takes too.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "axil.hpp"
#include "axis.hpp"
#include "core_run.hpp"
#include "elas/dense.hpp"
#include "elas/frame.hpp"
#include "elas/grid.hpp"
#include "elas/params.hpp"
#include "elas/regmap_generated.hpp"
#include "elas/regs.hpp"
#include "sim.hpp"

namespace elas::verif {

// One frame as the streams carry it.
struct DenseFrame {
  int width = 0, height = 0;
  DenseParams params;
  FrameBuffer fb;    // with the prior bytes
  GridMasks grid;    // beats() is the s_axis_grid payload
};

// What the core did with a frame: the DISP16 beats, STATUS, the counters.
using DenseRun = CoreRun<std::uint16_t>;

// Expected DISP16 stream of a frame.
inline std::vector<std::uint16_t> reference_disp(const DenseFrame& f) {
  return run_dense(f.fb, f.grid, f.params).disp;
}

template <class M>
class DenseBench {
 public:
  explicit DenseBench(std::uint64_t seed)
      : sim_(m_),
        pix_(m_.s_axis_pix_tvalid, m_.s_axis_pix_tready, m_.s_axis_pix_tdata, &m_.s_axis_pix_tlast, seed * 4 + 1),
        grid_(m_.s_axis_grid_tvalid, m_.s_axis_grid_tready, m_.s_axis_grid_tdata, &m_.s_axis_grid_tlast,
              seed * 4 + 2),
        out_(m_.m_axis_disp_tvalid, m_.m_axis_disp_tready, m_.m_axis_disp_tdata, &m_.m_axis_disp_tlast,
             seed * 4 + 3),
        axil_(ELAS_AXIL_PORTS(m_), [this] { sim_.step(); }) {
    sim_.add(pix_);
    sim_.add(grid_);
    sim_.add(out_);
    sim_.add(axil_);
    // Nothing is taken while in reset: TVALID is a flop and shows its
    // power-up value until the first clock edge in (synchronous) reset.
    out_.set_in_reset(true);
    sim_.reset();
    out_.set_in_reset(false);
  }

  M& model() { return m_; }
  Sim<M>& sim() { return sim_; }
  AxisSource<std::uint32_t>& pix() { return pix_; }
  AxisSource<std::uint64_t>& grid() { return grid_; }
  AxisSink<std::uint16_t>& out() { return out_; }
  AxilMaster<std::uint8_t>& axil() { return axil_; }
  std::uint32_t read(std::uint32_t a) { return axil_.read(a); }
  void write(std::uint32_t a, std::uint32_t v) { axil_.write(a, v); }

  // Stream probabilities: pixel TVALID, grid TVALID, output TREADY.
  void set_rates(double pix, double grid, double out) {
    pix_.set_valid_prob(pix);
    grid_.set_valid_prob(grid);
    out_.set_ready_prob(out);
  }

  void configure(int width, int height, const DenseParams& p) {
    for (const RegWrite& w : dense_registers(width, height, p)) write(w.offset, w.value);
  }

  // Ends the frame in flight the way the driver recovers: the DMAs stop
  // (queued beats dropped; a beat they present stays up until taken, as the
  // core's stream-input checks demand), the core is reset (CTRL.SOFT_RESET
  // or rst_ni), and whatever the stopped DMAs still present is withdrawn
  // once the core is idle. A reset ends the output transfer too: a stalled
  // beat may vanish, and the partial output frame is dropped.
  void abort_frame(bool soft) {
    namespace r = elas::regmap;
    pix_.clear();
    grid_.clear();
    for (int i = 0; i < 2000 && !(pix_.idle() && grid_.idle()); ++i) sim_.step();
    out_.set_in_reset(true);
    if (soft) {
      write(r::REG_CTRL, r::CTRL_SOFT_RESET);
      pix_.abort();
      grid_.abort();
    } else {
      sim_.reset();
    }
    sim_.run_until([this] { return (read(r::REG_STATUS) & r::STATUS_BUSY) == 0; }, 2000, "BUSY low after reset");
    out_.set_in_reset(false);
    out_.clear();
  }

  // Queues the streams (pixel beats and grid beats, TLAST where given),
  // writes START and runs until the output frame's TLAST and BUSY low.
  // Returns the frame and STATUS; clears STATUS afterwards.
  DenseRun run(int width, int height, const DenseParams& p, const std::vector<Beat<std::uint32_t>>& pix,
               const std::vector<Beat<std::uint64_t>>& grid, std::uint64_t max_cycles = 0) {
    namespace r = elas::regmap;
    configure(width, height, p);
    for (const auto& b : pix) pix_.push(b.data, b.last);
    for (const auto& b : grid) grid_.push(b.data, b.last);
    write(r::REG_CTRL, r::CTRL_START);
    const std::uint64_t n = static_cast<std::uint64_t>(width) * height;
    if (max_cycles == 0) max_cycles = 50 * n + 200000;
    sim_.run_until([this] { return out_.has_frame(); }, max_cycles, "dense output frame");
    DenseRun res;
    res.beats = out_.take_frame();
    sim_.run_until([this] { return (read(r::REG_STATUS) & r::STATUS_BUSY) == 0; }, 1000, "BUSY low");
    read_core_counters(res, [this](std::uint32_t a) { return read(a); });
    write(r::REG_STATUS, r::STATUS_W1C_MASK);
    check_monitors();
    return res;
  }

  // A well-formed frame.
  DenseRun run(const DenseFrame& f) {
    return run(f.width, f.height, f.params, frame_beats(f.fb.words), frame_beats(f.grid.beats()));
  }

  void check_monitors() const { require_no_violations(out_.violations(), "m_axis_disp", axil_.violations()); }


 private:
  M m_;
  Sim<M> sim_;
  AxisSource<std::uint32_t> pix_;
  AxisSource<std::uint64_t> grid_;
  AxisSink<std::uint16_t> out_;
  AxilMaster<std::uint8_t> axil_;
};

// ---- random frames -----------------------------------------------------------

class FrameGen {
 public:
  FrameGen(std::uint64_t seed, int num_disp) : rng_(seed), num_disp_(num_disp) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool coin(double p) { return std::uniform_real_distribution<double>(0, 1)(rng_) < p; }

  DenseParams random_params(int width, int max_grid_cols) {
    DenseParams p;
    p.disp_num = coin(0.3) ? num_disp_ : uniform(16, num_disp_);
    do p.grid_size = coin(0.3) ? 20 : uniform(4, 64);
    while (ceil_div(width, p.grid_size) > max_grid_cols);
    p.plane_radius = uniform(0, 7);
    if (coin(0.6)) {
      for (auto& v : p.pen) v = uniform(0, coin(0.5) ? 30 : 255);
      p.pen_out = uniform(0, coin(0.5) ? 30 : 255);
    }
    p.lr_en = coin(0.7);
    p.lr_thresh = uniform(0, 2);
    p.subpixel_en = coin(0.7);
    p.median = coin(0.5) ? 3 : 0;
    return p;
  }

  // L random or smooth-textured; R = L shifted by a piecewise constant
  // disparity plus noise, so the costs have both clear minima and ties.
  FrameBuffer random_images(int w, int h) {
    FrameBuffer fb;
    fb.width = w;
    fb.height = h;
    fb.words.assign(static_cast<std::size_t>(w) * h, 0);
    const bool smooth = coin(0.5);
    std::vector<int> left(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        int v = uniform(0, 255);
        if (smooth && x > 0) v = (left[fb.idx(x - 1, y)] * 3 + v) / 4;
        left[fb.idx(x, y)] = v;
      }
    const int dmax = std::min(num_disp_ - 1, w / 2);
    for (int y = 0; y < h; ++y) {
      int d = uniform(0, dmax);
      for (int x = 0; x < w; ++x) {
        if (coin(0.05)) d = uniform(0, dmax);
        const int xs = std::min(w - 1, x + d);
        int r = left[fb.idx(xs, y)] + uniform(-3, 3);
        r = std::clamp(r, 0, 255);
        fb.words[fb.idx(x, y)] = static_cast<std::uint32_t>(left[fb.idx(x, y)]) | (static_cast<std::uint32_t>(r) << 8);
      }
    }
    return fb;
  }

  // Planes over random rectangles (values may exceed DISP_NUM and reach
  // 255), NONE elsewhere; sometimes no prior at all or a prior everywhere.
  void random_prior(FrameBuffer& fb) {
    fb.clear_prior();
    const int mode = uniform(0, 3);
    if (mode == 0) return;
    const int rects = mode == 3 ? 1 : uniform(1, 6);
    for (int k = 0; k < rects; ++k) {
      int x0 = 0, y0 = 0, x1 = fb.width, y1 = fb.height;
      if (mode != 3) {
        x0 = uniform(0, fb.width - 1);
        y0 = uniform(0, fb.height - 1);
        x1 = uniform(x0 + 1, fb.width);
        y1 = uniform(y0 + 1, fb.height);
      }
      const double a = uniform(-40, 40) / 100.0, b = uniform(-40, 40) / 100.0;
      const double c = uniform(0, coin(0.2) ? 255 : num_disp_);
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const int mu = std::clamp(static_cast<int>(a * (x - x0) + b * (y - y0) + c), 0, 255);
          fb.set_prior(x, y, static_cast<std::int16_t>(mu));
        }
    }
  }

  // Per cell: empty, full, sparse random bits, or a few ±1 clusters.
  GridMasks random_grid(int w, int h, int grid_size) {
    GridMasks g(w, h, grid_size, num_disp_);
    const int global = uniform(0, 4);
    for (int gy = 0; gy < g.rows(); ++gy)
      for (int gx = 0; gx < g.cols(); ++gx) {
        const int mode = global < 4 ? global : uniform(0, 3);
        if (mode == 0) continue;
        for (int d = 0; d < num_disp_; ++d) {
          if (mode == 1 || (mode == 2 && coin(0.1))) g.set(gx, gy, d);
        }
        if (mode == 3)
          for (int k = uniform(1, 4); k > 0; --k) {
            const int d = uniform(0, num_disp_ - 1);
            for (int e = std::max(0, d - 1); e <= std::min(num_disp_ - 1, d + 1); ++e) g.set(gx, gy, e);
          }
      }
    // Bits above D (when D is not a multiple of 64) are never candidates.
    return g;
  }

  // The streams of frame f, well-formed (kind kGood) or bad in one of the
  // ways of SPEC §10, and what the core must make of them: the frame with
  // the missing pixels / masks zeroed, and STATUS.
  enum StreamKind { kGood, kShortPix, kLongPix, kShortGrid, kLongGrid, kShortPixLongGrid, kStreamKinds };
  struct Streams {
    std::vector<Beat<std::uint32_t>> pix;
    std::vector<Beat<std::uint64_t>> grid;
    DenseFrame expect;
    std::uint32_t status = elas::regmap::STATUS_DONE;
  };
  Streams streams(const DenseFrame& f, int kind) {
    namespace r = elas::regmap;
    Streams s;
    s.pix = frame_beats(f.fb.words);
    s.grid = frame_beats(f.grid.beats());
    s.expect = f;
    const std::size_t n = s.pix.size(), g = s.grid.size();
    auto cut_pix = [&](std::size_t k) {
      s.pix.resize(k);
      s.pix.back().last = true;
      std::fill(s.expect.fb.words.begin() + static_cast<std::ptrdiff_t>(k), s.expect.fb.words.end(), 0u);
      s.status |= r::STATUS_ERR_SHORT;
    };
    if (kind == kShortPix) {  // short pixel frame: the rest are zeros
      cut_pix(static_cast<std::size_t>(uniform(1, static_cast<int>(n) - 1)));
    } else if (kind == kLongPix) {  // long pixel frame: dropped up to TLAST
      s.pix.back().last = false;
      for (int e = uniform(1, 50); e > 0; --e) s.pix.push_back({0xDEADBEEFu, false});
      s.pix.back().last = true;
      s.status |= r::STATUS_ERR_LONG;
    } else if (kind == kShortGrid) {  // short grid: missing masks are empty
      const std::size_t k = static_cast<std::size_t>(uniform(1, static_cast<int>(g) - 1 + (g == 1)));
      if (k < g) {
        s.grid.resize(k);
        s.grid.back().last = true;
        std::fill(s.expect.grid.beats().begin() + static_cast<std::ptrdiff_t>(k), s.expect.grid.beats().end(), 0u);
        s.status |= r::STATUS_ERR_SHORT_GRID;
      }
    } else if (kind == kLongGrid) {  // long grid: dropped up to TLAST
      s.grid.back().last = false;
      for (int e = uniform(1, 20); e > 0; --e) s.grid.push_back({~0ull, false});
      s.grid.back().last = true;
      s.status |= r::STATUS_ERR_LONG_GRID;
    } else if (kind == kShortPixLongGrid) {  // both streams bad at once
      cut_pix(n / 2);
      s.grid.back().last = false;
      s.grid.push_back({~0ull, true});
      s.status |= r::STATUS_ERR_LONG_GRID;
    }
    return s;
  }

  DenseFrame random_frame(int w, int h, int max_grid_cols) {
    DenseFrame f;
    f.width = w;
    f.height = h;
    f.params = random_params(w, max_grid_cols);
    f.fb = random_images(w, h);
    random_prior(f.fb);
    f.grid = random_grid(w, h, f.params.grid_size);
    return f;
  }

 private:
  std::mt19937_64 rng_;
  int num_disp_;
};

}  // namespace elas::verif
