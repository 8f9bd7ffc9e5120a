// The cable orientations no capture could see: each view is blind to cables
// along its stereo baseline, and the plan says where one more capture must look.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace nadir {

// Orientations of a horizontal line in the world frame, in degrees modulo
// 180: the image orientation a cable would have in a view at yaw 0, so that
// the view at yaw psi is blind to orientations within the cone of psi.
struct OrientationInterval {
  double from_deg = 0, to_deg = 0;  // [from, to), 0 <= from < to <= 180
  double width_deg() const { return to_deg - from_deg; }
};

struct CoveragePlan {
  // Orientations inside every view's blind cone, sorted, in [0, 180)
  // (a set straddling 0 is two intervals: [0, a) and [b, 180)).
  std::vector<OrientationInterval> uncovered;
  // A vehicle yaw (deg, in (-180, 180]) whose capture sees them all; set
  // only when some are uncovered.
  std::optional<double> extra_yaw_deg;
  // What an extra capture at extra_yaw_deg would still leave unseen (empty
  // unless the cone is wider than a quarter turn).
  std::vector<OrientationInterval> uncovered_after_extra;
  double uncovered_width_deg() const;
};

// The plan for captures taken at `capture_yaws_deg` (vehicle yaws as
// measured, any range) by a detector blind within +-blind_half_width_deg of
// the baseline. With no capture everything is uncovered.
CoveragePlan plan_coverage(const std::vector<double>& capture_yaws_deg,
                           double blind_half_width_deg);

// "40.0-50.0 deg" / "175.0-180.0 and 0.0-3.0 deg" for the operator.
std::string describe_orientations(const std::vector<OrientationInterval>& intervals);

}  // namespace nadir
