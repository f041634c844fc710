// H3/H4 speed: the triangulation alone, the planes, and the prior
// rasterization, on point files or on generated KITTI-like sets. CPU time of
// this thread, median over --repeat runs.
//
//   elas-bench-delaunay [--repeat N] [--frame WxH] FILE...
//   elas-bench-delaunay --generate kitti --points 20000 --seed 1 --out f.txt
//   elas-bench-delaunay --generate lattice --step 5 --keep 0.7 --out g.txt
//   elas-bench-delaunay --sweep            (the standard generated sets)
//   ... --opencv                           (also OpenCV's Subdiv2D, for comparison)
//   ... --cgal                             (also CGAL's Delaunay_triangulation_2
//                                           range insertion, when built with CGAL)
//
// A FILE has one point "x y [d ...]" per line ('#' starts a comment); the
// triangulation ignores the extra columns, the planes and the prior use d
// (0 when absent).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <fmt/core.h>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#if ELAS_BENCH_CGAL
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#endif

#include "elas/delaunay.hpp"
#include "elas/frame.hpp"
#include "elas/params.hpp"
#include "elas/prior.hpp"

namespace {

using elas::SupportPoint;

double thread_cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Timing {
  double median = 0, min = 0;
};

template <class F>
Timing time_ms(int repeat, F&& f) {
  std::vector<double> t;
  for (int i = 0; i < std::max(1, repeat); ++i) {
    const double t0 = thread_cpu_ms();
    f();
    t.push_back(thread_cpu_ms() - t0);
  }
  std::sort(t.begin(), t.end());
  return {t[t.size() / 2], t.front()};
}

std::vector<SupportPoint> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::vector<SupportPoint> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ls(line);
    SupportPoint p;
    if (!(ls >> p.x)) continue;  // blank line
    if (!(ls >> p.y)) throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected 'x y'");
    if (!(ls >> p.d)) p.d = 0;
    pts.push_back(p);
  }
  return pts;
}

void write_points(const std::string& path, const std::vector<SupportPoint>& pts) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  for (const auto& p : pts) out << p.x << ' ' << p.y << ' ' << p.d << '\n';
}

// KITTI-like support set: none in the support window's border or left of
// the first full disparity range, sparse sky, dense textured ground and
// objects (a coarse random density field, bilinearly interpolated), in
// raster order; d follows a ground plane plus object bumps. About n points.
std::vector<SupportPoint> kitti_like(int n, int w, int h, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int cw = 31, ch = 10;  // density field cells
  std::vector<double> field((cw + 1) * (ch + 1)), depth((cw + 1) * (ch + 1));
  for (std::size_t i = 0; i < field.size(); ++i) {
    const double r = u(rng);
    field[i] = r * r * r;            // heavy-tailed: most cells sparse, some very dense
    depth[i] = u(rng) < 0.3 ? 20.0 * u(rng) : 0.0;  // objects in front of the ground
  }
  const auto interp = [&](const std::vector<double>& f, int x, int y) {
    const double fx = static_cast<double>(x) * cw / w, fy = static_cast<double>(y) * ch / h;
    const int ix = std::min(cw - 1, static_cast<int>(fx)), iy = std::min(ch - 1, static_cast<int>(fy));
    const double ax = fx - ix, ay = fy - iy;
    const auto at = [&](int i, int j) { return f[j * (cw + 1) + i]; };
    return (1 - ay) * ((1 - ax) * at(ix, iy) + ax * at(ix + 1, iy)) + ay * ((1 - ax) * at(ix, iy + 1) + ax * at(ix + 1, iy + 1));
  };
  const int x0 = 13, x1 = w - 5, y0 = 4, y1 = h - 5;  // interior for Ws = 9 and MIN_CANDIDATES = 10
  const int horizon = h * 45 / 100;
  std::vector<double> dens(static_cast<std::size_t>(w) * h, 0.0);
  double sum = 0;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double sky = y < horizon * 2 / 3 ? 0.05 : 1.0;
      const double v = sky * (0.02 + interp(field, x, y)) * (0.5 + static_cast<double>(y) / h);
      dens[static_cast<std::size_t>(y) * w + x] = v;
      sum += v;
    }
  std::vector<SupportPoint> pts;
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const double p = dens[static_cast<std::size_t>(y) * w + x] * n / sum;
      if (u(rng) >= p) continue;
      const double ground = std::max(0.0, (y - horizon) * 0.55);
      const int d = static_cast<int>(std::lround(ground + interp(depth, x, y))) + static_cast<int>(rng() % 3) - 1;
      pts.push_back({x, y, std::clamp(d, 0, 127)});
    }
  return pts;
}

