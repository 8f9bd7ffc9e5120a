// The capture path at 640x480 on the default mission scene, stage by stage:
// rendering (the simulator's own cost, reported apart), rectification, SGBM
// and BM disparity over the scene's disparity range, reprojection, the site
// analysis, and the whole stereo + reprojection + analysis path.
//
// Baseline, measured in the same process: OpenCV's StereoSGBM with 64
// disparities (block 5, MODE_SGBM) on one thread on the same rectified pair,
// which the issue quotes at about 35 ms on this machine. Every disparity and
// capture-path benchmark reports ratio_vs_sgbm64 = its time / the baseline's.
// The target for stereo + reprojection + analysis is 100 ms
// (within_target_wall, and within_target_cpu: CPU time, which is what counts
// when other processes share the cores). The summary at the end lists each
// stage's wall and CPU time and its CPU time over the baseline's.
//
// Arg = OpenCV threads: 1 (the "one core" figures) and all cores (how the
// mission runs it). SGBM in MODE_SGBM is single-threaded either way.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/analysis/site_analysis.h"
#include "engine/common/stopwatch.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace {

using namespace nadir;

constexpr double kTargetMs = 100;

// Process CPU time (ms): on a shared machine, the cost of a single-threaded
// stage without the time other processes took the core away.
double cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

// Wall and CPU time since construction.
struct Timer {
  Stopwatch wall;
  double cpu0 = cpu_ms();
  double wall_ms() const { return wall.elapsed_ms(); }
  double cpu_elapsed_ms() const { return cpu_ms() - cpu0; }
};

const sim::World& world() {
  static const sim::World w = [] {
    auto spec = sim::load_scene("mission_default");
    if (!spec) throw std::runtime_error(spec.error().message);
    auto built = sim::World::build(*spec);
    if (!built) throw std::runtime_error(built.error().message);
    return std::move(built).value();
  }();
  return w;
}

const sim::StereoFrame& frame() {
  static const sim::StereoFrame f = [] {
    sim::RenderOptions o;
    o.threads = 2;
    return sim::render_stereo(world(), o);
  }();
  return f;
}

const StereoCalibration& calib() {
  static const StereoCalibration c = [] {
    const sim::SceneSpec& s = world().spec;
    return make_ideal_stereo_rig(s.stereo.width_px, s.stereo.height_px, s.stereo.hfov_deg,
                                 s.stereo.baseline_m);
  }();
  return c;
}

// The mission's settings: the disparity range from just under the highest
// cable (0.8 m) to past the ground below the hover.
StereoParams scene_params(StereoAlgorithm algorithm) {
  StereoParams base;
  base.algorithm = algorithm;
  return stereo_params_for_depth_range(calib(), 0.8, world().spec.uav.altitude_m + 0.7, base);
}

const StereoPipeline& pipeline(StereoAlgorithm algorithm) {
  static const StereoPipeline sgbm(calib(), scene_params(StereoAlgorithm::SGBM));
  static const StereoPipeline bm(calib(), scene_params(StereoAlgorithm::BM));
  return algorithm == StereoAlgorithm::SGBM ? sgbm : bm;
}

struct Rectified {
  cv::Mat left, left_grey, right_grey;
};
const Rectified& rectified() {
  static const Rectified r = [] {
    Rectified x;
    if (!pipeline(StereoAlgorithm::SGBM)
             .rectify(frame().left, frame().right, x.left, x.left_grey, x.right_grey))
      throw std::runtime_error("rectify failed");
    return x;
  }();
  return r;
}

const cv::Mat& disparity(StereoAlgorithm algorithm) {
  static const cv::Mat sgbm = [] {
    cv::Mat d;
    pipeline(StereoAlgorithm::SGBM).disparity(rectified().left_grey, rectified().right_grey, d);
    return d;
  }();
  static const cv::Mat bm = [] {
    cv::Mat d;
    pipeline(StereoAlgorithm::BM).disparity(rectified().left_grey, rectified().right_grey, d);
    return d;
  }();
  return algorithm == StereoAlgorithm::SGBM ? sgbm : bm;
}

struct Times {
  double wall_ms = 0, cpu_ms = 0;
};

