// elas-rtl-bench: one random frame through a verilated accelerator with no
// back-pressure; prints cycles, pixels, cycles per pixel and simulation
// speed, per wall second and per CPU second of this process (the figure
// that a loaded machine disturbs least). Usage: elas-rtl-bench <command> [options]
//
// Adding a core: write `int bench_<core>(const Args&)` and add one line to
// kCommands (guarded by the macro its CMake sets, e.g. ELAS_HAVE_DENSE).
#include <chrono>
#include <ctime>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>
#include <stdexcept>
#include <string>

#include "elas/frame.hpp"
#include "elas/image.hpp"

#ifdef ELAS_HAVE_SUPPORT
#include "Vsupport128.h"
#include "support_tb.hpp"
#endif
#ifdef ELAS_HAVE_DENSE
#include "Velas_dense128.h"
#include "dense_bench.hpp"
#endif

namespace {

// --name value options and --flag switches.
class Args {
 public:
  Args(int argc, char** argv, int first) {
    for (int i = first; i < argc; ++i) {
      std::string a = argv[i];
      if (a.rfind("--", 0) != 0) throw std::invalid_argument("unexpected argument '" + a + "'");
      a = a.substr(2);
      if (i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0)
        kv_[a] = argv[++i];
      else
        kv_[a] = "";
    }
  }
  bool flag(const std::string& k) const { return kv_.count(k) != 0; }
  int integer(const std::string& k, int def) const {
    const auto it = kv_.find(k);
    if (it == kv_.end()) return def;
    char* end = nullptr;
    const long v = std::strtol(it->second.c_str(), &end, 10);
    if (it->second.empty() || *end) throw std::invalid_argument("--" + k + " needs an integer");
    return static_cast<int>(v);
  }

 private:
  std::map<std::string, std::string> kv_;
};

struct Result {
  const char* core;
  int width, height;
  std::uint64_t cycles;     // START to the last output beat
  std::uint64_t outputs;    // output beats of the frame
  double seconds;           // wall time of the simulation
  double cpu_seconds;       // CPU time of this process over the same span
};

// Wall and CPU time since construction.
class Stopwatch {
 public:
  double wall() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  double cpu() const { return static_cast<double>(std::clock() - c0_) / CLOCKS_PER_SEC; }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::clock_t c0_ = std::clock();
};

void print(const Result& r, bool json) {
  const double px = static_cast<double>(r.width) * r.height;
  const double cpp = static_cast<double>(r.cycles) / px;
  const double speed = static_cast<double>(r.cycles) / r.seconds;
  const double cpu_speed = r.cpu_seconds > 0 ? static_cast<double>(r.cycles) / r.cpu_seconds : 0.0;
  if (json) {
    std::printf(
        "{\"core\": \"%s\", \"width\": %d, \"height\": %d, \"pixels\": %.0f, \"cycles\": %llu, "
        "\"cycles_per_pixel\": %.4f, \"output_beats\": %llu, \"sim_seconds\": %.3f, \"cycles_per_second\": %.0f, "
        "\"cpu_seconds\": %.3f, \"cycles_per_cpu_second\": %.0f}\n",
        r.core, r.width, r.height, px, static_cast<unsigned long long>(r.cycles), cpp,
        static_cast<unsigned long long>(r.outputs), r.seconds, speed, r.cpu_seconds, cpu_speed);
  } else {
    std::printf(
        "%s %dx%d: %llu cycles, %.0f pixels, %.4f cycles/pixel, %llu output beats, %.3f s, %.0f cycles/s "
        "(%.3f s CPU, %.0f cycles per CPU second)\n",
        r.core, r.width, r.height, static_cast<unsigned long long>(r.cycles), px, cpp,
        static_cast<unsigned long long>(r.outputs), r.seconds, speed, r.cpu_seconds, cpu_speed);
  }
}

// A random stereo pair: noise texture, the right view shifted by 8 pixels.
elas::FrameBuffer random_frame(int w, int h, std::uint32_t seed) {
  std::mt19937 rng(seed);
  elas::ImageU8 l(w, h), r(w, h);
  for (auto& p : l.px) p = static_cast<std::uint8_t>(rng());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) r.at(x, y) = x + 8 < w ? l.at(x + 8, y) : static_cast<std::uint8_t>(rng());
  return elas::make_frame_buffer(l, r);
}