// A step lattice over the frame, each point kept with probability keep.
std::vector<SupportPoint> lattice(int w, int h, int step, double keep, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution k(keep);
  std::vector<SupportPoint> pts;
  for (int y = 0; y < h; y += step)
    for (int x = 0; x < w; x += step)
      if (k(rng)) pts.push_back({x, y, std::min(127, std::max(0, (y - h / 3) / 2)) + (x / 64) % 5});
  return pts;
}

// For comparison only: OpenCV's Subdiv2D (incremental, floating point), the
// library a host program would reach for, on the same points in the same
// order, timed the same way.
void bench_opencv(const std::string& name, const std::vector<SupportPoint>& pts, int repeat) {
  std::vector<cv::Point2f> fp;
  int w = 1, h = 1;
  for (const auto& p : pts) {
    fp.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    w = std::max(w, p.x + 1);
    h = std::max(h, p.y + 1);
  }
  std::size_t tris = 0;
  const Timing t = time_ms(repeat, [&] {
    cv::Subdiv2D sd(cv::Rect(0, 0, w, h));
    sd.insert(fp);
    std::vector<cv::Vec6f> list;
    sd.getTriangleList(list);
    tris = list.size();
  });
  fmt::print("{} opencv_subdiv2d n={} triangles={} median_ms={:.3f} min_ms={:.3f} mpts_per_s={:.2f}\n", name,
             pts.size(), tris, t.median, t.min, pts.size() / t.median * 1e-3);
}

// For comparison only: CGAL's Delaunay_triangulation_2 with exact
// predicates (Epick), range insertion (CGAL sorts the range along a
// Hilbert curve itself), on the same points, timed the same way.
double bench_cgal(const std::string& name, const std::vector<SupportPoint>& pts, int repeat, double ours_ms) {
#if ELAS_BENCH_CGAL
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> cp;
  for (const auto& p : pts) cp.emplace_back(p.x, p.y);
  std::size_t faces = 0;
  const Timing t = time_ms(repeat, [&] {
    CGAL::Delaunay_triangulation_2<K> dt;
    dt.insert(cp.begin(), cp.end());
    faces = dt.number_of_faces();
  });
  fmt::print("{} cgal_range_insert n={} triangles={} median_ms={:.3f} min_ms={:.3f} mpts_per_s={:.2f} ours_speedup={:.2f}\n",
             name, pts.size(), faces, t.median, t.min, pts.size() / t.median * 1e-3, t.median / ours_ms);
  return t.median;
#else
  (void)pts, (void)repeat, (void)ours_ms;
  fmt::print("{} cgal: not built with CGAL (install libcgal-dev and reconfigure)\n", name);
  return 0;
#endif
}