// OpenCV SGBM, 64 disparities, one thread: median of 7 runs (wall and CPU),
// once a process.
const Times& baseline_sgbm64() {
  static const Times times = [] {
    const int saved = cv::getNumThreads();
    cv::setNumThreads(1);
    cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 63, 10, 0,
                                                          0, cv::StereoSGBM::MODE_SGBM);
    cv::Mat d;
    sgbm->compute(rectified().left_grey, rectified().right_grey, d);  // warm-up
    std::vector<double> wall, cpu;
    for (int i = 0; i < 7; ++i) {
      const Timer t;
      sgbm->compute(rectified().left_grey, rectified().right_grey, d);
      wall.push_back(t.wall_ms());
      cpu.push_back(t.cpu_elapsed_ms());
    }
    cv::setNumThreads(saved);
    std::nth_element(wall.begin(), wall.begin() + 3, wall.end());
    std::nth_element(cpu.begin(), cpu.begin() + 3, cpu.end());
    return Times{wall[3], cpu[3]};
  }();
  return times;
}

// Mean times a run, in the order measured, for the summary printed after
// the benchmarks.
std::vector<std::pair<std::string, Times>>& summary() {
  static std::vector<std::pair<std::string, Times>> s;
  return s;
}

// Everything shared is built and the baseline measured before any timing.
void warm_up() {
  baseline_sgbm64();
  disparity(StereoAlgorithm::SGBM);
  disparity(StereoAlgorithm::BM);
}

void set_threads(benchmark::State& state) {
  warm_up();
  cv::setNumThreads(int(state.range(0)));
}

// The benchmark library calls each benchmark a few times while it settles the
// iteration count: the last call's figures replace the earlier ones.
void summarise(const std::string& name, const Times& times) {
  for (auto& [n, t] : summary())
    if (n == name) {
      t = times;
      return;
    }
  summary().emplace_back(name, times);
}

// Records a benchmark's mean wall and CPU time a run (t started before the loop).
void record(benchmark::State& state, const std::string& name, const Timer& t, bool ratio = true) {
  const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
  const Times times{t.wall_ms() / n, t.cpu_elapsed_ms() / n};
  summarise(name + (state.range(0) == 1 ? " (1 thread)" : " (all threads)"), times);
  state.counters["cpu_ms"] = times.cpu_ms;
  if (ratio) {
    state.counters["ratio_vs_sgbm64"] = times.wall_ms / baseline_sgbm64().wall_ms;
    state.counters["cpu_ratio_vs_sgbm64"] = times.cpu_ms / baseline_sgbm64().cpu_ms;
  }
}

void BM_RenderStereoPair(benchmark::State& state) {
  sim::RenderOptions options;
  options.threads = int(state.range(0));
  warm_up();
  const Timer sw;
  for (auto _ : state) benchmark::DoNotOptimize(sim::render_stereo(world(), options));
  const double n = double(state.iterations());
  summarise(
      "render left+right (simulator), " + std::to_string(state.range(0)) + " render thread(s)",
      Times{sw.wall_ms() / n, sw.cpu_elapsed_ms() / n});
}

void BM_BaselineOpenCvSgbm64(benchmark::State& state) {
  set_threads(state);
  cv::Ptr<cv::StereoSGBM> sgbm =
      cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 63, 10, 0, 0, cv::StereoSGBM::MODE_SGBM);
  cv::Mat d;
  const Timer sw;
  for (auto _ : state) {
    sgbm->compute(rectified().left_grey, rectified().right_grey, d);
    benchmark::DoNotOptimize(d.data);
  }
  record(state, "baseline OpenCV SGBM 64 disparities", sw);
}

void BM_Rectify(benchmark::State& state) {
  set_threads(state);
  cv::Mat l, lg, rg;
  const Timer sw;
  for (auto _ : state) {
    if (!pipeline(StereoAlgorithm::SGBM).rectify(frame().left, frame().right, l, lg, rg))
      state.SkipWithError("rectify failed");
    benchmark::DoNotOptimize(rg.data);
  }
  record(state, "rectify", sw);
}

void disparity_bench(benchmark::State& state, StereoAlgorithm algorithm, const char* name) {
  set_threads(state);
  const StereoPipeline& p = pipeline(algorithm);
  cv::Mat d;
  const Timer sw;
  for (auto _ : state) {
    if (!p.disparity(rectified().left_grey, rectified().right_grey, d))
      state.SkipWithError("disparity failed");
    benchmark::DoNotOptimize(d.data);
  }
  const StereoParams params = scene_params(algorithm);
  state.counters["num_disparities"] = params.num_disparities;
  state.counters["valid_pct"] =
      100.0 * cv::countNonZero(d >= params.min_disparity_px * 16) / double(d.total());
  record(state, name, sw);
}
void BM_DisparitySGBM(benchmark::State& state) {
  disparity_bench(state, StereoAlgorithm::SGBM, "SGBM disparity (scene range)");
}
void BM_DisparityBM(benchmark::State& state) {
  disparity_bench(state, StereoAlgorithm::BM, "BM disparity (scene range)");
}

