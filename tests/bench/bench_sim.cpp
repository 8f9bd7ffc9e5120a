// Simulator rendering cost on the mission's scene (robot on the ground in
// view): the stereo pair (640x480 x 2) and the nadir frame (1280x720), at yaw
// 0 and 45 (the mission's two views), the nadir frame also with vibration
// blur (5 sub-frames); each by the projected-cell renderer and by the
// reference ray caster as the baseline in the same run; the raster also on 2
// threads; and building the world (terrain generation).
//
// CPU time is the process's (every thread), the steadier figure on a shared
// machine; the summary gives the fastest iteration of each and the ratio.
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"

namespace {

using namespace nadir::sim;

double process_cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

World make_world(bool vibration, double yaw_deg) {
  nadir::Expected<SceneSpec> spec = load_scene("mission_default");
  if (!spec) {
    std::fprintf(stderr, "bench_sim: %s\n", spec.error().message.c_str());
    std::exit(1);
  }
  spec->robot_placement.state = RobotState::kOnGround;
  spec->robot_placement.position_m = {0.3, 0.0};
  spec->uav.vibration_enabled = vibration;
  spec->uav.yaw_deg = yaw_deg;
  nadir::Expected<World> w = World::build(*spec);
  if (!w) {
    std::fprintf(stderr, "bench_sim: %s\n", w.error().message.c_str());
    std::exit(1);
  }
  return std::move(*w);
}

// The first capture's view (yaw 0) and the second's, where tracking runs too
// (yaw 45: the cells' projections lie diagonally in the image).
const World& still_world(int yaw_deg = 0) {
  static const World w0 = make_world(false, 0), w45 = make_world(false, 45);
  return yaw_deg ? w45 : w0;
}
const World& vibrating_world() {
  static const World w = make_world(true, 45);
  return w;
}

// Fastest CPU time (ms) per benchmark name, for the summary.
std::map<std::string, double>& best_ms() {
  static std::map<std::string, double> m;
  return m;
}

template <typename Fn>
void timed(benchmark::State& state, const std::string& name, Fn&& fn) {
  double best = 1e300;
  for (auto _ : state) {
    const double t0 = process_cpu_ms();
    fn();
    best = std::min(best, process_cpu_ms() - t0);
  }
  state.counters["cpu_ms"] = best;
  double& b = best_ms().try_emplace(name, best).first->second;
  b = std::min(b, best);
}

// Args: {reference?, threads, yaw_deg}.
RenderOptions options(benchmark::State& state) {
  RenderOptions o;
  o.path = state.range(0) ? RenderPath::kRayCast : RenderPath::kRaster;
  o.threads = int(state.range(1));
  return o;
}

std::string label(const char* what, benchmark::State& state) {
  return std::string(what) + (state.range(2) ? " yaw 45" : "") +
         (state.range(0) ? " reference" : " raster") + (state.range(1) > 1 ? " 2 threads" : "");
}

void BM_StereoPair(benchmark::State& state) {
  const RenderOptions o = options(state);
  timed(state, label("stereo pair", state),
        [&] { benchmark::DoNotOptimize(render_stereo(still_world(int(state.range(2))), o)); });
}

void BM_Nadir(benchmark::State& state) {
  const RenderOptions o = options(state);
  timed(state, label("nadir still", state),
        [&] { benchmark::DoNotOptimize(render_nadir(still_world(int(state.range(2))), o)); });
}

void BM_NadirVibrating(benchmark::State& state) {
  const RenderOptions o = options(state);
  timed(state, label("nadir vibrating", state),
        [&] { benchmark::DoNotOptimize(render_nadir(vibrating_world(), o)); });
}

void BM_BuildWorld(benchmark::State& state) {
  const SceneSpec spec = still_world().spec;
  timed(state, "build world", [&] { benchmark::DoNotOptimize(World::build(spec)); });
}

BENCHMARK(BM_StereoPair)
    ->Args({1, 1, 0})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 1, 45})
    ->Args({0, 1, 45})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Nadir)
    ->Args({1, 1, 0})
    ->Args({0, 1, 0})
    ->Args({0, 2, 0})
    ->Args({1, 1, 45})
    ->Args({0, 1, 45})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NadirVibrating)->Args({1, 1, 45})->Args({0, 1, 45})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildWorld)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  still_world();
  vibrating_world();
  benchmark::RunSpecifiedBenchmarks();
  const auto& best = best_ms();
  for (const char* what : {"stereo pair", "stereo pair yaw 45", "nadir still", "nadir still yaw 45",
                           "nadir vibrating yaw 45"}) {
    const auto ref = best.find(std::string(what) + " reference");
    for (const char* variant : {" raster", " raster 2 threads"}) {
      const auto fast = best.find(what + std::string(variant));
      if (fast == best.end()) continue;
      std::printf("sim: %-23s%-18s %7.1f ms CPU", what, variant, fast->second);
      if (ref != best.end())
        std::printf(", %.1fx less than the reference ray caster (%.1f ms)",
                    ref->second / fast->second, ref->second);
      std::printf("\n");
    }
  }
  if (const auto b = best.find("build world"); b != best.end())
    std::printf("sim: build world %.1f ms CPU\n", b->second);
  return 0;
}
