// The cable's own points: the nearest to the camera around each edge pixel.
#include "engine/analysis/cable_ground.h"

#include <algorithm>
#include <optional>

namespace nadir {
namespace {

constexpr int kSearchPx = 3;        // an edge pixel lies within a few pixels of the cable's own
constexpr std::size_t kStride = 2;  // every other edge pixel: millimetres apart anyway

// The point at a pixel, -1 for a hole. A cloud in row-major pixel order (as
// stereo and the file readers give it) is searched by row: a table of row
// starts, where an index of the whole image would cost a new process 1.2 MB
// of fresh pages (4 ms) for a few thousand lookups. Any other order gets
// that index.
class PixelPoints {
 public:
  explicit PixelPoints(const PointCloud& cloud) : cloud_(cloud) {
    const int h = std::max(0, cloud.height), w = std::max(0, cloud.width);
    row_start_.assign(std::size_t(h) + 1, 0);
    long previous = -1;
    for (const CloudPoint& p : cloud.points) {
      const long at = p.row < h && p.col < w ? long(p.row) * w + p.col : -1;
      if (at <= previous) {
        index_every_pixel(h, w);
        return;
      }
      previous = at;
      ++row_start_[std::size_t(p.row) + 1];
    }
    for (std::size_t r = 1; r < row_start_.size(); ++r) row_start_[r] += row_start_[r - 1];
  }

  int at(int row, int col) const {
    if (!index_.empty()) return index_[std::size_t(row) * std::size_t(cloud_.width) + col];
    const auto first = cloud_.points.begin() + row_start_[std::size_t(row)];
    const auto last = cloud_.points.begin() + row_start_[std::size_t(row) + 1];
    const auto it = std::lower_bound(first, last, col,
                                     [](const CloudPoint& p, int c) { return int(p.col) < c; });
    return it != last && int(it->col) == col ? int(it - cloud_.points.begin()) : -1;
  }

 private:
  void index_every_pixel(int h, int w) {
    index_.assign(std::size_t(w) * std::size_t(h), -1);
    for (std::size_t k = 0; k < cloud_.points.size(); ++k) {
      const CloudPoint& p = cloud_.points[k];
      if (p.col < w && p.row < h) index_[std::size_t(p.row) * std::size_t(w) + p.col] = int(k);
    }
  }

  const PointCloud& cloud_;
  std::vector<int> row_start_;  // cloud.height + 1 offsets (row-major clouds)
  std::vector<int> index_;      // every pixel's point (other clouds)
};

// The points nearest to and farthest from the camera in the window around
// (row, col): at an edge pixel of a cable, the cable and the ground beside it.
struct NearFar {
  int near = -1, far = -1;
};
NearFar near_far(const PointCloud& cloud, const PixelPoints& at, int row, int col) {
  NearFar nf;
  for (int r = std::max(0, row - kSearchPx); r <= std::min(cloud.height - 1, row + kSearchPx); ++r)
    for (int c = std::max(0, col - kSearchPx); c <= std::min(cloud.width - 1, col + kSearchPx);
         ++c) {
      const int k = at.at(r, c);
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

CableGround locate(const PointCloud& cloud, const PixelPoints& at, const PlaneGrid& grid,
                   const Cable& cable, double min_height_m) {
  CableGround g;
  std::vector<double> heights, ground_depths;
  std::vector<CablePoint> own;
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
    own.push_back({q.x_m, q.y_m, height});
    heights.push_back(height);
    ground_depths.push_back(cloud.points[std::size_t(nf.far)].z_m);
  }
  g.elevated_points = int(heights.size());
  double cable_depth_m = 0;
  if (!heights.empty()) {
    g.height_m = median(heights);
    cable_depth_m = median(ground_depths) - g.height_m;
  }
  g.line = fit_cable_line(own);
  if (g.line.fitted)
    g.below_m = sample_cable_line(g.line, cable_line_reach(grid), kCableLineSpacingM);
  if (!g.below_m.empty()) return g;
  for (const CablePoint& p : own) g.below_m.push_back({p.x_m, p.y_m});
  for (PixelRC px : without)
    if (auto b = ray_below_cable(grid, px, cable_depth_m)) g.below_m.push_back(*b);
  for (GroundPoint& p : g.below_m) p.height_m = g.height_m;
  return g;
}

}  // namespace

std::vector<CableGround> locate_cables(const PointCloud& cloud, const PlaneGrid& grid,
                                       const std::vector<Cable>& cables, double min_height_m) {
  std::vector<CableGround> grounds;
  if (cables.empty()) return grounds;
  const PixelPoints at(cloud);
  for (const Cable& cable : cables) grounds.push_back(locate(cloud, at, grid, cable, min_height_m));
  return grounds;
}

GroundBox cable_line_reach(const PlaneGrid& grid) {
  GroundBox b{1e30, -1e30, 1e30, -1e30};
  for (const CellPlane& c : grid.cells) {
    if (c.points == 0) continue;
    b.x_min_m = std::min(b.x_min_m, c.x_min_m), b.x_max_m = std::max(b.x_max_m, c.x_max_m);
    b.y_min_m = std::min(b.y_min_m, c.y_min_m), b.y_max_m = std::max(b.y_max_m, c.y_max_m);
  }
  return {b.x_min_m - kCableLineReachM, b.x_max_m + kCableLineReachM, b.y_min_m - kCableLineReachM,
          b.y_max_m + kCableLineReachM};
}

std::vector<GroundPoint> cable_hazards(const std::vector<CableGround>& grounds) {
  std::vector<GroundPoint> hazards;
  for (const CableGround& g : grounds)
    hazards.insert(hazards.end(), g.below_m.begin(), g.below_m.end());
  return hazards;
}

}  // namespace nadir
