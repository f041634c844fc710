// Times the reference model stage by stage on one stereo pair, with one
// thread and with all threads: the CPU backend's speed, measured outside
// the tests. Default pair: Aloe at half size (opencv-doc).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <fmt/core.h>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "elas/delaunay.hpp"
#include "elas/pipeline.hpp"
#include "image_io.hpp"

int main(int argc, char** argv) {
  CLI::App app{"elas-bench-model: per-stage time of the reference model"};
  std::string left = "/usr/share/doc/opencv-doc/examples/data/aloeL.jpg";
  std::string right = "/usr/share/doc/opencv-doc/examples/data/aloeR.jpg";
  double scale = 0.5;
  int disparities = 128, repeat = 5;
  bool grid_only = false, as_json = false;
  app.add_option("--left", left)->capture_default_str();
  app.add_option("--right", right)->capture_default_str();
  app.add_option("--scale", scale)->capture_default_str();
  app.add_option("--disparities", disparities)->capture_default_str();
  app.add_option("--repeat", repeat, "runs per thread count; the median is printed")->capture_default_str();
  app.add_flag("--grid-only", grid_only);
  app.add_flag("--json", as_json);
  CLI11_PARSE(app, argc, argv);
  try {
    const elas::ImageU8 l = elas::rescale(elas::read_gray(left), scale);
    const elas::ImageU8 r = elas::rescale(elas::read_gray(right), scale);
    elas::PipelineInputs in;
    in.left = &l;
    in.right = &r;
    if (!grid_only)
      in.triangulate = [](const std::vector<elas::SupportPoint>& pts) { return elas::delaunay_triangulate(pts); };
    const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    nlohmann::json out = {{"width", l.width}, {"height", l.height}, {"disparities", disparities}};
    fmt::print("{}x{}, D = {}, {} run(s) per column, median ms\n", l.width, l.height, disparities, repeat);
    std::vector<int> thread_counts = {1};
    if (all > 1) thread_counts.push_back(all);
    std::map<int, std::vector<elas::StageTime>> medians;
    for (int t : thread_counts) {
      elas::PipelineParams p;
      elas::set_disparities(p, disparities);
      p.threads = t;
      p.grid_only = grid_only;
      std::vector<std::vector<double>> samples;
      std::vector<std::string> names;
      for (int i = 0; i < repeat; ++i) {
        const elas::PipelineResult res = elas::run_pipeline(in, p);
        if (names.empty())
          for (const auto& s : res.stages) names.push_back(s.name);
        samples.resize(names.size() + 1);
        for (std::size_t k = 0; k < names.size(); ++k) samples[k].push_back(res.stages[k].ms);
        samples[names.size()].push_back(res.total_ms());
      }
      names.push_back("total");
      for (std::size_t k = 0; k < names.size(); ++k) {
        auto& v = samples[k];
        std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
        medians[t].push_back({names[k], v[v.size() / 2]});
      }
    }
    fmt::print("{:<24}", "stage");
    for (int t : thread_counts) fmt::print(" {:>10}", fmt::format("{} thr", t));
    fmt::print("\n");
    for (std::size_t k = 0; k < medians[1].size(); ++k) {
      fmt::print("{:<24}", medians[1][k].name);
      for (int t : thread_counts) {
        fmt::print(" {:>10.2f}", medians[t][k].ms);
        out["threads_" + std::to_string(t)][medians[t][k].name] = medians[t][k].ms;
      }
      fmt::print("\n");
    }
    if (as_json) fmt::print("{}\n", out.dump(2));
  } catch (const std::exception& e) {
    fmt::print(stderr, "elas-bench-model: {}\n", e.what());
    return 2;
  }
  return 0;
}
