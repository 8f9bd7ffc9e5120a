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
  // Noise model of the stereo rig (issue 11): a point's depth error is
  // sigma_z = Z^2 * disparity_sigma_px / (f_px * stereo_baseline_m), f_px the
  // focal length recovered from the cloud itself (PlaneGrid::fx_px), Z the
  // cell's depth. A cell's plane then tilts by
  // sigma_z * sqrt(trace(S^-1) / 2) per axis (S: the centred x/y scatter of its
  // points), CellPlane::slope_sigma_deg: small for a full cell near the
  // camera, larger far away, on partial cells and on sparse clouds.
  // Defaults: the simulated rig (assets/scenes: 640 x 480, 50 deg hfov,
  // f = 686 px, baseline 0.24 m, 2.5 m hover).
  double stereo_baseline_m = 0.24;
  // The disparity noise (pixels) that, taken as independent per point,
  // explains the tilt of level cells measured against the simulator's truth.
  // It is an effective figure, above the matcher's per-pixel sub-pixel noise,
  // because neighbouring disparities share their errors (3 px window, SGBM's
  // path smoothing). Larger: more tolerance everywhere (fewer flat cells
  // rejected, a real slope near the limit accepted sooner).
  double disparity_sigma_px = 0.3;
  // How many sigmas of that noise the tests allow on top of the limit: a
  // cell passes the slope test when slope < limit + k * slope_sigma, and a
  // neighbour counts only the angle beyond k * sqrt(sigma_i^2 + sigma_j^2).
  // 0 = the thesis' fixed limit at any range. Off by default, by measurement
  // (README, "Flat ground"): on mission_default 1-40, k = 1 and 3 (with the
  // median) let 226 and 245 clearly unsafe cells through against 164 at 0;
  // the level cells' tilt has a heavy tail (median 0.88 sigma at 0.3 px, 90th
  // percentile 5.0 sigma, where independent noise gives 2.15), so sigma
  // does not bound it.
  double noise_tolerance_sigmas = 0;
  // The noise can widen the slope limit by at most this (degrees), so a far
  // or sparse cell is never let through at any tilt: limit + this stays under
  // the 10 deg that is clearly unsafe with the dense default (6.2-6.6 deg).
  double max_noise_widening_deg = 3;
  // The slope test judges the plane through the points of the cell and of
  // its valid neighbours up to this many cells away (1: the 3 x 3 block,
  // about 0.17 m at 2.5 m; the robot is 0.5 x 0.4 m), not the cell's own
  // 6 cm plane: stereo tilts a single cell's plane by a median 1.7 deg and a
  // 90th percentile of 10 deg on level ground, so a lone cell cannot tell 6
  // from 10 deg. A one-cell bump is still caught by its own neighbour test
  // and by the traversability edges; a step within the block tilts the
  // block's plane and rejects the cells beside it. 0 = the cell alone (the
  // thesis), the default: measured, 1 gained little (mission_default 1-40:
  // flat cells rejected 39.2 -> 38.9 %, clearly unsafe accepted 114 -> 94)
  // and it rejects the flat cells beside every step, even a 3 cm one the
  // robot drives over (Traversability.DropOffThresholdIsFourCentimetres).
  int slope_support_radius_cells = 0;
  // The neighbour angle a cell is judged by (with its slope, against the
  // limit): the median over its valid 8-neighbours, so that one odd
  // neighbour (a cell under a cable, a stray plane at the band edge) does not
  // reject every flat cell around it; false: the thesis' mean. A real slope
  // change is still cut by the traversability edge (max_normal_difference_deg).
  // Off by default, by measurement: on mission_default 1-40 it cut the flat
  // cells rejected from 38.9 % to 33.7 % but let 164 clearly unsafe cells
  // through against 94 with the mean.
  bool median_neighbor_angle = false;
  // Traversability edge: normals of 4-adjacent cells differ by less than this.
  double max_normal_difference_deg = 7;
  // Traversability edge: the two planes' heights along their shared border
  // differ by less than this (metres); otherwise the border is a drop-off.
  // 0.04 m is the thesis' documented value (its code used 0.07).
  double max_border_dropoff_m = 0.04;
  // Excess kurtosis of each cell's residuals (costs a second pass over the
  // points); NaN in CellPlane::kurtosis when off.
  bool compute_kurtosis = false;
};

}  // namespace nadir
