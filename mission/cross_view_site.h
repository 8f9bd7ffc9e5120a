// The site recommendation after both captures: the second view's analysis,
// keeping clear also of the cables only the first view saw (a cable parallel
// to the baseline in view 2 is invisible there but no less in the way).
#pragma once

#include <vector>

#include "engine/cables/cable_views.h"
#include "engine/terrain/site.h"
#include "mission/mission_model.h"

namespace nadir {

// A ground point in `from`'s camera frame (x right, y toward the tail, metres)
// expressed in `to`'s camera frame, through the world positions of the poses
// the two captures were taken from.
GroundPoint transfer_ground_point(const CaptureOutcome& from, const CaptureOutcome& to,
                                  GroundPoint p);

// The cable ground points of both views in `second`'s camera frame: its own
// cables and every cable the comparison found in view 1 only.
std::vector<GroundPoint> cross_view_cable_hazards(const CaptureOutcome& first,
                                                  const CaptureOutcome& second,
                                                  const CableViewComparison& comparison);

// How `second`'s cell (row, col) measures up as a site (assess_site), with
// the cables of both views as hazards.
SiteAssessment assess_site_across_views(const CaptureOutcome& first, const CaptureOutcome& second,
                                        const CableViewComparison& comparison,
                                        const SiteParams& params, int row, int col);

// Distance (m) from the centre of `second`'s cell to the nearest of those
// points (assess_site_across_views' hazard_m); infinity when there is none.
double nearest_cable_m(const CaptureOutcome& first, const CaptureOutcome& second,
                       const CableViewComparison& comparison, int row, int col);

// The recommendation (recommend_site) on `second`'s grid and cloud with the
// cables of both views as hazards.
SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               const SiteParams& params);

}  // namespace nadir
