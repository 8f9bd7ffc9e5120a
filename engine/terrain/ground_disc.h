// The ground under a robot's footprint: the plane fitted to every cloud point
// within a disc on the ground, its tilt and how far the points stand off it.
#pragma once

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/common/scratch_memory.h"
#include "engine/terrain/plane_grid.h"

namespace nadir {

// The cloud's points bucketed by plane-grid cell (built once per site
// choice), so that a disc visits only the cells whose points can lie in it,
// and finds those a grid row at a time.
class CellPointIndex {
 public:
  // Points flagged in `skip` (one flag per point, ignored unless it has
  // one) are left out.
  CellPointIndex(const PointCloud& cloud, const PlaneGrid& grid,
                 const std::vector<std::uint8_t>* skip = nullptr);
  // Indices into cloud.points of the points that fell into cell `cell`.
  const int* begin(int cell) const { return order_.data() + start_[std::size_t(cell)]; }
  const int* end(int cell) const { return order_.data() + start_[std::size_t(cell) + 1]; }

  // Whether `grid` has the shape of the one the index was built on (then
  // columns_near may be asked about it).
  bool matches(const PlaneGrid& grid) const;
  // Columns [first, second] of grid row `row` beyond which no cell with
  // points has a box (CellPlane::x_min_m ...) within radius_m of (x_m, y_m);
  // first > second when none in the row has. By the same arithmetic as that
  // test, so it leaves out only cells the test would.
  std::pair<int, int> columns_near(int row, double x_m, double y_m, double radius_m) const;
  // Whether every point of cell `cell` lies within radius_m of (x_m, y_m),
  // by the arithmetic a point's own test uses (so each would pass it).
  bool cell_within(int cell, double x_m, double y_m, double radius_m) const;

 private:
  void index_rows(const PlaneGrid& grid);

  std::vector<int> start_;   // cells + 1 offsets into order_
  ScratchArray<int> order_;  // point indices, grouped by cell
  int rows_ = 0, cols_ = 0;
  // Per grid row, over its cells with points: the least and greatest y, and
  // the running greatest x_max_m from the left and least x_min_m from the
  // right, which only grow along the row (so a binary search finds where a
  // disc's reach begins and ends). A NaN in a row: its cells are all asked.
  std::vector<double> row_y0_, row_y1_, max_x1_, min_x0_;
  std::vector<char> row_nan_;
  // Per cell, the box of its indexed points (as the floats they hold);
  // boxed_ false when a coordinate is not finite.
  std::vector<std::array<float, 4>> box_;
  std::vector<char> boxed_;
};

struct GroundDiscFit {
  int points = 0;       // cloud points in the disc
  double tilt_deg = 0;  // angle of the fitted plane's normal from the camera axis
  // The largest |median z residual| from that plane over the disc's square
  // bins (step_bin_m wide) holding at least kMinBinPoints points: stereo's
  // depth noise (sd about 1.7 cm at 2.5 m on the default rig, so that 1 %
  // of a flat disc's points stand 4.5 cm off) averages out over a bin,
  // while a step or a bump as wide as a bin stays.
  double step_m = 0;
  bool fitted = false;  // at least 3 points, not all on a line
};

inline constexpr int kMinBinPoints = 8;

// GroundDiscFit::points alone: the points fit_ground_disc would fit, without
// the fit (a disc refused for too few points, or too little seen, needs no
// more).
int count_ground_disc_points(const PointCloud& cloud, const PlaneGrid& grid,
                             const CellPointIndex& index, double x_m, double y_m, double radius_m);

// The least-squares plane z = a x + b y + c (camera frame) through the
// points whose x/y lie within radius_m of (x_m, y_m). The disc's cells are
// found from the cells' point bounding boxes, so points outside every cell's
// box cannot be missed.
GroundDiscFit fit_ground_disc(const PointCloud& cloud, const PlaneGrid& grid,
                              const CellPointIndex& index, double x_m, double y_m, double radius_m,
                              double step_bin_m);

}  // namespace nadir
