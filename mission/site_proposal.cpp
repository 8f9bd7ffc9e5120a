// Cable comparison across the rotation, then the recommendation.
#include "mission/site_proposal.h"

#include "engine/common/angles.h"
#include "mission/cross_view_site.h"
#include "mission/robot_cell.h"

namespace nadir {

ev::SiteProposed propose_site(const CaptureOutcome& first, const CaptureOutcome& second,
                              CableMatchParams match, const SiteParams& site,
                              std::shared_ptr<const CaptureOutcome> fused_map) {
  ev::SiteProposed p;
  const double yaw_change =
      wrap_heading_deg(second.capture.pose.yaw_deg - first.capture.pose.yaw_deg);
  p.measured_rotation_deg = image_rotation_from_yaw_change_deg(yaw_change);
  match.expected_rotation_deg = p.measured_rotation_deg;
  p.cable_views =
      compare_cable_views(first.analysis.cables.cables, second.analysis.cables.cables, match);
  if (fused_map) {
    p.recommendation =
        recommend_site_on(*fused_map, cable_hazards(fused_map->analysis.cable_grounds), site);
    p.fused_map = std::move(fused_map);
    p.has_fused_map = true;
  } else {
    p.recommendation = recommend_site_across_views(first, second, p.cable_views, site);
  }
  return p;
}

}  // namespace nadir
