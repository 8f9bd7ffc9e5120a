// Cables seen only before the rotation become hazards of the site chosen after it.
#include "mission/cross_view_site.h"

#include <limits>

#include "engine/analysis/cable_ground.h"
#include "mission/fused_capture.h"
#include "mission/robot_cell.h"

namespace nadir {

GroundPoint transfer_ground_point(const CaptureOutcome& from, const CaptureOutcome& to,
                                  GroundPoint p) {
  const std::array<double, 3> q = capture_to_capture(from, to).apply(p.x_m, p.y_m, 0);
  return {q[0], q[1], p.height_m};
}

std::vector<GroundPoint> cross_view_cable_hazards(const CaptureOutcome& first,
                                                  const CaptureOutcome& second,
                                                  const CableViewComparison& comparison) {
  std::vector<GroundPoint> hazards = cable_hazards(second.analysis.cable_grounds);
  for (const HiddenCable& h : comparison.hidden)
    if (h.view == 1 && h.cable_index >= 0 &&
        std::size_t(h.cable_index) < first.analysis.cable_grounds.size())
      for (const GroundPoint& p : first.analysis.cable_grounds[std::size_t(h.cable_index)].below_m)
        hazards.push_back(transfer_ground_point(first, second, p));
  return hazards;
}

std::vector<GroundPoint> site_cable_hazards(const MissionModel& m) {
  if (m.fused_map) return cable_hazards(m.fused_map->analysis.cable_grounds);
  if (!m.capture(1) || !m.capture(2) || !m.cable_views) return {};
  return cross_view_cable_hazards(*m.capture(1), *m.capture(2), *m.cable_views);
}

SiteAssessment assess_site_in(const MissionModel& m, const SiteParams& params, int row, int col) {
  const CaptureOutcome* c = m.site_capture();
  if (!c) return {};
  const std::vector<GroundPoint> hazards = site_cable_hazards(m);
  return assess_site(
      {c->analysis.grid, c->analysis.traversability, c->capture.cloud, hazards, params}, row, col);
}

double nearest_cable_m(const MissionModel& m, int row, int col) {
  const CaptureOutcome* c = m.site_capture();
  if (!c) return std::numeric_limits<double>::infinity();
  return nearest_hazard_m(c->analysis.grid, row, col, site_cable_hazards(m));
}

SiteRecommendation recommend_site_on(const CaptureOutcome& map,
                                     const std::vector<GroundPoint>& hazards,
                                     const SiteParams& params) {
  return recommend_site(
      {map.analysis.grid, map.analysis.traversability, map.capture.cloud, hazards, params});
}

SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               const SiteParams& params) {
  return recommend_site_on(second, cross_view_cable_hazards(first, second, comparison), params);
}

}  // namespace nadir
