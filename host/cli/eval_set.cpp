#include "eval_set.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

#include "image_io.hpp"

namespace elas {
namespace fs = std::filesystem;

namespace {

bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}
bool is_dir(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

std::vector<EvalPair> read_manifest(const fs::path& dir, const fs::path& manifest) {
  std::ifstream f(manifest);
  if (!f) throw FileError(manifest.string() + ": cannot open the manifest");
  std::vector<EvalPair> pairs;
  std::string line;
  for (int n = 1; std::getline(f, line); ++n) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::string name, l, r, gt, scale, d, extra;
    if (!(ss >> name)) continue;  // blank or comment
    const std::string where = fmt::format("{}:{}: ", manifest.string(), n);
    if (!(ss >> l >> r >> gt >> scale >> d) || (ss >> extra))
      throw FileError(where + "expected 'NAME LEFT RIGHT GT GT_SCALE D'");
    EvalPair p{name, (dir / l).string(), (dir / r).string(), (dir / gt).string(), 0, 0};
    try {
      std::size_t used = 0;
      p.gt_scale = std::stod(scale, &used);
      if (used != scale.size() || !(p.gt_scale > 0)) throw std::invalid_argument(scale);
    } catch (const std::exception&) {
      throw FileError(where + "GT_SCALE '" + scale + "' is not a positive number");
    }
    if (d != "auto") {
      try {
        std::size_t used = 0;
        p.disparities = std::stoi(d, &used);
        if (used != d.size() || p.disparities < 16 || p.disparities > 256) throw std::invalid_argument(d);
      } catch (const std::exception&) {
        throw FileError(where + "D '" + d + "' is not 16..256 or 'auto'");
      }
    }
    pairs.push_back(p);
  }
  if (pairs.empty()) throw FileError(manifest.string() + ": the manifest names no pair");
  return pairs;
}

// KITTI: image_2/X.png, image_3/X.png, disp_noc_0/X.png for every X of disp_noc_0.
std::vector<EvalPair> kitti_pairs(const fs::path& dir) {
  std::vector<fs::path> gts;
  for (const auto& e : fs::directory_iterator(dir / "disp_noc_0"))
    if (e.is_regular_file() && e.path().extension() == ".png") gts.push_back(e.path());
  std::sort(gts.begin(), gts.end());
  std::vector<EvalPair> pairs;
  for (const auto& g : gts) {
    const fs::path l = dir / "image_2" / g.filename(), r = dir / "image_3" / g.filename();
    if (is_file(l) && is_file(r)) pairs.push_back({g.stem().string(), l.string(), r.string(), g.string(), 256, 0});
  }
  return pairs;
}

// Middlebury folder: left imK for the smallest K with a dispK (.png/.pgm),
// right the next imJ (J > K) — im2/im6/disp2 (2003 onwards, venus),
// im3/im4/disp3 (tsukuba).
bool middlebury_pair(const fs::path& d, EvalPair& p) {
  for (int k = 0; k <= 9; ++k) {
    fs::path gt;
    for (const char* ext : {".png", ".pgm"})
      if (is_file(d / fmt::format("disp{}{}", k, ext))) gt = d / fmt::format("disp{}{}", k, ext);
    const fs::path l = d / fmt::format("im{}.png", k);
    if (gt.empty() || !is_file(l)) continue;
    for (int j = k + 1; j <= 9; ++j) {
      const fs::path r = d / fmt::format("im{}.png", j);
      if (!is_file(r)) continue;
      p.left = l.string();
      p.right = r.string();
      p.gt = gt.string();
      return true;
    }
  }
  return false;
}

}  // namespace

int gt_disparities(double max_gt) {
  const int above = static_cast<int>(std::floor(std::max(0.0, max_gt))) + 1;
  return std::clamp((above + 15) / 16 * 16, 16, 256);
}

std::vector<EvalPair> discover_pairs(const std::string& dir_s, const std::string& manifest, double gt_scale) {
  const fs::path dir(dir_s);
  if (!is_dir(dir)) throw FileError(dir_s + ": no such directory");
  if (!manifest.empty()) return read_manifest(dir, manifest);
  if (is_file(dir / "pairs.txt")) return read_manifest(dir, dir / "pairs.txt");
  if (is_dir(dir / "image_2") && is_dir(dir / "image_3") && is_dir(dir / "disp_noc_0")) {
    std::vector<EvalPair> pairs = kitti_pairs(dir);
    if (pairs.empty()) throw FileError(dir_s + ": KITTI layout without any complete pair");
    if (gt_scale > 0)
      for (auto& p : pairs) p.gt_scale = gt_scale;
    return pairs;
  }
  std::vector<fs::path> folders{dir};
  std::vector<fs::path> subs;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_directory()) subs.push_back(e.path());
  std::sort(subs.begin(), subs.end());
  folders.insert(folders.end(), subs.begin(), subs.end());
  std::vector<EvalPair> pairs;
  for (const auto& f : folders) {
    EvalPair p;
    p.name = f == dir ? dir.filename().string() : f.filename().string();
    if (middlebury_pair(f, p)) pairs.push_back(p);
  }
  if (pairs.empty())
    throw FileError(dir_s + ": no pairs found (expected pairs.txt, KITTI image_2/image_3/disp_noc_0, or "
                            "Middlebury folders with imK.png, imJ.png, dispK.png)");
  if (!(gt_scale > 0))
    throw FileError(dir_s + ": Middlebury layout: give --gt-scale (GT value per pixel of disparity) or a manifest");
  for (auto& p : pairs) p.gt_scale = gt_scale;
  return pairs;
}

