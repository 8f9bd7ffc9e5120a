// Deployment site choice: a place in the largest traversable region where
// the robot's whole footprint fits at any heading, on level ground, far
// enough from every cable; and the same measures for any cell an operator
// picks.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/terrain/ground_disc.h"
#include "engine/terrain/plane_grid.h"
#include "engine/terrain/site_params.h"
#include "engine/terrain/traversability.h"

namespace nadir {

struct SiteScratch;  // engine/terrain/site_scratch.h

// A point on the ground to keep away from (e.g. below a cable), camera
// frame metres.
struct GroundPoint {
  double x_m = 0, y_m = 0;
  double height_m = 0;  // of what stands there above the ground (a cable's)
};

// What the site choice looks at.
struct SiteInputs {
  const PlaneGrid& grid;
  const Traversability& traversability;
  const PointCloud& cloud;  // the points the grid was fitted to
  const std::vector<GroundPoint>& hazards;
  SiteParams params;
  // One flag per cloud point: left out of the footprint's disc (a cable's
  // own points); nullptr: every point is ground.
  const std::vector<std::uint8_t>* skip = nullptr;
  // Buffers kept between choices (results never depend on what they held);
  // nullptr: the choice uses buffers of its own.
  SiteScratch* scratch = nullptr;
};

// How one cell measures up as a site. Distances are camera x/y metres from
// the cell's centre (the ground point of its central pixel).
struct SiteAssessment {
  int row = -1, col = -1;
  int region = -1;  // index into Traversability::regions; -1: not traversable
  // To the nearest border of the cell's region (towards a cell outside it or
  // the image edge) or drop-off, and to the nearest hazard point.
  double boundary_m = 0;
  double hazard_m = std::numeric_limits<double>::infinity();
  // The least 3D distance from the lowering line, swaying within
  // SiteParams::sway_deg of vertical below the UAV (at the cell's depth
  // above the ground), to a hazard at its height.
  double tether_m = std::numeric_limits<double>::infinity();
  double footprint_radius_m = 0;      // the room the robot needs all round
  GroundDiscFit ground;               // the plane under that disc
  std::vector<std::string> failures;  // why the robot may not be set down here

  bool safe() const { return failures.empty(); }
  double clearance_m() const { return boundary_m < hazard_m ? boundary_m : hazard_m; }
};

struct SiteRecommendation {
  bool found = false;
  int row = -1, col = -1;  // grid cell
  double clearance_m = 0;  // SiteAssessment::clearance_m of that cell
  std::string reason;      // why none was found, when found is false
  // When none was found: the refused place that came nearest (the most
  // clearance), where a re-survey from straight above may see enough; -1
  // when no cell had ground a site could be on.
  int promising_row = -1, promising_col = -1;
};

// The measures of cell (row, col); a failure for each rule it breaks:
// with SiteParams::require_room, boundary_m >= footprint_radius_m (so the
// disc lies on the site's ground with no drop-off inside), hazard_m >=
// cable_clearance_m, and the disc's plane within max_tilt_deg and max_step_m
// from at least min_disc_points points, min_disc_coverage of it seen.
SiteAssessment assess_site(const SiteInputs& in, int row, int col);

// SiteAssessment::hazard_m alone: from the ground point of cell (row, col)'s
// central pixel to the nearest hazard; infinity when there is none or the
// cell is outside the grid.
double nearest_hazard_m(const PlaneGrid& grid, int row, int col,
                        const std::vector<GroundPoint>& hazards);

// The safe cell of the largest traversable region with the largest
// clearance; within 1 micrometre, the one nearer the image centre, then the
// lower index. When none is safe, found is false and the reason says which
// rule no cell met.
SiteRecommendation recommend_site(const SiteInputs& in);

}  // namespace nadir
