// Where a detected cable is over the ground: the vertical projection of its
// own stereo points (the cable's pixels matched as something well above the
// ground), not the shadow of its pixels' rays on the ground plane, which
// lies farther out from the camera by the ratio of the two depths.
#pragma once

#include <vector>

#include "engine/analysis/cable_line.h"
#include "engine/cables/cable_detector.h"
#include "engine/cloud/point_cloud.h"
#include "engine/terrain/plane_grid.h"
#include "engine/terrain/site.h"

namespace nadir {

struct CableGround {
  // Camera x/y under the cable, metres, each with the cable's height there:
  // its fitted line across the whole view and kCableLineReachM beyond, or
  // (no line fitted) one point per sampled edge pixel.
  std::vector<GroundPoint> below_m;
  int elevated_points = 0;  // its own points found above the ground (0: see below)
  double height_m = 0;      // their median height above the ground beside them
  CableLine line;           // fitted to those points
};

// How far beyond the analysed ground a cable's line is carried: a cable does
// not end where the view does, and the other view, turned, sees up to a
// quarter of its width beyond this one's edge.
inline constexpr double kCableLineReachM = 1.0;
inline constexpr double kCableLineSpacingM = 0.02;

// A cable point is the nearest point to the camera within a few pixels of
// an edge pixel, standing at least min_height_m above the farthest point
// there (the ground beside the cable; cell planes will not do, a cable
// pulls them). Where an edge pixel has none (a stretch matched as ground,
// or holes), its ray at the cable's median depth stands in (the ray's
// ground shadow when no point of the cable stands out), so no part of a
// cable is ever dropped from the hazards.
// One CableGround per cable, in the cables' order (analyze_cloud keeps them
// in SiteAnalysis::cable_grounds, so no one locates a cable twice).
std::vector<CableGround> locate_cables(const PointCloud& cloud, const PlaneGrid& grid,
                                       const std::vector<Cable>& cables,
                                       double min_height_m = 0.05);

// The ground a cable's line is carried across on `grid`: its cells with
// points and kCableLineReachM all round.
GroundBox cable_line_reach(const PlaneGrid& grid);

// The below_m points of every cable, for the site to keep its distance from.
std::vector<GroundPoint> cable_hazards(const std::vector<CableGround>& grounds);

}  // namespace nadir
