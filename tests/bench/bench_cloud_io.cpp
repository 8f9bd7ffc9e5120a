// Cloud file speed: the thesis PPM, ASCII PLY and binary PLY readers on a
// dense 640x480 cloud (bytes in memory), against the thesis' own iostream
// reader run in the same process as the baseline.
#include <benchmark/benchmark.h>
#include <time.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cloud/ply_format.h"
#include "engine/cloud/thesis_format.h"
#include "engine/common/stopwatch.h"
#include "tests/support/synthetic_cloud.h"

namespace {

using namespace nadir;

struct Inputs {
  PointCloud cloud;
  std::string thesis, ply_ascii, ply_binary;
};

// Built once. Disparities are whole pixels, as the thesis' stereo produced
// them, so that the baseline (which reads d as an int) parses the same bytes.
const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs i;
    i.cloud = testing::make_synthetic_cloud({});
    i.cloud.time = "1262304000";
    for (CloudPoint& p : i.cloud.points) p.disparity_px = std::round(p.disparity_px);
    i.thesis = format_thesis_cloud(i.cloud);
    i.ply_ascii = format_ply_cloud(i.cloud, PlyEncoding::Ascii);
    i.ply_binary = format_ply_cloud(i.cloud, PlyEncoding::BinaryLittleEndian);
    return i;
  }();
  return in;
}

// Fastest CPU time per file (ms) of each benchmark, for the ratio summary.
std::map<std::string, double>& best_ms() {
  static std::map<std::string, double> m;
  return m;
}

// ---- BASELINE: the thesis' Cloud::Open, rewritten here for comparison only.
// Token-by-token `>>` on a stream with the thesis' Point layout (float
// colours, int i/j/d). The image is read with one read() instead of the
// thesis' byte-at-a-time loop, which makes the baseline faster, not slower.
struct ThesisPoint {
  float x, y, z, r, g, b;
  int i, j, d;
};

std::size_t baseline_iostream_read(const std::string& bytes) {
  std::istringstream f(bytes);
  std::string buffer;
  std::getline(f, buffer);  // "P6"
  long timestamp = 0, count = 0;
  f >> buffer >> timestamp;
  f >> buffer >> count;
  std::vector<ThesisPoint> points(std::size_t(count > 0 ? count : 0));
  for (ThesisPoint& p : points)
    f >> buffer >> p.x >> p.y >> p.z >> p.r >> p.g >> p.b >> p.i >> p.j >> p.d;
  int width = 0, height = 0, max_colour = 0;
  f >> width >> height >> max_colour;
  f.get();
  std::vector<char> image(std::size_t(width) * std::size_t(height) * 3);
  f.read(image.data(), std::streamsize(image.size()));
  return points.size() + std::size_t(f.gcount());
}

// This thread's CPU time (user + system, so page faults count): on a shared
// build machine it is a steadier measure than wall time.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

template <typename Parse>
void run(benchmark::State& state, const std::string& name, const std::string& bytes, Parse parse) {
  double best = 1e300, best_wall = 1e300;
  for (auto _ : state) {
    const Stopwatch watch;
    const double cpu0 = thread_cpu_ms();
    benchmark::DoNotOptimize(parse(bytes));
    best = std::min(best, thread_cpu_ms() - cpu0);
    best_wall = std::min(best_wall, watch.elapsed_ms());
  }
  best_ms()[name] = best;
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(bytes.size()));
  state.counters["file_MB"] = double(bytes.size()) / 1e6;
  state.counters["best_cpu_ms"] = best;
  state.counters["best_wall_ms"] = best_wall;
  const auto baseline = best_ms().find("baseline_iostream");
  if (baseline != best_ms().end() && name != "baseline_iostream")
    state.counters["x_faster_than_iostream"] = baseline->second / best;
}

void BM_BaselineThesisIostream(benchmark::State& state) {
  run(state, "baseline_iostream", inputs().thesis, baseline_iostream_read);
}

void BM_ParseThesis(benchmark::State& state) {
  run(state, "thesis", inputs().thesis,
      [](const std::string& b) { return parse_thesis_cloud(b, "bench.ppm").ok(); });
}

void BM_ParsePlyAscii(benchmark::State& state) {
  run(state, "ply_ascii", inputs().ply_ascii,
      [](const std::string& b) { return parse_ply_cloud(b, "bench.ply").ok(); });
}

void BM_ParsePlyBinary(benchmark::State& state) {
  run(state, "ply_binary", inputs().ply_binary,
      [](const std::string& b) { return parse_ply_cloud(b, "bench.ply").ok(); });
}

void BM_FormatThesis(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(format_thesis_cloud(inputs().cloud));
}

// The baseline is registered first so that the others can report the ratio.
BENCHMARK(BM_BaselineThesisIostream)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseThesis)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParsePlyAscii)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParsePlyBinary)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_FormatThesis)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  // Build the inputs before any timing, and make sure every reader accepts them.
  const Inputs& in = inputs();
  for (const auto& c :
       {parse_thesis_cloud(in.thesis, "bench.ppm"), parse_ply_cloud(in.ply_ascii, "bench.ply"),
        parse_ply_cloud(in.ply_binary, "bench.ply")}) {
    if (!c.ok() || c->points.size() != in.cloud.points.size()) {
      std::fprintf(stderr, "bench input rejected: %s\n",
                   c.ok() ? "count" : c.error().message.c_str());
      return 1;
    }
  }
  if (baseline_iostream_read(in.thesis) != in.cloud.points.size() + in.cloud.image.rgb.size()) {
    std::fprintf(stderr, "baseline reader misread the input\n");
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  const auto& best = best_ms();
  const auto baseline = best.find("baseline_iostream");
  for (const auto& [name, ms] : best) {
    if (name == "baseline_iostream") continue;
    std::printf("cloud io: %-10s %7.2f ms CPU per 640x480 file", name.c_str(), ms);
    if (baseline != best.end())
      std::printf(", %.1fx faster than the thesis' iostream reader (%.1f ms)",
                  baseline->second / ms, baseline->second);
    std::printf("\n");
  }
  return 0;
}
