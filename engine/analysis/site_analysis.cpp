// The analysis pipeline of one capture; cables feed the site choice as hazards.
#include "engine/analysis/site_analysis.h"

#include "engine/common/stopwatch.h"

namespace nadir {

// Every few pixels is enough: the site's clearance is measured in decimetres,
// the pixels are millimetres apart.
std::vector<GroundPoint> cable_hazards(const PlaneGrid& grid, const std::vector<Cable>& cables) {
  constexpr std::size_t kStride = 4;
  std::vector<GroundPoint> hazards;
  for (const Cable& cable : cables)
    for (std::size_t k = 0; k < cable.pixels.size(); k += kStride)
      if (auto xy = pixel_to_ground_m(grid, cable.pixels[k].row, cable.pixels[k].col))
        hazards.push_back({(*xy)[0], (*xy)[1]});
  return hazards;
}

SiteAnalysis analyze_cloud(const PointCloud& cloud, const AnalysisParams& params) {
  SiteAnalysis result;
  const Stopwatch total;
  Stopwatch step;
  result.grid = fit_plane_grid(cloud, params.terrain);
  result.timings.planes_ms = step.elapsed_ms();

  step.restart();
  result.cables = detect_cables(cloud, params.cables);
  result.timings.cables_ms = step.elapsed_ms();

  step.restart();
  result.traversability = analyze_traversability(result.grid, params.terrain);
  result.site = recommend_site(result.grid, result.traversability,
                               cable_hazards(result.grid, result.cables.cables));
  result.timings.traversability_ms = step.elapsed_ms();
  result.timings.total_ms = total.elapsed_ms();
  return result;
}

}  // namespace nadir
