// The whole site analysis of a dense 640x480 cloud (planes, traversability,
// cables, site) in the two regimes a capture meets, each against the thesis'
// loop structure (tests/bench/thesis_analysis.*) measured in the same run:
//   warm  -- a reused AnalysisWorkspace, as the mission analyses capture
//            after capture;
//   cold  -- a fresh process per analysis, as `nadir-cli analyze` runs: the
//            benchmark spawns nadir-cli (its timings_ms) and itself in a
//            child mode that loads the file and analyses it once.
// Times are CPU times of the analysing thread (the analysis has one), the
// steadier figure on a shared machine; medians over iterations.
#include <benchmark/benchmark.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/analysis/cable_ground.h"
#include "engine/analysis/site_analysis.h"
#include "engine/cloud/cloud_file.h"
#include "engine/common/stopwatch.h"
#include "tests/bench/thesis_analysis.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/brute_force_site.h"

namespace {

using namespace nadir;

// The scene of the README's figures: a pallet-like platform and a cable.
PointCloud make_dense_cloud() {
  testing::SyntheticScene scene;
  scene.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
  scene.cables.push_back({.center_x_m = 0.1, .orientation_deg = 70, .height_m = 0.4});
  scene.z_noise_m = 0.002;
  return testing::make_synthetic_cloud(scene);
}

const PointCloud& dense_cloud() {
  static const PointCloud cloud = make_dense_cloud();
  return cloud;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median CPU ms per benchmark, for the summary.
std::map<std::string, double>& medians() {
  static std::map<std::string, double> m;
  return m;
}

template <typename Body>
void measure(benchmark::State& state, const std::string& name, Body body) {
  std::vector<double> cpu;
  for (auto _ : state) {
    const double t0 = thread_cpu_ms();
    body();
    cpu.push_back(thread_cpu_ms() - t0);
  }
  medians()[name] = median(cpu);
  state.counters["median_cpu_ms"] = medians()[name];
}

// --- Baseline: the thesis' loop structure. ---------------------------------
void BM_Thesis_WholeAnalysis(benchmark::State& state) {
  std::vector<bench::ThesisPoint> points = bench::thesis_points(dense_cloud());
  measure(state, "thesis_whole",
          [&] { benchmark::DoNotOptimize(bench::thesis_whole_analysis(points, 640, 480)); });
}
BENCHMARK(BM_Thesis_WholeAnalysis)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Thesis_PlanesAndRegions(benchmark::State& state) {
  const std::vector<bench::ThesisPoint> points = bench::thesis_points(dense_cloud());
  measure(state, "thesis_planes_regions",
          [&] { benchmark::DoNotOptimize(bench::thesis_planes_and_regions(points, 640, 480)); });
}
BENCHMARK(BM_Thesis_PlanesAndRegions)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Thesis_LineDetect(benchmark::State& state) {
  std::vector<bench::ThesisPoint> points = bench::thesis_points(dense_cloud());
  measure(state, "thesis_lines",
          [&] { benchmark::DoNotOptimize(bench::thesis_line_detect(points)); });
}
BENCHMARK(BM_Thesis_LineDetect)->Unit(benchmark::kMillisecond)->Iterations(5);

// --- Nadir, warm: one workspace for every call. ------------------------------
void BM_Warm_WholeAnalysis(benchmark::State& state) {
  const AnalysisParams params;
  AnalysisWorkspace ws;
  analyze_cloud(dense_cloud(), params, &ws);  // the first capture of a mission
  measure(state, "warm_whole",
          [&] { benchmark::DoNotOptimize(analyze_cloud(dense_cloud(), params, &ws)); });
}
BENCHMARK(BM_Warm_WholeAnalysis)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_Warm_Planes(benchmark::State& state) {
  const AnalysisParams params;
  PlaneGridScratch scratch;
  measure(state, "warm_planes", [&] {
    benchmark::DoNotOptimize(fit_plane_grid(dense_cloud(), params.terrain, scratch));
  });
}
BENCHMARK(BM_Warm_Planes)->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_Warm_Cables(benchmark::State& state) {
  const AnalysisParams params;
  CableScratch scratch;
  measure(state, "warm_cables",
          [&] { benchmark::DoNotOptimize(detect_cables(dense_cloud(), params.cables, scratch)); });
}
BENCHMARK(BM_Warm_Cables)->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_Warm_Traversability(benchmark::State& state) {
  const AnalysisParams params;
  const PlaneGrid grid = fit_plane_grid(dense_cloud(), params.terrain);
  TraversabilityScratch scratch;
  measure(state, "warm_traversability",
          [&] { benchmark::DoNotOptimize(analyze_traversability(grid, params.terrain, scratch)); });
}
BENCHMARK(BM_Warm_Traversability)->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_Warm_Site(benchmark::State& state) {
  const AnalysisParams params;
  const PointCloud& cloud = dense_cloud();
  const SiteAnalysis a = analyze_cloud(cloud, params);
  const std::vector<GroundPoint> hazards = cable_hazards(a.cable_grounds);
  SiteScratch scratch;  // as the analysis workspace keeps it
  measure(state, "warm_site", [&] {
    benchmark::DoNotOptimize(
        recommend_site({a.grid, a.traversability, cloud, hazards, params.site, nullptr, &scratch}));
  });
}
BENCHMARK(BM_Warm_Site)->Unit(benchmark::kMillisecond)->MinTime(0.5);

// --- Site choice at finer grids, against the loops it replaced. -------------
// The analysis of the dense cloud at grid x grid cells, once; then
// recommend_site alone on it, with the hazards (and the cables' points left
// out of the discs) as the pipeline passes them. Two rules: the default
// (this scene has no safe site, so every cell with room is judged) and no
// cell clear of the cables (cable_clearance_m 100 m: every cell measured,
// none judged, the distances alone). The baseline is the site choice before
// the segment index (tests/terrain/brute_force_site.*), same inputs.
struct SiteCase {
  AnalysisWorkspace ws;
  SiteAnalysis analysis;
  std::vector<GroundPoint> hazards;
  SiteParams params;
};

const SiteCase& site_case(int grid) {
  static std::map<int, std::unique_ptr<SiteCase>> cases;
  std::unique_ptr<SiteCase>& c = cases[grid];
  if (!c) {
    c = std::make_unique<SiteCase>();
    AnalysisParams params;
    params.terrain.grid_rows = params.terrain.grid_cols = grid;
    c->analysis = analyze_cloud(dense_cloud(), params, &c->ws);
    c->hazards = cable_hazards(c->analysis.cable_grounds);
    c->params = params.site;
  }
  return *c;
}

std::string site_name(int grid, bool measured_only, bool brute) {
  return std::string(brute ? "brute" : "nadir") + (measured_only ? "_measured_" : "_default_") +
         std::to_string(grid);
}

void BM_Site(benchmark::State& state) {
  const int grid = int(state.range(0));
  const bool measured_only = state.range(1) != 0, brute = state.range(2) != 0;
  const SiteCase& c = site_case(grid);
  SiteParams params = c.params;
  if (measured_only) params.cable_clearance_m = 100;
  const SiteAnalysis& a = c.analysis;
  SiteScratch scratch;  // kept between calls, as the analysis workspace keeps it
  const SiteInputs in{a.grid,        a.traversability,
                      dense_cloud(), c.hazards,
                      params,        a.cable_points > 0 ? &c.ws.cable_points : nullptr,
                      &scratch};
  measure(state, site_name(grid, measured_only, brute), [&] {
    benchmark::DoNotOptimize(brute ? brute_force::recommend_site(in) : recommend_site(in));
  });
}
BENCHMARK(BM_Site)
    ->ArgNames({"grid", "measured_only", "brute"})
    ->ArgsProduct({{30, 60, 120, 240}, {0, 1}, {0}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(0.5);
BENCHMARK(BM_Site)
    ->ArgNames({"grid", "measured_only", "brute"})
    ->ArgsProduct({{30, 60, 120, 240}, {0, 1}, {1}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// --- The memory floor: one read of the cloud's points. ----------------------
// Every stage that visits the points pays at least this (7.4 MB at 24 bytes a
// point): from the caches when the cloud is all the analysis touches, from
// memory when something else ran in between (a capture's stereo matching,
// another process), which is the analysis' usual case.
float sum_z(const CloudPoints& points) {
  float sum[4] = {0, 0, 0, 0};  // four chains, so that the adds do not set the pace
  const std::size_t n = points.size() & ~std::size_t(3);
  for (std::size_t i = 0; i < n; i += 4)
    for (std::size_t k = 0; k < 4; ++k) sum[k] += points[i + k].z_m;
  return sum[0] + sum[1] + sum[2] + sum[3];
}

void BM_Floor_ReadPointsCached(benchmark::State& state) {
  measure(state, "floor_cached", [&] { benchmark::DoNotOptimize(sum_z(dense_cloud().points)); });
}
BENCHMARK(BM_Floor_ReadPointsCached)->Unit(benchmark::kMillisecond)->MinTime(0.5);

void BM_Floor_ReadPointsFromMemory(benchmark::State& state) {
  std::vector<std::uint64_t> evict(std::size_t(64) << 17);  // 64 MiB, twice the L3
  std::vector<double> cpu;
  for (auto _ : state) {
    state.PauseTiming();
    for (std::uint64_t& v : evict) v += 1;  // pushes the cloud out of every cache
    benchmark::DoNotOptimize(evict.data());
    state.ResumeTiming();
    const double t0 = thread_cpu_ms();
    benchmark::DoNotOptimize(sum_z(dense_cloud().points));
    cpu.push_back(thread_cpu_ms() - t0);
  }
  medians()["floor_memory"] = median(cpu);
  state.counters["median_cpu_ms"] = medians()["floor_memory"];
}
BENCHMARK(BM_Floor_ReadPointsFromMemory)->Unit(benchmark::kMillisecond)->Iterations(30);

// --- Nadir without a workspace: fresh scratch memory every call. -------------
void BM_FreshMemory_WholeAnalysis(benchmark::State& state) {
  const AnalysisParams params;
  measure(state, "fresh_memory_whole",
          [&] { benchmark::DoNotOptimize(analyze_cloud(dense_cloud(), params)); });
}
BENCHMARK(BM_FreshMemory_WholeAnalysis)->Unit(benchmark::kMillisecond)->MinTime(0.5);

// --- Cold: a fresh process per analysis. -------------------------------------
constexpr int kColdRuns = 7;
constexpr int kColdThesisRuns = 3;

// The child: load the file, analyse it once, print the analysis' CPU ms.
int run_cold_child(const std::string& mode, const std::string& path) {
  auto loaded = load_cloud(path);
  if (!loaded) {
    std::fprintf(stderr, "%s\n", loaded.error().message.c_str());
    return 1;
  }
  const PointCloud& cloud = loaded->cloud;
  double ms = 0;
  if (mode == "thesis") {
    std::vector<bench::ThesisPoint> points = bench::thesis_points(cloud);
    const double t0 = thread_cpu_ms();
    benchmark::DoNotOptimize(bench::thesis_whole_analysis(points, cloud.width, cloud.height));
    ms = thread_cpu_ms() - t0;
  } else {
    const SiteAnalysis a = analyze_cloud(cloud, AnalysisParams{});
    ms = a.timings.total_cpu_ms;
  }
  std::printf("%.4f\n", ms);
  return 0;
}

// Runs `command` and returns its standard output ("" on failure).
std::string run_and_read(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  return pclose(pipe) == 0 ? out : std::string();
}

struct ColdFigures {
  double cli_total_ms = 0, cli_total_cpu_ms = 0, cli_load_ms = 0;  // nadir-cli's timings_ms
  double child_ms = 0, thesis_child_ms = 0;  // this benchmark's child mode, analysis CPU ms
  bool ok = false;
};

ColdFigures measure_cold(const std::string& self) {
  ColdFigures f;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("nadir_bench_analysis_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string file = (dir / "dense_640x480.ply").string();
  if (!save_cloud(file, dense_cloud())) return f;
  std::vector<double> total, cpu, load, child, thesis;
  const std::string cli = std::string(NADIR_BIN_DIR) + "/nadir-cli";
  for (int k = 0; k < kColdRuns; ++k) {
    const std::string json = run_and_read(cli + " analyze '" + file + "' --json - 2>/dev/null");
    if (!json.empty()) {
      const auto j = nlohmann::json::parse(json, nullptr, false);
      if (j.is_object() && j.contains("timings_ms")) {
        total.push_back(j["timings_ms"].value("total", 0.0));
        cpu.push_back(j["timings_ms"].value("total_cpu", 0.0));
        load.push_back(j["timings_ms"].value("load", 0.0));
      }
    }
    const std::string out = run_and_read("'" + self + "' --cold-child=nadir '" + file + "'");
    if (!out.empty()) child.push_back(std::atof(out.c_str()));
  }
  for (int k = 0; k < kColdThesisRuns; ++k) {
    const std::string out = run_and_read("'" + self + "' --cold-child=thesis '" + file + "'");
    if (!out.empty()) thesis.push_back(std::atof(out.c_str()));
  }
  std::filesystem::remove_all(dir);
  f.cli_total_ms = median(total);
  f.cli_total_cpu_ms = median(cpu);
  f.cli_load_ms = median(load);
  f.child_ms = median(child);
  f.thesis_child_ms = median(thesis);
  f.ok = !total.empty() && !child.empty() && !thesis.empty();
  return f;
}

double ratio(double baseline, double x) { return x > 0 ? baseline / x : 0.0; }

void print_summary(const ColdFigures& cold) {
  auto& m = medians();
  std::printf("\nwhole analysis of a dense 640x480 cloud, CPU ms (medians, same run)\n");
  std::printf("%-44s %10s %12s %10s\n", "regime", "Nadir", "thesis", "x faster");
  std::printf("%-44s %10.2f %12.1f %10.0f\n", "warm: reused workspace", m["warm_whole"],
              m["thesis_whole"], ratio(m["thesis_whole"], m["warm_whole"]));
  std::printf("%-44s %10.2f %12s %10.0f\n", "in process, fresh scratch memory each call",
              m["fresh_memory_whole"], "", ratio(m["thesis_whole"], m["fresh_memory_whole"]));
  if (cold.ok) {
    std::printf("%-44s %10.2f %12.1f %10.0f\n", "cold: fresh process (this benchmark's child)",
                cold.child_ms, cold.thesis_child_ms, ratio(cold.thesis_child_ms, cold.child_ms));
    std::printf("%-44s %10.2f %12s %10s\n", "cold: nadir-cli analyze, timings_ms.total_cpu",
                cold.cli_total_cpu_ms, "", "");
    std::printf("%-44s %10.2f %12s %10s\n", "cold: nadir-cli analyze, timings_ms.total (wall)",
                cold.cli_total_ms, "", "");
    std::printf("%-44s %10.2f %12s %10s\n", "cold: nadir-cli analyze, timings_ms.load (wall)",
                cold.cli_load_ms, "", "");
  } else {
    std::printf("cold runs failed (is %s/nadir-cli built?)\n", NADIR_BIN_DIR);
  }
  std::printf("warm stages: planes %.2f, cables %.2f, traversability %.3f, site %.3f\n",
              m["warm_planes"], m["warm_cables"], m["warm_traversability"], m["warm_site"]);
  std::printf("planes + regions: Nadir warm %.2f ms (planes + traversability), thesis %.1f ms\n",
              m["warm_planes"] + m["warm_traversability"], m["thesis_planes_regions"]);
  std::printf("cables: Nadir warm %.2f ms, thesis' LineDetect %.1f ms\n", m["warm_cables"],
              m["thesis_lines"]);
  std::printf(
      "memory floor, one read of the cloud's points: %.2f ms from the caches, %.2f ms from "
      "memory\n",
      m["floor_cached"], m["floor_memory"]);
  std::printf("targets: warm <= 2 ms, cold nadir-cli total <= 5 ms, >= 100x the thesis\n");
}

void print_site_summary() {
  auto& m = medians();
  if (!m.count(site_name(30, false, false))) return;
  std::printf("\nsite choice on the dense 640x480 cloud, CPU ms a call (medians, same run)\n");
  std::printf("%-8s %12s %12s %10s %12s %12s %10s\n", "grid", "default", "loops", "x faster",
              "measured", "loops", "x faster");
  for (int grid : {30, 60, 120, 240}) {
    const double d = m[site_name(grid, false, false)], db = m[site_name(grid, false, true)];
    const double mo = m[site_name(grid, true, false)], mb = m[site_name(grid, true, true)];
    std::printf("%4dx%-3d %12.3f %12.1f %10.1f %12.3f %12.1f %10.1f\n", grid, grid, d, db,
                ratio(db, d), mo, mb, ratio(mb, mo));
  }
  // Per cell, 240 x 240 against 30 x 30: 1 when the time is linear in the grid.
  const auto per_cell = [&](bool measured_only, bool brute) {
    const double at30 = m[site_name(30, measured_only, brute)] / (30 * 30);
    return at30 > 0 ? m[site_name(240, measured_only, brute)] / (240 * 240) / at30 : 0.0;
  };
  std::printf("per cell, 240x240 / 30x30: default %.2f (loops %.2f), measured %.2f (loops %.2f)\n",
              per_cell(false, false), per_cell(false, true), per_cell(true, false),
              per_cell(true, true));
  std::printf("target: site choice <= 2 ms at 240x240\n");
}

}  // namespace

int main(int argc, char** argv) {
  for (int k = 1; k + 1 < argc; ++k) {
    const std::string a = argv[k];
    if (a.rfind("--cold-child=", 0) == 0) return run_cold_child(a.substr(13), argv[k + 1]);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  // The whole analysis' summary and its cold runs when its benchmarks ran
  // (not under --benchmark_filter=Site, say).
  if (medians().count("warm_whole")) {
    const ColdFigures cold = measure_cold(std::filesystem::canonical("/proc/self/exe").string());
    print_summary(cold);
  }
  print_site_summary();
  benchmark::Shutdown();
  return 0;
}
