// Cables seen only before the rotation become hazards of the site chosen after it.
#include "mission/cross_view_site.h"

#include "engine/analysis/cable_ground.h"
#include "mission/robot_cell.h"

namespace nadir {

GroundPoint transfer_ground_point(const CaptureOutcome& from, const CaptureOutcome& to,
                                  GroundPoint p) {
  const CaptureGroundFrame a = capture_ground_frame(from), b = capture_ground_frame(to);
  const double e = a.cam_e + p.x_m * a.right_e - p.y_m * a.fwd_e;
  const double n = a.cam_n + p.x_m * a.right_n - p.y_m * a.fwd_n;
  const double de = e - b.cam_e, dn = n - b.cam_n;
  return {de * b.right_e + dn * b.right_n, -(de * b.fwd_e + dn * b.fwd_n)};
}

std::vector<GroundPoint> cross_view_cable_hazards(const CaptureOutcome& first,
                                                  const CaptureOutcome& second,
                                                  const CableViewComparison& comparison) {
  std::vector<GroundPoint> hazards = cable_hazards(
      second.capture.cloud, second.analysis.grid, second.analysis.cables.cables);
  std::vector<Cable> first_only;
  for (const HiddenCable& h : comparison.hidden)
    if (h.view == 1 && h.cable_index >= 0 &&
        std::size_t(h.cable_index) < first.analysis.cables.cables.size())
      first_only.push_back(first.analysis.cables.cables[std::size_t(h.cable_index)]);
  for (const GroundPoint& p : cable_hazards(first.capture.cloud, first.analysis.grid, first_only))
    hazards.push_back(transfer_ground_point(first, second, p));
  return hazards;
}

SiteAssessment assess_site_across_views(const CaptureOutcome& first, const CaptureOutcome& second,
                                        const CableViewComparison& comparison,
                                        const SiteParams& params, int row, int col) {
  const std::vector<GroundPoint> hazards = cross_view_cable_hazards(first, second, comparison);
  return assess_site({second.analysis.grid, second.analysis.traversability, second.capture.cloud,
                      hazards, params},
                     row, col);
}

double nearest_cable_m(const CaptureOutcome& first, const CaptureOutcome& second,
                       const CableViewComparison& comparison, int row, int col) {
  return assess_site_across_views(first, second, comparison, SiteParams{}, row, col).hazard_m;
}

SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               const SiteParams& params) {
  const std::vector<GroundPoint> hazards = cross_view_cable_hazards(first, second, comparison);
  return recommend_site({second.analysis.grid, second.analysis.traversability,
                         second.capture.cloud, hazards, params});
}

}  // namespace nadir
