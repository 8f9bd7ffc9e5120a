// Benchmarks of the stereo pipeline at 640x480 on a synthetic textured pair:
// rectify, SGBM and BM disparity, reprojection (against cv::reprojectImageTo3D
// in the same process) and the whole pipeline, on one core and on all cores.
#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/utility.hpp>

#include "engine/common/stopwatch.h"
#include "engine/stereo/stereo_pipeline.h"
#include "tests/stereo/synthetic_stereo.h"

namespace {

using namespace nadir;

constexpr int kWidth = 640, kHeight = 480;

// A ground plane at 3.5 m with a raised block at 3.0 m: realistic disparity
// edges and occlusions for the matchers, all inside 64 disparities.
struct Fixture {
  StereoCalibration calib = make_ideal_stereo_rig(kWidth, kHeight, 50, 0.24);
  testing::StereoPair pair;
  Fixture() {
    static const testing::Texture ground(kWidth + 160, kHeight + 16, 1);
    static const testing::Texture block(kWidth + 160, kHeight + 16, 2);
    const double f_px = calib.K1.at<double>(0, 0);
    testing::Layer raised = testing::textured_plane(f_px, 0.24, 3.0, &block);
    raised.covers = [](double u, double v) { return u > 250 && u < 450 && v > 150 && v < 350; };
    pair = testing::render_layers(kWidth, kHeight,
                                  {testing::textured_plane(f_px, 0.24, 3.5, &ground), raised});
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

StereoParams params(StereoAlgorithm algorithm) {
  StereoParams p;
  p.algorithm = algorithm;
  return p;
}

// state.range(0) = OpenCV threads (1 = the "one core" figures).
void set_threads(benchmark::State& state) { cv::setNumThreads(int(state.range(0))); }

void BM_Rectify(benchmark::State& state) {
  set_threads(state);
  const StereoPipeline pipeline(fixture().calib, {});
  cv::Mat left_rect, left_grey, right_grey;
  for (auto _ : state) {
    if (!pipeline.rectify(fixture().pair.left, fixture().pair.right, left_rect, left_grey,
                          right_grey))
      state.SkipWithError("rectify failed");
    benchmark::DoNotOptimize(right_grey.data);
  }
}

void disparity_bench(benchmark::State& state, StereoAlgorithm algorithm) {
  set_threads(state);
  const StereoPipeline pipeline(fixture().calib, params(algorithm));
  cv::Mat disp;
  for (auto _ : state) {
    if (!pipeline.disparity(fixture().pair.left, fixture().pair.right, disp))
      state.SkipWithError("disparity failed");
    benchmark::DoNotOptimize(disp.data);
  }
  state.counters["valid_pct"] = 100.0 * cv::countNonZero(disp > 0) / (kWidth * kHeight);
}
void BM_DisparitySGBM(benchmark::State& state) { disparity_bench(state, StereoAlgorithm::SGBM); }
void BM_DisparityBM(benchmark::State& state) { disparity_bench(state, StereoAlgorithm::BM); }

// Ours (disparity -> PointCloud with colour and depth filter) against
// OpenCV's reprojectImageTo3D (disparity -> float XYZ image only), timed in
// the same process: ratio < 1 means ours is faster although it does more.
void BM_Reproject(benchmark::State& state) {
  set_threads(state);
  const StereoPipeline pipeline(fixture().calib, {});
  cv::Mat disp;
  pipeline.disparity(fixture().pair.left, fixture().pair.right, disp);
  constexpr int kBaselineRuns = 20;
  Stopwatch baseline;
  cv::Mat xyz;
  for (int i = 0; i < kBaselineRuns; ++i) {
    cv::Mat disp_px;
    disp.convertTo(disp_px, CV_32F, 1.0 / 16);
    cv::reprojectImageTo3D(disp_px, xyz, pipeline.Q(), true);
    benchmark::DoNotOptimize(xyz.data);
  }
  const double baseline_ms = baseline.elapsed_ms() / kBaselineRuns;
  Stopwatch ours;
  std::size_t points = 0;
  for (auto _ : state) {
    Expected<PointCloud> cloud = pipeline.reproject(disp, fixture().pair.left);
    points = cloud ? cloud->points.size() : 0;
    benchmark::DoNotOptimize(points);
  }
  const double ours_ms = ours.elapsed_ms() / double(state.iterations());
  state.counters["points"] = double(points);
  state.counters["cv_reproject_ms"] = baseline_ms;
  state.counters["ratio_vs_cv"] = ours_ms / baseline_ms;
}

void pipeline_bench(benchmark::State& state, StereoAlgorithm algorithm) {
  set_threads(state);
  const StereoPipeline pipeline(fixture().calib, params(algorithm));
  StereoTimings t;
  double density = 0;
  for (auto _ : state) {
    Expected<PointCloud> cloud = pipeline.compute(fixture().pair.left, fixture().pair.right, &t);
    if (!cloud) {
      state.SkipWithError(cloud.error().message.c_str());
      break;
    }
    density = cloud->density();
  }
  state.counters["density_pct"] = 100 * density;
  state.counters["rectify_ms"] = t.rectify_ms;
  state.counters["disparity_ms"] = t.disparity_ms;
  state.counters["reproject_ms"] = t.reproject_ms;
}
void BM_PipelineSGBM(benchmark::State& state) { pipeline_bench(state, StereoAlgorithm::SGBM); }
void BM_PipelineBM(benchmark::State& state) { pipeline_bench(state, StereoAlgorithm::BM); }

const int kAllThreads = std::max(1, cv::getNumberOfCPUs());

BENCHMARK(BM_Rectify)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DisparitySGBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DisparityBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Reproject)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineSGBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PipelineBM)->Arg(1)->Arg(kAllThreads)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
