// The ground under a robot's footprint: the plane fitted to every cloud point
// within a disc on the ground, its tilt and how far the points stand off it.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/terrain/plane_grid.h"

namespace nadir {

// The cloud's points bucketed by plane-grid cell (built once per site
// choice), so that a disc visits only the cells whose points can lie in it.
class CellPointIndex {
 public:
  // Points flagged in `skip` (one flag per point, ignored unless it has
  // one) are left out.
  CellPointIndex(const PointCloud& cloud, const PlaneGrid& grid,
                 const std::vector<std::uint8_t>* skip = nullptr);
  // Indices into cloud.points of the points that fell into cell `cell`.
  const int* begin(int cell) const { return order_.data() + start_[std::size_t(cell)]; }
  const int* end(int cell) const { return order_.data() + start_[std::size_t(cell) + 1]; }

 private:
  std::vector<int> start_;  // cells + 1 offsets into order_
  std::vector<int> order_;  // point indices, grouped by cell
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

// The least-squares plane z = a x + b y + c (camera frame) through the
// points whose x/y lie within radius_m of (x_m, y_m). The disc's cells are
// found from the cells' point bounding boxes, so points outside every cell's
// box cannot be missed.
GroundDiscFit fit_ground_disc(const PointCloud& cloud, const PlaneGrid& grid,
                              const CellPointIndex& index, double x_m, double y_m, double radius_m,
                              double step_bin_m);

}  // namespace nadir
