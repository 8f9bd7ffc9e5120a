// The capture path at 640x480 on the default mission scene, stage by stage:
// rendering (the simulator's own cost, reported apart), rectification,
// disparity over the scene's disparity range for each matcher setting,
// reprojection, the site analysis, and the whole stereo + reprojection +
// analysis path.
//
// Matcher settings: --settings=before,chosen (the default) names them as
// experiment-stereo does: "before" = the settings up to issue 16 (MODE_SGBM,
// no band recovery), "chosen" = today's defaults, or a spec such as
// 'mode=3way;band=1;p2=32'. BM is measured too.
//
// Baseline, measured in the same process: OpenCV's StereoSGBM with 64
// disparities (block 5, MODE_SGBM) on one thread on the same rectified pair.
// Every disparity and capture-path benchmark reports ratio_vs_sgbm64 = its
// time / the baseline's. The target for stereo + reprojection + analysis is
// 60 ms CPU (issue 14; within_target_cpu; CPU time is what counts when other
// processes share the cores, and it includes every thread's). The summary at
// the end lists each stage's wall and CPU time and its CPU time over the
// baseline's.
//
// Arg = OpenCV threads: 1 (the "one core" figures) and all cores (how the
// mission runs it). MODE_SGBM is single-threaded either way; MODE_SGBM_3WAY
// splits the rows over the threads.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>
#include <sstream>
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
#include "engine/stereo/stereo_settings.h"