void BM_Reproject(benchmark::State& state) {
  set_threads(state);
  const StereoPipeline& p = pipeline(StereoAlgorithm::SGBM);
  std::size_t points = 0;
  const Timer sw;
  for (auto _ : state) {
    Expected<PointCloud> cloud = p.reproject(disparity(StereoAlgorithm::SGBM), rectified().left);
    points = cloud ? cloud->points.size() : 0;
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = double(points);
  record(state, "reprojection", sw, false);
}

void BM_Analysis(benchmark::State& state) {
  set_threads(state);
  const PointCloud cloud = *pipeline(StereoAlgorithm::SGBM)
                                .reproject(disparity(StereoAlgorithm::SGBM), rectified().left);
  const AnalysisParams params;
  std::size_t cables = 0;
  const Timer sw;
  for (auto _ : state) {
    const SiteAnalysis a = analyze_cloud(cloud, params);
    cables = a.cables.cables.size();
    benchmark::DoNotOptimize(a);
  }
  state.counters["cables"] = double(cables);
  record(state, "analysis", sw, false);
}

// Rectify + disparity + reprojection + analysis: what a capture costs the
// mission once the images are in memory.
void capture_path(benchmark::State& state, StereoAlgorithm algorithm, const char* name) {
  set_threads(state);
  const StereoPipeline& p = pipeline(algorithm);
  const AnalysisParams params;
  double rectify = 0, disp = 0, reproj = 0, analysis = 0, density = 0;
  const Timer sw;
  for (auto _ : state) {
    StereoTimings t;
    Expected<PointCloud> cloud = p.compute(frame().left, frame().right, &t);
    if (!cloud) {
      state.SkipWithError(cloud.error().message.c_str());
      break;
    }
    const SiteAnalysis a = analyze_cloud(*cloud, params);
    rectify += t.rectify_ms;
    disp += t.disparity_ms;
    reproj += t.reproject_ms;
    analysis += a.timings.total_ms;
    density = cloud->density();
    benchmark::DoNotOptimize(a);
  }
  const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
  const double total = sw.wall_ms() / n;
  state.counters["rectify_ms"] = rectify / n;
  state.counters["disparity_ms"] = disp / n;
  state.counters["reproject_ms"] = reproj / n;
  state.counters["analysis_ms"] = analysis / n;
  state.counters["total_ms"] = total;
  state.counters["density_pct"] = 100 * density;
  // On a shared machine wall time includes the waits for a core; CPU time is
  // what the path costs on a core of its own.
  state.counters["within_target_wall"] = total < kTargetMs;
  state.counters["within_target_cpu"] = sw.cpu_elapsed_ms() / n < kTargetMs;
  record(state, name, sw);
}
void BM_CapturePathSGBM(benchmark::State& state) {
  capture_path(state, StereoAlgorithm::SGBM, "total stereo+reprojection+analysis, SGBM");
}
void BM_CapturePathBM(benchmark::State& state) {
  capture_path(state, StereoAlgorithm::BM, "total stereo+reprojection+analysis, BM");
}

const int kAllThreads = std::max(2, cv::getNumberOfCPUs());

BENCHMARK(BM_RenderStereoPair)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BaselineOpenCvSgbm64)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Rectify)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DisparitySGBM)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DisparityBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Reproject)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Analysis)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CapturePathSGBM)
    ->Arg(1)
    ->Arg(kAllThreads)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(BM_CapturePathBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (summary().empty()) return 0;
  const Times base = baseline_sgbm64();
  std::printf("\nCapture path at %dx%d, mission_default (SGBM %d disparities, BM %d):\n",
              world().spec.stereo.width_px, world().spec.stereo.height_px,
              scene_params(StereoAlgorithm::SGBM).num_disparities,
              scene_params(StereoAlgorithm::BM).num_disparities);
  std::printf("  %-56s %9s %9s %8s\n", "stage", "wall ms", "cpu ms", "cpu/base");
  for (const auto& [name, t] : summary())
    std::printf("  %-56s %9.1f %9.1f %8.2f\n", name.c_str(), t.wall_ms, t.cpu_ms,
                t.cpu_ms / base.cpu_ms);
  std::printf(
      "  baseline: OpenCV SGBM, 64 disparities, 1 thread, same pair: %.1f ms wall, %.1f ms "
      "cpu (median of 7)\n",
      base.wall_ms, base.cpu_ms);
  std::printf("  target for stereo + reprojection + analysis: < %.0f ms\n", kTargetMs);
  return 0;
}
