// TerrainParams: the tunable thresholds of the terrain analysis (planes,
// acceptability, traversability graph, site choice), defaults from the thesis.
#pragma once

namespace nadir {

struct TerrainParams {
  // Grid of best-fit planes over the image (each clamped to 1..4096). Cells
  // are half-open pixel ranges: row0 = r * height / grid_rows (integer
  // division), row1 = the next cell's row0; the same for columns.
  int grid_rows = 30;
  int grid_cols = 30;
  // A cell needs at least this many points for a plane (3 points always fit
  // exactly, so they say nothing about flatness).
  int min_points_per_cell = 4;
  // Density-adaptive acceptability: limit_deg = base / mean points per valid
  // cell. Sparse clouds give noisier planes and so need a looser limit.
  double density_limit_base = 2100;
  // Cap on the adaptive limit (degrees): the steepest slope the robot may
  // drive on. 20 degrees is what small tracked sampling robots climb with
  // margin, sits just above the thesis' sparse-cloud limit (about 18 degrees
  // at 33 % density) so it only bites on very sparse clouds, where 2100 / n
  // would otherwise accept anything (n = 20 gives 105 degrees).
  double robot_slope_limit_deg = 20;
  // Traversability edge: normals of 4-adjacent cells differ by less than this.
  double max_normal_difference_deg = 7;
  // The neighbour angle a cell is judged by (with its slope, against the
  // limit): the median over its valid 8-neighbours, so that one odd
  // neighbour (a cell under an undetected cable, a stray plane) does not
  // reject every flat cell around it; false: the thesis' mean.
  bool median_neighbor_angle = true;
  // Traversability edge: the two planes' heights along their shared border
  // differ by less than this (metres); otherwise the border is a drop-off.
  // 0.04 m is the thesis' documented value (its code used 0.07).
  double max_border_dropoff_m = 0.04;
  // Excess kurtosis of each cell's residuals (costs a second pass over the
  // points); NaN in CellPlane::kurtosis when off.
  bool compute_kurtosis = false;
};

}  // namespace nadir
