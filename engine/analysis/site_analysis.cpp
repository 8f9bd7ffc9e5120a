// The analysis pipeline of one capture; cables feed the site choice as hazards
// (engine/analysis/cable_ground.h) and leave the planes (cable_points.h).
#include "engine/analysis/site_analysis.h"

#include <algorithm>

#include "engine/analysis/cable_ground.h"
#include "engine/analysis/cable_points.h"
#include "engine/common/stopwatch.h"

namespace nadir {
void judge_ground(SiteAnalysis& result, const GroundPoints& ground, const TerrainParams& terrain,
                  const SiteParams& site, AnalysisWorkspace& ws) {
  Stopwatch step;
  result.traversability = analyze_traversability(result.grid, terrain, ws.traversability);
  result.timings.traversability_ms = step.elapsed_ms();
  step.restart();
  const std::vector<GroundPoint> hazards = cable_hazards(result.cable_grounds);
  result.site = recommend_site(
      {result.grid, result.traversability, ground.cloud, hazards, site, ground.skip, &ws.site});
  result.timings.site_ms += step.elapsed_ms();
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

  // The planes again without the cables' own points, when there are any.
  step.restart();
  std::vector<std::uint8_t>& flags = ws.cable_points;
  cable_point_flags(cloud, result.grid, result.cables.cables, params.cables.max_cable_width_m,
                    flags);
  result.cable_points = int(std::count(flags.begin(), flags.end(), std::uint8_t(1)));
  if (result.cable_points > 0) {
    result.grid = fit_plane_grid(cloud, params.terrain, ws.planes, &flags);
  }
  result.timings.planes_ms += step.elapsed_ms();

  step.restart();
  result.cable_grounds = locate_cables(cloud, result.grid, result.cables.cables);
  result.timings.site_ms = step.elapsed_ms();
  // The footprint's disc is fitted to the ground's points, not the cables'.
  judge_ground(result, {cloud, result.cable_points > 0 ? &flags : nullptr}, params.terrain,
               params.site, ws);
  result.timings.total_ms = total.elapsed_ms();
  result.timings.total_cpu_ms = thread_cpu_ms() - cpu0;
  return result;
}

}  // namespace nadir
