// The analysis pipeline of one capture; cables feed the site choice as hazards.
#include "engine/analysis/site_analysis.h"

#include <time.h>

#include "engine/common/stopwatch.h"

namespace nadir {
namespace {

double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}

// Every few pixels is enough: the site's clearance is measured in decimetres,
// the pixels are millimetres apart.
void add_cable_hazards(const PlaneGrid& grid, const std::vector<Cable>& cables,
                       std::vector<GroundPoint>& hazards) {
  constexpr std::size_t kStride = 4;
  for (const Cable& cable : cables)
    for (std::size_t k = 0; k < cable.pixels.size(); k += kStride)
      if (auto xy = pixel_to_ground_m(grid, cable.pixels[k].row, cable.pixels[k].col))
        hazards.push_back({(*xy)[0], (*xy)[1]});
}

}  // namespace

std::vector<GroundPoint> cable_hazards(const PlaneGrid& grid, const std::vector<Cable>& cables) {
  std::vector<GroundPoint> hazards;
  add_cable_hazards(grid, cables, hazards);
  return hazards;
}

SiteAnalysis analyze_cloud(const PointCloud& cloud, const AnalysisParams& params,
                           AnalysisWorkspace* workspace) {
  AnalysisWorkspace own;
  AnalysisWorkspace& ws = workspace ? *workspace : own;
  SiteAnalysis result;
  const double cpu0 = thread_cpu_ms();
  const Stopwatch total;
  Stopwatch step;
  result.grid = fit_plane_grid(cloud, params.terrain, ws.planes);
  result.timings.planes_ms = step.elapsed_ms();

  step.restart();
  result.cables = detect_cables(cloud, params.cables, ws.cables);
  result.timings.cables_ms = step.elapsed_ms();

  step.restart();
  result.traversability = analyze_traversability(result.grid, params.terrain, ws.traversability);
  result.timings.traversability_ms = step.elapsed_ms();

  step.restart();
  ws.hazards.clear();
  add_cable_hazards(result.grid, result.cables.cables, ws.hazards);
  result.site = recommend_site(result.grid, result.traversability, ws.hazards);
  result.timings.site_ms = step.elapsed_ms();
  result.timings.total_ms = total.elapsed_ms();
  result.timings.total_cpu_ms = thread_cpu_ms() - cpu0;
  return result;
}

}  // namespace nadir
