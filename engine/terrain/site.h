// Deployment site recommendation: the cell of the largest traversable region
// farthest from its boundary, from drop-offs and from hazards.
#pragma once

#include <string>
#include <vector>

#include "engine/terrain/plane_grid.h"
#include "engine/terrain/traversability.h"

namespace nadir {

// A point on the ground to keep away from (e.g. a cable pixel mapped with
// pixel_to_ground_m), camera frame metres.
struct GroundPoint {
  double x_m = 0, y_m = 0;
};

struct SiteRecommendation {
  bool found = false;
  int row = -1, col = -1;  // grid cell
  double clearance_m = 0;  // distance from the cell centre to the nearest obstacle
  std::string reason;      // why none was found, when found is false
};

// Clearance of a region cell = distance (camera x/y, metres) from its centre
// (the ground point of its central pixel) to the nearest of: the region's
// boundary (every border segment between a region cell and a non-region cell
// or the image edge, as the segment between the two pixel-corner ground
// points), every drop-off border segment, and every hazard point. The cell
// with the largest clearance wins; within 1 micrometre, the one whose centre
// pixel is nearer the image centre, then the lower index.
SiteRecommendation recommend_site(const PlaneGrid& grid, const Traversability& trav,
                                  const std::vector<GroundPoint>& hazards_m);

}  // namespace nadir