// Returns the median triangulation time.
double bench_set(const std::string& name, const std::vector<SupportPoint>& pts, int repeat, int fw, int fh, int disp) {
  elas::DelaunayStats st;
  std::vector<elas::Triangle> tris;
  const Timing tri = time_ms(repeat, [&] { tris = elas::delaunay_triangulate(pts, &st); });
  fmt::print("{} n={} triangles={} median_ms={:.3f} min_ms={:.3f} mpts_per_s={:.2f} duplicates={} flips_per_pt={:.2f} "
             "walk_per_pt={:.2f}\n",
             name, pts.size(), tris.size(), tri.median, tri.min, pts.size() / tri.median * 1e-3, st.duplicates,
             static_cast<double>(st.flips) / std::max<std::size_t>(1, pts.size()),
             static_cast<double>(st.walk_steps) / std::max<std::size_t>(1, pts.size()));

  const elas::HostParams hp;
  int valid = 0;
  const Timing plane = time_ms(repeat, [&] {
    valid = 0;
    for (const auto& t : tris) valid += elas::plane_slope_ok(elas::fit_plane(pts[t[0]], pts[t[1]], pts[t[2]]), hp);
  });
  fmt::print("{} planes triangles={} valid={} median_ms={:.3f} min_ms={:.3f}\n", name, tris.size(), valid, plane.median,
             plane.min);

  elas::FrameBuffer fb;
  fb.width = fw;
  fb.height = fh;
  fb.words.assign(static_cast<std::size_t>(fw) * fh, 0u);
  elas::PriorStats ps;
  const Timing prior = time_ms(repeat, [&] { ps = elas::rasterize_prior(fb, pts, tris, disp, hp); });
  fmt::print("{} prior frame={}x{} pixels={} valid_planes={} median_ms={:.3f} min_ms={:.3f}\n", name, fw, fh,
             ps.pixels, ps.valid_planes, prior.median, prior.min);
  return tri.median;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"elas-bench-delaunay: triangulation, planes and prior rasterization speed"};
  std::vector<std::string> files;
  int repeat = 21, disparities = 128;
  std::string frame = "1242x375", generate, out;
  int points = 20000, step = 5;
  double keep = 1.0;
  unsigned seed = 1;
  bool sweep = false, opencv = false, cgal = false;
  app.add_option("files", files, "point files: 'x y [d]' per line");
  app.add_option("--repeat", repeat, "runs per measurement; the median is printed")->capture_default_str();
  app.add_option("--frame", frame, "frame size for the prior, WxH")->capture_default_str();
  app.add_option("--disparities", disparities, "DISP_NUM for the prior clamp")->capture_default_str();
  app.add_option("--generate", generate, "write a generated set to --out: kitti or lattice")
      ->check(CLI::IsMember({"kitti", "lattice"}));
  app.add_option("--out", out, "file written by --generate");
  app.add_option("--points", points, "kitti: about this many points")->capture_default_str();
  app.add_option("--step", step, "lattice: spacing")->capture_default_str();
  app.add_option("--keep", keep, "lattice: fraction of lattice points kept")->capture_default_str();
  app.add_option("--seed", seed)->capture_default_str();
  app.add_flag("--sweep", sweep, "benchmark the standard generated sets (kitti 2k..50k, step-5 lattices)");
  app.add_flag("--opencv", opencv, "also time OpenCV's Subdiv2D on each set (for comparison)");
  app.add_flag("--cgal", cgal, "also time CGAL's Delaunay_triangulation_2 range insertion (if built with CGAL)");
  CLI11_PARSE(app, argc, argv);
  try {
    int fw = 0, fh = 0;
    char sep = 0;
    std::istringstream fs(frame);
    if (!(fs >> fw >> sep >> fh) || sep != 'x' || fw <= 0 || fh <= 0)
      throw std::runtime_error("--frame: expected WxH, got " + frame);
    if (!generate.empty()) {
      if (out.empty()) throw std::runtime_error("--generate needs --out");
      const auto pts = generate == "kitti" ? kitti_like(points, fw, fh, seed) : lattice(fw, fh, step, keep, seed);
      write_points(out, pts);
      fmt::print("{}: {} points\n", out, pts.size());
      return 0;
    }
    if (sweep) {
      std::vector<std::pair<std::string, std::vector<SupportPoint>>> sets;
      for (int n : {2000, 5000, 10000, 20000, 50000})
        sets.emplace_back(fmt::format("kitti{}k", n / 1000), kitti_like(n, fw, fh, seed));
      for (double k : {1.0, 0.7}) sets.emplace_back(fmt::format("lattice5_keep{:.0f}", k * 100), lattice(fw, fh, 5, k, seed));
      for (const auto& [name, pts] : sets) {
        const double ms = bench_set(name, pts, repeat, fw, fh, disparities);
        if (opencv) bench_opencv(name, pts, repeat);
        if (cgal) bench_cgal(name, pts, repeat, ms);
      }
    }
    for (const auto& f : files) {
      const auto pts = read_points(f);
      const double ms = bench_set(f, pts, repeat, fw, fh, disparities);
      if (opencv) bench_opencv(f, pts, repeat);
      if (cgal) bench_cgal(f, pts, repeat, ms);
    }
    if (!sweep && files.empty()) fmt::print("nothing to do: give FILEs, --sweep or --generate (see --help)\n");
  } catch (const std::exception& e) {
    fmt::print(stderr, "elas-bench-delaunay: {}\n", e.what());
    return 1;
  }
  return 0;
}
