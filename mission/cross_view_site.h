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

// The cable points the site keeps clear of, in the frame of the model's
// site_capture(): the fused map's cables of both views, else (older
// missions) cross_view_cable_hazards; empty before both captures.
std::vector<GroundPoint> site_cable_hazards(const MissionModel& m);

// How site_capture()'s cell (row, col) measures up as a site (assess_site),
// with site_cable_hazards as the hazards.
SiteAssessment assess_site_in(const MissionModel& m, const SiteParams& params, int row, int col);

// Distance (m) from the centre of site_capture()'s cell to the nearest of
// those points; infinity when there is none.
double nearest_cable_m(const MissionModel& m, int row, int col);

// The recommendation (recommend_site) on `map`'s grid and cloud keeping
// clear of `hazards`.
SiteRecommendation recommend_site_on(const CaptureOutcome& map,
                                     const std::vector<GroundPoint>& hazards,
                                     const SiteParams& params);

// The recommendation on `second`'s grid and cloud with `second`'s cables
// plus every cable of `first` that the comparison found in view 1 only
// (missions recorded before maps were fused).
SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               const SiteParams& params);

}  // namespace nadir