std::vector<PairOutcome> run_pairs(const std::vector<EvalPair>& pairs, int threads,
                                   const std::function<PairOutcome(const EvalPair&)>& fn, std::ostream& progress,
                                   bool tty) {
  std::vector<PairOutcome> out(pairs.size());
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::size_t done = 0;
  auto report = [&](const std::string& name) {
    const std::size_t n = pairs.size();
    if (tty) {
      constexpr int kBar = 30;
      const int fill = static_cast<int>(kBar * done / n);
      progress << fmt::format("\r[{}{}] {}/{} {:<20.20}", std::string(static_cast<std::size_t>(fill), '#'),
                              std::string(static_cast<std::size_t>(kBar - fill), '.'), done, n, name);
      if (done == n) progress << '\n';
    } else {
      progress << fmt::format("eval-set: {}/{} {}\n", done, n, name);
    }
    progress.flush();
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < pairs.size(); i = next++) {
      PairOutcome o;
      try {
        o = fn(pairs[i]);
      } catch (const std::exception& e) {
        o.error = e.what();
      }
      std::lock_guard<std::mutex> lock(mu);
      out[i] = std::move(o);
      ++done;
      report(pairs[i].name);
    }
  };
  if (tty) report(pairs.empty() ? "" : pairs.front().name);  // the empty bar
  const int n = std::max(1, std::min<int>(threads, static_cast<int>(pairs.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < n; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return out;
}

EvalMean mean_of(const std::vector<PairOutcome>& outcomes) {
  EvalMean m;
  for (const auto& o : outcomes) {
    if (!o.error.empty()) continue;
    ++m.pairs;
    m.interpolated += o.eval.error_interpolated_pct();
    m.estimated += o.eval.error_estimated_pct();
    m.density += o.eval.density_pct();
    m.mae += o.eval.mae();
    m.bad1 += o.eval.bad1_pct();
    m.bad2 += o.eval.bad2_pct();
    m.ms += o.ms;
  }
  if (m.pairs > 0)
    for (double* v : {&m.interpolated, &m.estimated, &m.density, &m.mae, &m.bad1, &m.bad2, &m.ms}) *v /= m.pairs;
  return m;
}

std::string table_text(const std::vector<EvalPair>& pairs, const std::vector<PairOutcome>& outcomes) {
  std::size_t wname = 4;
  for (const auto& p : pairs) wname = std::max(wname, p.name.size());
  std::string s = fmt::format("{:<{}} {:>9} {:>4} {:>8} {:>8} {:>8} {:>7} {:>7} {:>7} {:>9}\n", "pair", wname, "size",
                              "D", "interp%", "est%", "dens%", "MAE", "bad1%", "bad2%", "time ms");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairOutcome& o = outcomes[i];
    if (!o.error.empty()) {
      s += fmt::format("{:<{}} failed: {}\n", pairs[i].name, wname, o.error);
      continue;
    }
    const EvalResult& e = o.eval;
    s += fmt::format("{:<{}} {:>9} {:>4} {:>8.2f} {:>8.2f} {:>8.2f} {:>7.3f} {:>7.2f} {:>7.2f} {:>9.1f}\n",
                     pairs[i].name, wname, fmt::format("{}x{}", o.width, o.height), o.disparities,
                     e.error_interpolated_pct(), e.error_estimated_pct(), e.density_pct(), e.mae(), e.bad1_pct(),
                     e.bad2_pct(), o.ms);
  }
  const EvalMean m = mean_of(outcomes);
  s += fmt::format("{:<{}} {:>9} {:>4} {:>8.2f} {:>8.2f} {:>8.2f} {:>7.3f} {:>7.2f} {:>7.2f} {:>9.1f}\n",
                   fmt::format("mean ({})", m.pairs), wname, "", "", m.interpolated, m.estimated, m.density, m.mae,
                   m.bad1, m.bad2, m.ms);
  return s;
}

std::string csv_text(const std::vector<EvalPair>& pairs, const std::vector<PairOutcome>& outcomes) {
  std::string s = "pair,width,height,disparities,error_interpolated_pct,error_estimated_pct,density_pct,mae,"
                  "bad1_pct,bad2_pct,time_ms\n";
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairOutcome& o = outcomes[i];
    if (!o.error.empty()) continue;
    const EvalResult& e = o.eval;
    s += fmt::format("{},{},{},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.1f}\n", pairs[i].name, o.width,
                     o.height, o.disparities, e.error_interpolated_pct(), e.error_estimated_pct(), e.density_pct(),
                     e.mae(), e.bad1_pct(), e.bad2_pct(), o.ms);
  }
  const EvalMean m = mean_of(outcomes);
  s += fmt::format("mean,,,,{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.1f}\n", m.interpolated, m.estimated,
                   m.density, m.mae, m.bad1, m.bad2, m.ms);
  return s;
}

}  // namespace elas
