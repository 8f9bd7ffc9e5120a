// The capture path at 640x480 on the default mission scene: rendering (the
// simulator's own cost, reported apart), stereo disparity + reprojection with
// SGBM and with BM, and the site analysis of the resulting cloud.
#include <benchmark/benchmark.h>

#include "engine/analysis/site_analysis.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"

namespace {

using namespace nadir;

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
  static const sim::StereoFrame f = sim::render_stereo(world());
  return f;
}

StereoPipeline make_pipeline(StereoAlgorithm algorithm) {
  const sim::SceneSpec& s = world().spec;
  const StereoCalibration calib =
      make_ideal_stereo_rig(s.stereo.width_px, s.stereo.height_px, s.stereo.hfov_deg, s.stereo.baseline_m);
  StereoParams base;
  base.algorithm = algorithm;
  return StereoPipeline(calib, stereo_params_for_depth_range(calib, 0.8, s.uav.altitude_m + 0.7, base));
}

void BM_RenderStereoPair(benchmark::State& state) {
  sim::RenderOptions options;
  options.threads = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(sim::render_stereo(world(), options));
}
BENCHMARK(BM_RenderStereoPair)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void stereo_and_analysis(benchmark::State& state, StereoAlgorithm algorithm) {
  const StereoPipeline pipeline = make_pipeline(algorithm);
  const AnalysisParams params;
  double stereo_ms = 0, analysis_ms = 0;
  for (auto _ : state) {
    StereoTimings t;
    auto cloud = pipeline.compute(frame().left, frame().right, &t);
    const SiteAnalysis a = analyze_cloud(*cloud, params);
    stereo_ms += t.total_ms;
    analysis_ms += a.timings.total_ms;
    benchmark::DoNotOptimize(a);
  }
  state.counters["stereo_ms"] = stereo_ms / double(state.iterations());
  state.counters["analysis_ms"] = analysis_ms / double(state.iterations());
}

void BM_StereoAndAnalysis_SGBM(benchmark::State& state) {
  stereo_and_analysis(state, StereoAlgorithm::SGBM);
}
BENCHMARK(BM_StereoAndAnalysis_SGBM)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_StereoAndAnalysis_BM(benchmark::State& state) {
  stereo_and_analysis(state, StereoAlgorithm::BM);
}
BENCHMARK(BM_StereoAndAnalysis_BM)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
