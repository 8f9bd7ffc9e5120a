// Benchmarks of the site analysis on a dense 640x480 cloud, against the
// thesis' own loop structure (every cell scans every point; merges relabel
// the whole grid) run in the same process as the baseline.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "engine/analysis/site_analysis.h"
#include "tests/support/synthetic_cloud.h"

namespace {

using namespace nadir;

const PointCloud& dense_cloud() {
  static const PointCloud cloud = [] {
    testing::SyntheticScene scene;
    scene.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
    scene.cables.push_back({.center_x_m = 0.1, .orientation_deg = 70, .height_m = 0.4});
    scene.z_noise_m = 0.002;
    return testing::make_synthetic_cloud(scene);
  }();
  return cloud;
}

// --- The thesis' structure, kept only as the baseline. ---------------------
struct ThesisPlane {
  bool valid = false;
  double a = 0, b = 0, c = 0;
};

ThesisPlane thesis_fit(const PointCloud& cloud, int col0, int col1, int row0, int row1) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  int count = 0;
  for (const CloudPoint& p : cloud.points) {  // every point, for every cell
    if (p.col < col0 || p.col > col1 || p.row < row0 || p.row > row1) continue;
    const Eigen::Vector3d q(p.x_m, p.y_m, 1.0);
    m += q * q.transpose();
    v += q * double(p.z_m);
    ++count;
  }
  if (count < 4) return {};
  const Eigen::Vector3d s = m.ldlt().solve(v);
  return {true, s[0], s[1], s[2]};
}

std::vector<ThesisPlane> thesis_planes(const PointCloud& cloud, int rows, int cols) {
  std::vector<ThesisPlane> planes(std::size_t(rows * cols));
  const double dx = double(cloud.width) / cols, dy = double(cloud.height) / rows;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int x0 = int(c * dx), y0 = int(r * dy);
      planes[std::size_t(r * cols + c)] = thesis_fit(cloud, x0, int(x0 + dx), y0, int(y0 + dy));
    }
  return planes;
}

// Labels by scanning the grid; a merge relabels every cell of one subgraph.
std::vector<int> thesis_components(const std::vector<ThesisPlane>& planes, int rows, int cols) {
  std::vector<int> label(planes.size(), 0);
  int next = 1;
  auto ok = [&](int i) { return planes[std::size_t(i)].valid && std::abs(planes[std::size_t(i)].a) < 0.2; };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int p = r * cols + c;
      if (!ok(p)) continue;
      if (!label[std::size_t(p)]) label[std::size_t(p)] = next++;
      if (c + 1 < cols && ok(p + 1)) {
        const int j = label[std::size_t(p + 1)], i = label[std::size_t(p)];
        if (!j) label[std::size_t(p + 1)] = i;
        else if (j != i)
          for (int& l : label)
            if (l == i) l = j;
      }
      if (r + 1 < rows && ok(p + cols)) label[std::size_t(p + cols)] = label[std::size_t(p)];
    }
  return label;
}

void BM_ThesisBaseline_PlanesAndRegions(benchmark::State& state) {
  const PointCloud& cloud = dense_cloud();
  for (auto _ : state) {
    auto planes = thesis_planes(cloud, 30, 30);
    benchmark::DoNotOptimize(thesis_components(planes, 30, 30));
  }
}
BENCHMARK(BM_ThesisBaseline_PlanesAndRegions)->Unit(benchmark::kMillisecond);

// --- Nadir. ------------------------------------------------------------------
void BM_Planes(benchmark::State& state) {
  const AnalysisParams params;
  for (auto _ : state) benchmark::DoNotOptimize(fit_plane_grid(dense_cloud(), params.terrain));
}
BENCHMARK(BM_Planes)->Unit(benchmark::kMillisecond);

void BM_PlanesAndRegions(benchmark::State& state) {
  const AnalysisParams params;
  for (auto _ : state) {
    const PlaneGrid grid = fit_plane_grid(dense_cloud(), params.terrain);
    benchmark::DoNotOptimize(analyze_traversability(grid, params.terrain));
  }
}
BENCHMARK(BM_PlanesAndRegions)->Unit(benchmark::kMillisecond);

void BM_Traversability(benchmark::State& state) {
  const AnalysisParams params;
  const PlaneGrid grid = fit_plane_grid(dense_cloud(), params.terrain);
  for (auto _ : state) benchmark::DoNotOptimize(analyze_traversability(grid, params.terrain));
}
BENCHMARK(BM_Traversability)->Unit(benchmark::kMillisecond);

void BM_Cables(benchmark::State& state) {
  const AnalysisParams params;
  for (auto _ : state) benchmark::DoNotOptimize(detect_cables(dense_cloud(), params.cables));
}
BENCHMARK(BM_Cables)->Unit(benchmark::kMillisecond);

void BM_WholeAnalysis(benchmark::State& state) {
  const AnalysisParams params;
  for (auto _ : state) benchmark::DoNotOptimize(analyze_cloud(dense_cloud(), params));
}
BENCHMARK(BM_WholeAnalysis)->Unit(benchmark::kMillisecond);

// Prints the speed-up of Nadir's planes+regions over the thesis' structure,
// both measured here and now.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.benchmark_name() == "BM_ThesisBaseline_PlanesAndRegions") baseline_ = run.GetAdjustedRealTime();
      if (run.benchmark_name() == "BM_PlanesAndRegions") nadir_ = run.GetAdjustedRealTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (baseline_ > 0 && nadir_ > 0)
      std::printf("planes + regions: Nadir %.2f ms, thesis structure %.1f ms: %.0fx faster\n", nadir_,
                  baseline_, baseline_ / nadir_);
  }

 private:
  double baseline_ = 0, nadir_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
