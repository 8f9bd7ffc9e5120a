// Simulator rendering cost: the left stereo image (640x480) and the nadir
// tracking image (1280x720), single-threaded and on 2 threads, plus building
// the world (terrain generation).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"

namespace {

using namespace nadir::sim;

const World& mission_world() {
  static const World world = [] {
    nadir::Expected<SceneSpec> spec = load_scene("mission_default");
    if (!spec) {
      std::fprintf(stderr, "bench_sim: %s\n", spec.error().message.c_str());
      std::exit(1);
    }
    spec->robot_placement.state = RobotState::kOnGround;
    spec->robot_placement.position_m = {0.3, 0.0};
    nadir::Expected<World> w = World::build(*spec);
    if (!w) {
      std::fprintf(stderr, "bench_sim: %s\n", w.error().message.c_str());
      std::exit(1);
    }
    return std::move(*w);
  }();
  return world;
}

void BM_BuildWorld(benchmark::State& state) {
  const SceneSpec spec = mission_world().spec;
  for (auto _ : state) benchmark::DoNotOptimize(World::build(spec));
}
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond);

void BM_RenderLeft640x480(benchmark::State& state) {
  const World& w = mission_world();
  RenderOptions o;
  o.threads = int(state.range(0));
  const Pinhole cam = stereo_pinhole(w.spec);
  const CameraPose pose = stereo_left_pose(w.uav.pose(), w.spec.stereo.baseline_m);
  for (auto _ : state) benchmark::DoNotOptimize(render_view(w, cam, pose, o, 1));
}
BENCHMARK(BM_RenderLeft640x480)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_RenderNadir1280x720(benchmark::State& state) {
  const World& w = mission_world();
  RenderOptions o;
  o.threads = int(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(render_nadir(w, o));
}
BENCHMARK(BM_RenderNadir1280x720)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
