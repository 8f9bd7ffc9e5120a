// The cable's own points: the nearest to the camera around each edge pixel.
#include "engine/analysis/cable_ground.h"

#include <algorithm>
#include <optional>

namespace nadir {
namespace {

constexpr int kSearchPx = 3;        // an edge pixel lies within a few pixels of the cable's own
constexpr std::size_t kStride = 2;  // every other edge pixel: millimetres apart anyway

// Index of the point at each pixel, -1 for holes.
std::vector<int> pixel_points(const PointCloud& cloud) {
  std::vector<int> at(
      std::size_t(std::max(0, cloud.width)) * std::size_t(std::max(0, cloud.height)), -1);
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    if (p.col < cloud.width && p.row < cloud.height)
      at[std::size_t(p.row) * std::size_t(cloud.width) + p.col] = int(k);
  }
  return at;
}

// The points nearest to and farthest from the camera in the window around
// (row, col): at an edge pixel of a cable, the cable and the ground beside it.
struct NearFar {
  int near = -1, far = -1;
};
NearFar near_far(const PointCloud& cloud, const std::vector<int>& at, int row, int col) {
  NearFar nf;
  for (int r = std::max(0, row - kSearchPx); r <= std::min(cloud.height - 1, row + kSearchPx); ++r)
    for (int c = std::max(0, col - kSearchPx); c <= std::min(cloud.width - 1, col + kSearchPx);
         ++c) {
      const int k = at[std::size_t(r) * std::size_t(cloud.width) + std::size_t(c)];
      if (k < 0) continue;
      const float z = cloud.points[std::size_t(k)].z_m;
      if (nf.near < 0 || z < cloud.points[std::size_t(nf.near)].z_m) nf.near = k;
      if (nf.far < 0 || z > cloud.points[std::size_t(nf.far)].z_m) nf.far = k;
    }
  return nf;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Where a pixel without a cable point of its own sees the cable: its ray at
// the cable's median depth (the ground's median depth less the cable's
// median height), or, with no depth known, the ray's ground shadow.
std::optional<GroundPoint> ray_below_cable(const PlaneGrid& grid, PixelRC px,
                                           double cable_depth_m) {
  if (grid.has_camera && cable_depth_m > 0)
    return GroundPoint{(px.col - grid.cx_px) / grid.fx_px * cable_depth_m,
                       (px.row - grid.cy_px) / grid.fy_px * cable_depth_m};
  const auto xy = pixel_to_ground_m(grid, px.row, px.col);
  if (!xy) return std::nullopt;
  return GroundPoint{(*xy)[0], (*xy)[1]};
}

CableGround locate(const PointCloud& cloud, const std::vector<int>& at, const PlaneGrid& grid,
                   const Cable& cable, double min_height_m) {
  CableGround g;
  std::vector<double> heights, ground_depths;
  std::vector<PixelRC> without;  // sampled pixels with no cable point near
  for (std::size_t k = 0; k < cable.pixels.size(); k += kStride) {
    const PixelRC px = cable.pixels[k];
    const NearFar nf = near_far(cloud, at, px.row, px.col);
    const double height = nf.near < 0 ? 0
                                      : double(cloud.points[std::size_t(nf.far)].z_m) -
                                            double(cloud.points[std::size_t(nf.near)].z_m);
    if (height < min_height_m) {
      without.push_back(px);
      continue;
    }
    const CloudPoint& q = cloud.points[std::size_t(nf.near)];
    g.below_m.push_back({q.x_m, q.y_m});
    heights.push_back(height);
    ground_depths.push_back(cloud.points[std::size_t(nf.far)].z_m);
  }
  g.elevated_points = int(heights.size());
  double cable_depth_m = 0;
  if (!heights.empty()) {
    g.height_m = median(heights);
    cable_depth_m = median(ground_depths) - g.height_m;
  }
  for (PixelRC px : without)
    if (auto b = ray_below_cable(grid, px, cable_depth_m)) g.below_m.push_back(*b);
  return g;
}

}  // namespace

std::vector<CableGround> locate_cables(const PointCloud& cloud, const PlaneGrid& grid,
                                       const std::vector<Cable>& cables, double min_height_m) {
  std::vector<CableGround> grounds;
  if (cables.empty()) return grounds;
  const std::vector<int> at = pixel_points(cloud);
  for (const Cable& cable : cables) grounds.push_back(locate(cloud, at, grid, cable, min_height_m));
  return grounds;
}

std::vector<GroundPoint> cable_hazards(const std::vector<CableGround>& grounds) {
  std::vector<GroundPoint> hazards;
  for (const CableGround& g : grounds)
    hazards.insert(hazards.end(), g.below_m.begin(), g.below_m.end());
  return hazards;
}

}  // namespace nadir
