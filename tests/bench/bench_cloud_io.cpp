// Cloud file speed on a dense 640x480 cloud, against the thesis' own
// iostream reader run in the same run as the baseline, in two regimes:
//   warm -- the readers on bytes in memory, and load_cloud on files in the
//           page cache, repeated in this process;
//   cold -- one load in a fresh process, as `nadir-cli analyze` loads: the
//           benchmark runs itself in a child mode per load (read + parse),
//           and nadir-cli (its timings_ms.load).
#include <benchmark/benchmark.h>
#include <sys/mman.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine/cloud/cloud_file.h"
#include "engine/cloud/ply_format.h"
#include "engine/cloud/thesis_format.h"
#include "engine/common/scratch_memory.h"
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

// --- Files in the page cache, read + parse, this process. -------------------
struct Files {
  std::filesystem::path dir;
  std::string thesis, ply_binary;
  ~Files() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

const Files& files() {
  static const Files f = [] {
    Files out;
    out.dir = std::filesystem::temp_directory_path() /
              ("nadir_bench_cloud_io_" + std::to_string(getpid()));
    std::filesystem::create_directories(out.dir);
    out.thesis = (out.dir / "dense_640x480.ppm").string();
    out.ply_binary = (out.dir / "dense_640x480.ply").string();
    std::ofstream(out.thesis, std::ios::binary) << inputs().thesis;
    std::ofstream(out.ply_binary, std::ios::binary) << inputs().ply_binary;
    return out;
  }();
  return f;
}

// The thesis' reader on a file: ifstream, then the same token loop.
std::size_t baseline_iostream_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return baseline_iostream_read(buffer.str());
}

void BM_LoadThesisFile(benchmark::State& state) {
  run(state, "file_thesis", files().thesis,
      [](const std::string& path) { return load_cloud(path).ok(); });
  state.SetBytesProcessed(std::int64_t(state.iterations()) * std::int64_t(inputs().thesis.size()));
  state.counters["file_MB"] = double(inputs().thesis.size()) / 1e6;
}

void BM_LoadPlyBinaryFile(benchmark::State& state) {
  run(state, "file_ply_binary", files().ply_binary,
      [](const std::string& path) { return load_cloud(path).ok(); });
  state.SetBytesProcessed(std::int64_t(state.iterations()) *
                          std::int64_t(inputs().ply_binary.size()));
  state.counters["file_MB"] = double(inputs().ply_binary.size()) / 1e6;
}

// --- First touch of fresh memory: why loads use huge pages. ----------------
// 8 MiB (a cloud's points) mapped afresh and written once a 4 KiB page: the
// baseline in 4 KiB pages, then as ScratchArray gets it (2 MiB pages).
constexpr std::size_t kTouchBytes = std::size_t(8) << 20;

void touch_pages(char* p) {
  for (std::size_t k = 0; k < kTouchBytes; k += 4096) p[k] = 1;
  benchmark::ClobberMemory();
}

void BM_FirstTouch4KiBPages(benchmark::State& state) {
  for (auto _ : state) {
    void* p =
        mmap(nullptr, kTouchBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) return state.SkipWithError("mmap failed");
#ifdef MADV_NOHUGEPAGE
    madvise(p, kTouchBytes, MADV_NOHUGEPAGE);
#endif
    touch_pages(static_cast<char*>(p));
    munmap(p, kTouchBytes);
  }
}

void BM_FirstTouchHugePages(benchmark::State& state) {
  for (auto _ : state) {
    ScratchArray<char> a;
    touch_pages(a.reserve(kTouchBytes));
  }
}

// --- Cold: one load in a fresh process. -------------------------------------
constexpr int kColdRuns = 7;

double process_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

// The child: one read + parse of `path`, its CPU ms on stdout.
int run_cold_child(const std::string& mode, const std::string& path) {
  const double t0 = process_cpu_ms();
  bool ok = false;
  if (mode == "baseline")
    ok = baseline_iostream_file(path) > 0;
  else
    ok = load_cloud(path).ok();
  const double ms = process_cpu_ms() - t0;
  if (!ok) return 1;
  std::printf("%.4f\n", ms);
  return 0;
}

std::string run_and_read(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  return pclose(pipe) == 0 ? out : std::string();
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

// Median CPU ms of kColdRuns fresh children loading `path`.
double cold_child_ms(const std::string& self, const std::string& mode, const std::string& path,
                     int runs) {
  std::vector<double> ms;
  for (int k = 0; k < runs; ++k) {
    const std::string out = run_and_read("'" + self + "' --cold-child=" + mode + " '" + path + "'");
    if (!out.empty()) ms.push_back(std::atof(out.c_str()));
  }
  return median_of(ms);
}

// Median of nadir-cli analyze's timings_ms.load (wall clock) over fresh runs.
double cli_load_ms(const std::string& path) {
  std::vector<double> ms;
  const std::string cli = std::string(NADIR_BIN_DIR) + "/nadir-cli";
  for (int k = 0; k < kColdRuns; ++k) {
    const auto j = nlohmann::json::parse(
        run_and_read(cli + " analyze '" + path + "' --json - 2>/dev/null"), nullptr, false);
    if (j.is_object() && j.contains("timings_ms")) ms.push_back(j["timings_ms"].value("load", 0.0));
  }
  return median_of(ms);
}

void print_cold(const std::string& self) {
  const double mb_thesis = double(inputs().thesis.size()) / 1e6;
  const double mb_ply = double(inputs().ply_binary.size()) / 1e6;
  const double base = cold_child_ms(self, "baseline", files().thesis, 3);
  const double thesis = cold_child_ms(self, "nadir", files().thesis, kColdRuns);
  const double ply = cold_child_ms(self, "nadir", files().ply_binary, kColdRuns);
  std::printf("\ncold: one load in a fresh process, CPU ms (median of %d), read + parse\n",
              kColdRuns);
  std::printf(
      "  thesis %.1f MB: Nadir %.1f ms = %.0f MB/s; the thesis' iostream reader %.0f ms "
      "(%.1fx)\n",
      mb_thesis, thesis, thesis > 0 ? mb_thesis / thesis * 1e3 : 0.0, base,
      thesis > 0 ? base / thesis : 0.0);
  std::printf("  binary PLY %.1f MB: Nadir %.2f ms = %.0f MB/s\n", mb_ply, ply,
              ply > 0 ? mb_ply / ply * 1e3 : 0.0);
  std::printf("  nadir-cli analyze, timings_ms.load (wall): thesis %.1f ms, binary PLY %.1f ms\n",
              cli_load_ms(files().thesis), cli_load_ms(files().ply_binary));
  std::printf("targets: thesis >= 500 MB/s read + parse in a fresh process; binary PLY <= 3 ms\n");
}

// The baseline is registered first so that the others can report the ratio.
BENCHMARK(BM_BaselineThesisIostream)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParseThesis)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParsePlyAscii)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_ParsePlyBinary)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_FormatThesis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadThesisFile)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_LoadPlyBinaryFile)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_FirstTouch4KiBPages)->Unit(benchmark::kMillisecond)->MinTime(0.5);
BENCHMARK(BM_FirstTouchHugePages)->Unit(benchmark::kMillisecond)->MinTime(0.5);

}  // namespace

int main(int argc, char** argv) {
  for (int k = 1; k + 1 < argc; ++k) {
    const std::string a = argv[k];
    if (a.rfind("--cold-child=", 0) == 0) return run_cold_child(a.substr(13), argv[k + 1]);
  }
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
  print_cold(std::filesystem::canonical("/proc/self/exe").string());
  return 0;
}
