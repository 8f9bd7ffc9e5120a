// The site choice before the segment index, kept as the reference that
// tests and bench_analysis compare recommend_site with (same results, slower).
#pragma once

#include "engine/terrain/site.h"

namespace nadir::brute_force {

// nadir::recommend_site by a cell x obstacle and cell x hazard loop.
SiteRecommendation recommend_site(const SiteInputs& in);

// The distances of cell (row, col) of the grid (boundary_m, hazard_m,
// tether_m, footprint_radius_m) and the room rules' failures, by the same
// loops; the cell must be in the grid and have a plane.
SiteAssessment measure_room(const SiteInputs& in, int row, int col);

// nadir::fit_ground_disc as it was, testing every cell's box.
GroundDiscFit fit_ground_disc(const PointCloud& cloud, const PlaneGrid& grid, double x_m,
                              double y_m, double radius_m, double step_bin_m);

}  // namespace nadir::brute_force