#ifdef ELAS_HAVE_SUPPORT
int bench_support(const Args& a) {
  const int w = a.integer("width", 640), h = a.integer("height", 480);
  if (w < 9 || w > 2048 || h < 9 || h > 2047) throw std::invalid_argument("support: 9 <= W <= 2048, 9 <= H <= 2047");
  const elas::FrameBuffer fb = random_frame(w, h, static_cast<std::uint32_t>(a.integer("seed", 1)));
  elas::verif::SupportBench<Vsupport128> tb;
  elas::SupportParams p;
  tb.configure(w, h, p);
  tb.src().push_frame(fb.words);
  const std::uint64_t c0 = tb.sim().cycles();
  const Stopwatch clock;
  tb.start();
  const std::vector<std::uint32_t> out = tb.wait_frame(static_cast<std::uint64_t>(w) * h * 4 + 100000);
  const double secs = clock.wall(), cpu = clock.cpu();
  const std::uint64_t cycles = tb.sim().cycles() - c0;
  if (a.flag("check")) {
    elas::SynthParams s;
    if (out != elas::verif::expected_records(fb, p, s)) {
      std::fprintf(stderr, "support: output differs from the reference model\n");
      return 1;
    }
  }
  print({"support", w, h, cycles, out.size(), secs, cpu}, a.flag("json"));
  return 0;
}
#endif

#ifdef ELAS_HAVE_DENSE
// The random pair with a prior plane at d = 8 everywhere and masks d = 7..9
// in every cell (defaults otherwise, D = DISP_NUM = 128; --grid sets G,
// --median and --no-subpixel set MEDIAN and SUBPIXEL_EN).
int bench_dense(const Args& a) {
  const int w = a.integer("width", 640), h = a.integer("height", 480);
  if (w < 5 || w > 2048 || h < 5 || h > 2047) throw std::invalid_argument("dense: 5 <= W <= 2048, 5 <= H <= 2047");
  elas::verif::DenseFrame f;
  f.width = w;
  f.height = h;
  f.fb = random_frame(w, h, static_cast<std::uint32_t>(a.integer("seed", 1)));
  f.params.grid_size = a.integer("grid", f.params.grid_size);
  elas::validate(f.params, elas::SynthParams{});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) f.fb.set_prior(x, y, 8);
  f.grid = elas::GridMasks(w, h, f.params.grid_size, 128);
  for (int gy = 0; gy < f.grid.rows(); ++gy)
    for (int gx = 0; gx < f.grid.cols(); ++gx)
      for (int d = 7; d <= 9; ++d) f.grid.set(gx, gy, d);
  f.params.subpixel_en = !a.flag("no-subpixel");
  f.params.median = a.integer("median", f.params.median);
  elas::validate(f.params, elas::SynthParams{});
  elas::verif::DenseBench<Velas_dense128> tb(1);
  tb.configure(w, h, f.params);
  const Stopwatch clock;
  const elas::verif::DenseRun r = tb.run(f);
  const double secs = clock.wall(), cpu = clock.cpu();
  if (a.flag("check") && r.beats != elas::verif::reference_disp(f)) {
    std::fprintf(stderr, "dense: output differs from the reference model\n");
    return 1;
  }
  print({"dense", w, h, r.cycles, r.beats.size(), secs, cpu}, a.flag("json"));
  return 0;
}
#endif

using CommandFn = int (*)(const Args&);
struct Command {
  const char* name;
  const char* usage;
  CommandFn run;
};

const Command kCommands[] = {
#ifdef ELAS_HAVE_SUPPORT
    {"support", "support --width W --height H [--json] [--seed N] [--check]", bench_support},
#endif
#ifdef ELAS_HAVE_DENSE
    {"dense", "dense --width W --height H [--grid G] [--median 0|3] [--no-subpixel] [--json] [--seed N] [--check]", bench_dense},
#endif
    {nullptr, nullptr, nullptr},
};

int usage() {
  std::fprintf(stderr, "usage: elas-rtl-bench <command> [options]\n");
  for (const Command* c = kCommands; c->name; ++c) std::fprintf(stderr, "  %s\n", c->usage);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  for (const Command* c = kCommands; c->name; ++c) {
    if (std::string(argv[1]) != c->name) continue;
    try {
      return c->run(Args(argc, argv, 2));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "elas-rtl-bench %s: %s\n", c->name, e.what());
      return 2;
    }
  }
  return usage();
}