namespace {

using namespace nadir;

constexpr double kTargetMs = 60;
constexpr int kInterleavedRounds = 15;
// The baseline's CPU time on this machine when idle (README, "Capture path"),
// to turn the load-independent ratios into milliseconds.
constexpr double kIdleBaselineMs = 42.5;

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

// The matcher settings measured (from --settings), BM last.
std::vector<NamedStereoSettings>& settings() {
  static std::vector<NamedStereoSettings> s;
  return s;
}

// The mission's disparity range: from just under the highest cable (0.8 m)
// to past the ground below the hover.
StereoParams scene_params(const NamedStereoSettings& settings) {
  return mission_stereo_params(calib(), world().spec.uav.altitude_m, settings);
}

const StereoPipeline& pipeline(std::size_t setting) {
  static std::vector<std::unique_ptr<StereoPipeline>> pipelines;
  if (pipelines.empty())
    for (const NamedStereoSettings& s : settings())
      pipelines.push_back(std::make_unique<StereoPipeline>(calib(), scene_params(s)));
  return *pipelines.at(setting);
}

struct Rectified {
  cv::Mat left, left_grey, right_grey;
};
const Rectified& rectified() {
  static const Rectified r = [] {
    Rectified x;
    if (!pipeline(0).rectify(frame().left, frame().right, x.left, x.left_grey, x.right_grey))
      throw std::runtime_error("rectify failed");
    return x;
  }();
  return r;
}

const cv::Mat& disparity(std::size_t setting) {
  static std::vector<cv::Mat> d;
  if (d.empty())
    for (std::size_t i = 0; i < settings().size(); ++i) {
      d.emplace_back();
      pipeline(i).disparity(rectified().left_grey, rectified().right_grey, d.back());
    }
  return d.at(setting);
}

// Mean wall and CPU time a run, and the least CPU time of any run: on a
// loaded machine other processes only ever add to a run's CPU time (cache
// and core sharing), so the minimum is the steadiest figure of the cost.
struct Times {
  double wall_ms = 0, cpu_ms = 0, cpu_min_ms = 0;
};

// Least CPU time of one iteration, for the benchmarks that time each.
struct MinCpu {
  double best = 1e30, t0 = 0;
  void start() { t0 = cpu_ms(); }
  void stop() { best = std::min(best, cpu_ms() - t0); }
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
    for (int i = 0; i < 15; ++i) {
      const Timer t;
      sgbm->compute(rectified().left_grey, rectified().right_grey, d);
      wall.push_back(t.wall_ms());
      cpu.push_back(t.cpu_elapsed_ms());
    }
    cv::setNumThreads(saved);
    const double least = *std::min_element(cpu.begin(), cpu.end());
    std::nth_element(wall.begin(), wall.begin() + 7, wall.end());
    std::nth_element(cpu.begin(), cpu.begin() + 7, cpu.end());
    return Times{wall[7], cpu[7], least};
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
  disparity(0);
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
void record(benchmark::State& state, const std::string& name, const Timer& t, bool ratio = true,
            double cpu_min_ms = 0) {
  const double n = double(std::max<benchmark::IterationCount>(1, state.iterations()));
  const Times times{t.wall_ms() / n, t.cpu_elapsed_ms() / n, cpu_min_ms};
  if (cpu_min_ms > 0) state.counters["cpu_min_ms"] = cpu_min_ms;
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
    if (!pipeline(0).rectify(frame().left, frame().right, l, lg, rg))
      state.SkipWithError("rectify failed");
    benchmark::DoNotOptimize(rg.data);
  }
  record(state, "rectify", sw);
}

void disparity_bench(benchmark::State& state, std::size_t setting) {
  set_threads(state);
  const StereoPipeline& p = pipeline(setting);
  cv::Mat d;
  MinCpu least;
  const Timer sw;
  for (auto _ : state) {
    least.start();
    if (!p.disparity(rectified().left_grey, rectified().right_grey, d))
      state.SkipWithError("disparity failed");
    benchmark::DoNotOptimize(d.data);
    least.stop();
  }
  const StereoParams params = scene_params(settings()[setting]);
  state.counters["num_disparities"] = params.num_disparities;
  state.counters["valid_pct"] =
      100.0 * cv::countNonZero(d >= params.min_disparity_px * 16) / double(d.total());
  record(state, "disparity, " + settings()[setting].name, sw, true, least.best);
}

void BM_Reproject(benchmark::State& state) {
  set_threads(state);
  const StereoPipeline& p = pipeline(0);
  std::size_t points = 0;
  const Timer sw;
  for (auto _ : state) {
    Expected<PointCloud> cloud = p.reproject(disparity(0), rectified().left);
    points = cloud ? cloud->points.size() : 0;
    benchmark::DoNotOptimize(points);
  }
  state.counters["points"] = double(points);
  record(state, "reprojection", sw, false);
}

void BM_Analysis(benchmark::State& state) {
  set_threads(state);
  const PointCloud cloud = *pipeline(0).reproject(disparity(0), rectified().left);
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
void capture_path(benchmark::State& state, std::size_t setting) {
  set_threads(state);
  const StereoPipeline& p = pipeline(setting);
  const AnalysisParams params;
  double rectify = 0, disp = 0, reproj = 0, analysis = 0, density = 0;
  MinCpu least;
  const Timer sw;
  for (auto _ : state) {
    least.start();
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
    least.stop();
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
  state.counters["within_target_cpu_min"] = least.best < kTargetMs;
  record(state, "total stereo+reprojection+analysis, " + settings()[setting].name, sw, true,
         least.best);
}

const int kAllThreads = std::max(2, cv::getNumberOfCPUs());

// One capture (stereo + reprojection + analysis) of a setting, CPU ms.
double capture_cpu_ms(std::size_t setting) {
  const double t0 = cpu_ms();
  Expected<PointCloud> cloud = pipeline(setting).compute(frame().left, frame().right);
  if (!cloud) return -1;
  const SiteAnalysis a = analyze_cloud(*cloud, AnalysisParams{});
  benchmark::DoNotOptimize(a);
  return cpu_ms() - t0;
}

// The baseline matcher once, CPU ms.
double baseline_cpu_ms() {
  static cv::Ptr<cv::StereoSGBM> sgbm =
      cv::StereoSGBM::create(0, 64, 5, 8 * 25, 32 * 25, 1, 63, 10, 0, 0, cv::StereoSGBM::MODE_SGBM);
  cv::Mat d;
  const int saved = cv::getNumThreads();
  cv::setNumThreads(1);
  const double t0 = cpu_ms();
  sgbm->compute(rectified().left_grey, rectified().right_grey, d);
  const double ms = cpu_ms() - t0;
  cv::setNumThreads(saved);
  return ms;
}

// Every setting's capture path and the baseline in turn, round after round:
// each round sees the same machine load, so the medians of the per-round
// ratios to the baseline compare the settings fairly on a shared machine.
struct Interleaved {
  std::vector<std::vector<double>> ms, ratio;  // per setting, per round
  std::vector<double> baseline_ms;
};
Interleaved& interleaved() {
  static Interleaved i;
  return i;
}

void BM_CapturePathInterleaved(benchmark::State& state) {
  set_threads(state);
  Interleaved& out = interleaved();
  out.ms.assign(settings().size(), {});
  out.ratio.assign(settings().size(), {});
  out.baseline_ms.clear();
  for (auto _ : state) {
    const double base = baseline_cpu_ms();
    out.baseline_ms.push_back(base);
    for (std::size_t i = 0; i < settings().size(); ++i) {
      const double ms = capture_cpu_ms(i);
      out.ms[i].push_back(ms);
      out.ratio[i].push_back(ms / base);
    }
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

void print_interleaved() {
  const Interleaved& in = interleaved();
  if (in.baseline_ms.empty()) return;
  const double base_min = *std::min_element(in.baseline_ms.begin(), in.baseline_ms.end());
  std::printf(
      "\nInterleaved, %zu rounds (each round: the baseline, then every setting's stereo + "
      "reprojection + analysis, CPU time):\n  %-40s %10s %10s %12s %12s\n",
      in.baseline_ms.size(), "setting", "median ms", "least ms", "median/base", "est. idle ms");
  std::printf("  %-40s %10.1f %10.1f %12.2f %12.1f\n", "baseline OpenCV SGBM 64, 1 thread",
              median(in.baseline_ms), base_min, 1.0, kIdleBaselineMs);
  for (std::size_t i = 0; i < settings().size(); ++i) {
    const double least = *std::min_element(in.ms[i].begin(), in.ms[i].end());
    std::printf("  %-40s %10.1f %10.1f %12.2f %12.1f\n", settings()[i].name.c_str(),
                median(in.ms[i]), least, median(in.ratio[i]),
                median(in.ratio[i]) * kIdleBaselineMs);
  }
  std::printf(
      "  est. idle ms = median ratio x %.1f ms, the baseline's CPU time on this machine when "
      "idle (README)\n",
      kIdleBaselineMs);
}

void register_benchmarks() {
  auto ms = [](benchmark::internal::Benchmark* b) {
    return b->Unit(benchmark::kMillisecond)->UseRealTime();
  };
  ms(benchmark::RegisterBenchmark("BM_RenderStereoPair", BM_RenderStereoPair)->Arg(1)->Arg(2));
  ms(benchmark::RegisterBenchmark("BM_BaselineOpenCvSgbm64", BM_BaselineOpenCvSgbm64)->Arg(1));
  ms(benchmark::RegisterBenchmark("BM_Rectify", BM_Rectify)->Arg(1));
  for (std::size_t i = 0; i < settings().size(); ++i)
    ms(benchmark::RegisterBenchmark(("BM_Disparity/" + settings()[i].name).c_str(),
                                    [i](benchmark::State& s) { disparity_bench(s, i); })
           ->Arg(1)
           ->Arg(kAllThreads));
  ms(benchmark::RegisterBenchmark("BM_CapturePathInterleaved", BM_CapturePathInterleaved)
         ->Arg(1)
         ->Iterations(kInterleavedRounds));
  ms(benchmark::RegisterBenchmark("BM_Reproject", BM_Reproject)->Arg(1));
  ms(benchmark::RegisterBenchmark("BM_Analysis", BM_Analysis)->Arg(1)->Arg(kAllThreads));
  for (std::size_t i = 0; i < settings().size(); ++i)
    ms(benchmark::RegisterBenchmark(("BM_CapturePath/" + settings()[i].name).c_str(),
                                    [i](benchmark::State& s) { capture_path(s, i); })
           ->Arg(1)
           ->Arg(kAllThreads));
}

// Takes --settings=a,b,c out of argv (Google Benchmark rejects unknown flags).
bool read_settings(int& argc, char** argv) {
  std::string list = "before,chosen";
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--settings=", 0) == 0)
      list = a.substr(11);
    else
      argv[out++] = argv[i];
  }
  argc = out;
  std::stringstream ss(list + ",alg=bm");
  std::string name;
  while (std::getline(ss, name, ',')) {
    Expected<NamedStereoSettings> s = parse_stereo_settings(name);
    if (!s) {
      std::fprintf(stderr, "bench_capture: --settings: %s\n", s.error().message.c_str());
      return false;
    }
    if (name == "alg=bm") s->name = "BM";
    settings().push_back(*s);
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (!read_settings(argc, argv)) return 1;
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  print_interleaved();
  if (summary().empty()) return 0;
  const Times base = baseline_sgbm64();
  const StereoParams range = scene_params(settings()[0]);
  std::printf("\nCapture path at %dx%d, mission_default (%d disparities from %d):\n",
              world().spec.stereo.width_px, world().spec.stereo.height_px, range.num_disparities,
              range.min_disparity_px);
  std::printf("  %-66s %8s %8s %8s %8s %8s\n", "stage", "wall ms", "cpu ms", "cpu/base", "cpu min",
              "min/base");
  for (const auto& [name, t] : summary()) {
    std::printf("  %-66s %8.1f %8.1f %8.2f", name.c_str(), t.wall_ms, t.cpu_ms,
                t.cpu_ms / base.cpu_ms);
    if (t.cpu_min_ms > 0) std::printf(" %8.1f %8.2f", t.cpu_min_ms, t.cpu_min_ms / base.cpu_min_ms);
    std::printf("\n");
  }
  std::printf(
      "  baseline: OpenCV SGBM, 64 disparities, 1 thread, same pair: %.1f ms wall, %.1f ms "
      "cpu (median of 15), %.1f ms cpu (least of 15)\n",
      base.wall_ms, base.cpu_ms, base.cpu_min_ms);
  std::printf("  target for stereo + reprojection + analysis: < %.0f ms CPU\n", kTargetMs);
  std::printf("  settings:\n");
  for (const NamedStereoSettings& s : settings())
    std::printf("    %-12s %s\n", s.name.c_str(), s.spec.c_str());
  return 0;
}
