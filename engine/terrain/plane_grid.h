// Best-fit planes z = a*x + b*y + c over a grid of image cells of an organised
// point cloud, and the pixel -> ground mapping derived from them.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/terrain/terrain_params.h"

namespace nadir {

// One grid cell. Coordinates are the cloud's camera frame (metres, x right,
// y down, z along the optical axis), so for a nadir view z is depth and the
// plane's tilt from the z axis is the ground slope.
struct CellPlane {
  int row = 0, col = 0;  // grid position
  int points = 0;        // points that fell into the cell
  // Enough points and not degenerate (points not all on one line or one spot).
  bool valid = false;
  double a = 0, b = 0, c = 0;             // z = a*x + b*y + c
  std::array<double, 3> normal{0, 0, 1};  // (-a, -b, 1) / |.|, unit length
  double slope_deg = 0;                   // angle between normal and z axis
  // Mean angle between this normal and those of the valid 8-neighbours; 0
  // when there are none (valid_neighbors == 0), which makes it unacceptable.
  double neighbor_angle_deg = 0;
  int valid_neighbors = 0;
  // Standard deviation (degrees, per axis) of the plane's tilt that the rig's
  // depth noise alone would give it (TerrainParams' noise model); 0 without a
  // camera model.
  double slope_sigma_deg = 0;
  // The slope test's plane: fitted to the points of this cell and its valid
  // neighbours within TerrainParams::slope_support_radius_cells (the cell
  // alone at 0), and its tilt sigma from the noise model.
  double support_slope_deg = 0;
  double support_slope_sigma_deg = 0;
  // What the neighbour test compares with the limit: each neighbour's angle
  // less k noise sigmas of the pair (never below 0), then their median or
  // mean (TerrainParams::median_neighbor_angle); 0 with no valid neighbour.
  double neighbor_test_deg = 0;
  double kurtosis = 0;        // excess kurtosis of residuals; NaN when off/undefined
  double rms_residual_m = 0;  // root mean square of z residuals
  // Ground area of the cell in the camera x/y plane (square metres): the
  // cell's four pixel-corner rays intersected with its plane, so holes and
  // the half pixel around the outer points count. Falls back to
  // points_bbox_area_m2 when the cloud does not fit a pinhole camera.
  double area_m2 = 0;
  // The thesis' area: x/y bounding box of the cell's points (smaller by about
  // one pixel pitch per side on a full cell).
  double points_bbox_area_m2 = 0;
  double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;  // bounding box of points
  int row0 = 0, row1 = 0, col0 = 0, col1 = 0;  // pixel bounds [row0,row1) x [col0,col1)
  double centroid_x_m = 0, centroid_y_m = 0, centroid_z_m = 0;  // mean of its points
};

struct PlaneGrid {
  int rows = 0, cols = 0;
  int width_px = 0, height_px = 0;  // the cloud's image size
  double mean_points_per_cell = 0;  // mean over valid cells; 0 when none
  // Pinhole model recovered from the cloud itself (x/z and y/z are affine in
  // the pixel column/row): u = (col - cx_px) / fx_px, v = (row - cy_px) / fy_px.
  // has_camera is false when the points do not fit one (then centroids and
  // bounding boxes are used instead of rays).
  bool has_camera = false;
  double fx_px = 0, fy_px = 0, cx_px = 0, cy_px = 0;
  std::vector<CellPlane> cells;  // row-major, rows * cols

  // The cell at grid (r, c); an invalid placeholder when out of range.
  const CellPlane& at(int r, int c) const;
  // Index of the cell holding pixel (row_px, col_px), clamped into the grid;
  // -1 when the grid is empty.
  int cell_index_of_pixel(double row_px, double col_px) const;
};

// fit_plane_grid's scratch memory (per-cell sums, pixel-to-cell tables),
// kept between calls by its owner (an AnalysisWorkspace holds one). One fit
// at a time.
class PlaneGridScratch {
 public:
  PlaneGridScratch();
  PlaneGridScratch(PlaneGridScratch&&) noexcept;
  PlaneGridScratch& operator=(PlaneGridScratch&&) noexcept;
  ~PlaneGridScratch();
  struct Buffers;  // defined in plane_grid.cpp

 private:
  friend PlaneGrid fit_plane_grid(const PointCloud&, const TerrainParams&, PlaneGridScratch&,
                                  const std::vector<std::uint8_t>*);
  std::unique_ptr<Buffers> buffers_;
};

// Fits every cell in one pass over the points (per-cell shifted sums, then a
// centred least-squares solve per cell), then the neighbour angles. Never
// fails: empty or degenerate input gives invalid cells. The same result
// with any scratch. `skip` (one flag per point, ignored unless it has one)
// leaves the flagged points out, as if the cloud did not hold them, without
// a copy of the cloud (7 MB of fresh pages in a new process).
PlaneGrid fit_plane_grid(const PointCloud& cloud, const TerrainParams& params,
                         PlaneGridScratch& scratch,
                         const std::vector<std::uint8_t>* skip = nullptr);
PlaneGrid fit_plane_grid(const PointCloud& cloud, const TerrainParams& params);

// Ground x/y (metres, camera frame) seen at an image pixel, including hole
// pixels: the pixel's ray intersected with the plane of its cell (or of the
// nearest valid cell). Without a camera model, the nearest valid cell's
// centroid. nullopt when no cell is valid or the pixel is not finite.
std::optional<std::array<double, 2>> pixel_to_ground_m(const PlaneGrid& grid, double row_px,
                                                       double col_px);

}  // namespace nadir
