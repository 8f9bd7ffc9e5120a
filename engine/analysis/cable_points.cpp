// Cable points: near a cable's edge pixels and well above the ground there.
#include "engine/analysis/cable_points.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace nadir {
namespace {

constexpr int kBlockPx = 4;

// The band around the edges a cable can fill: its widest expected width at
// the nearest depth seen on its edges' blocks (`nearest_mm`: each block's
// nearest depth, 0 for none).
int band_px(const PointCloud& cloud, const cv::Mat& nearest_mm, const PlaneGrid& grid,
            const std::vector<Cable>& cables, double max_cable_width_m) {
  constexpr int kFallbackPx = 12, kMaxPx = 60;
  float nearest = 0;
  for (const Cable& c : cables)
    for (const PixelRC& p : c.pixels)
      if (p.row < cloud.height && p.col < cloud.width) {
        const float z = nearest_mm.at<std::uint16_t>(p.row / kBlockPx, p.col / kBlockPx) * 1e-3f;
        if (z > 0 && (nearest == 0 || z < nearest)) nearest = z;
      }
  if (!grid.has_camera || nearest <= 0) return kFallbackPx;
  return std::clamp(int(std::ceil(max_cable_width_m * grid.fx_px / nearest)) + 2, 3, kMaxPx);
}

}  // namespace

void cable_point_flags(const PointCloud& cloud, const PlaneGrid& grid,
                       const std::vector<Cable>& cables, double max_cable_width_m,
                       std::vector<std::uint8_t>& flags, double min_height_m) {
  flags.assign(cloud.points.size(), 0);
  if (cables.empty() || cloud.width <= 0 || cloud.height <= 0) return;
  // The depth (millimetres, 0: hole) and the cables' edges on blocks of
  // kBlockPx x kBlockPx pixels, the farthest depth of each block: 16 times
  // less memory than the full image, whose fresh pages were most of what a
  // new process paid here (9 of 10 ms), for a window at most kBlockPx - 1
  // pixels wider than the band. A millimetre is far below the heights
  // compared, and integer dilation is many times faster than float.
  const int rows = (cloud.height + kBlockPx - 1) / kBlockPx;
  const int cols = (cloud.width + kBlockPx - 1) / kBlockPx;
  cv::Mat edges(rows, cols, CV_8U, cv::Scalar(0));
  for (const Cable& c : cables)
    for (const PixelRC& p : c.pixels)
      if (p.row < cloud.height && p.col < cloud.width)
        edges.at<std::uint8_t>(p.row / kBlockPx, p.col / kBlockPx) = 255;
  cv::Mat depth(rows, cols, CV_16U, cv::Scalar(0)), nearest(rows, cols, CV_16U, cv::Scalar(0));
  const auto block = [&](const CloudPoint& p) {
    return std::size_t(p.row / kBlockPx) * std::size_t(cols) + std::size_t(p.col / kBlockPx);
  };
  const auto millimetres = [](float z_m) {
    return std::uint16_t(std::clamp(z_m * 1000.0f + 0.5f, 0.0f, 65535.0f));
  };
  auto* far = depth.ptr<std::uint16_t>();
  auto* near = nearest.ptr<std::uint16_t>();
  const std::uint8_t* edge = edges.ptr<std::uint8_t>();
  for (const CloudPoint& p : cloud.points) {
    if (p.row >= cloud.height || p.col >= cloud.width) continue;
    const std::size_t b = block(p);
    const std::uint16_t z_mm = millimetres(p.z_m);
    far[b] = std::max(far[b], z_mm);
    if (edge[b] && z_mm > 0 && (near[b] == 0 || z_mm < near[b])) near[b] = z_mm;
  }
  const int r =
      (band_px(cloud, nearest, grid, cables, max_cable_width_m) + kBlockPx - 1) / kBlockPx;
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1});
  cv::Mat band, ground;
  cv::dilate(edges, band, square);
  cv::dilate(depth, ground, square);  // the farthest point within the band's reach
  const std::uint8_t* in_band = band.ptr<std::uint8_t>();
  const std::uint16_t* ground_mm = ground.ptr<std::uint16_t>();
  const double min_height_mm = min_height_m * 1000;
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    if (p.row >= cloud.height || p.col >= cloud.width) continue;
    const std::size_t b = block(p);
    if (in_band[b]) flags[k] = ground_mm[b] - double(p.z_m) * 1000 >= min_height_mm;
  }
}

std::vector<std::uint8_t> cable_point_flags(const PointCloud& cloud, const PlaneGrid& grid,
                                            const std::vector<Cable>& cables,
                                            double max_cable_width_m, double min_height_m) {
  std::vector<std::uint8_t> flags;
  cable_point_flags(cloud, grid, cables, max_cable_width_m, flags, min_height_m);
  return flags;
}

}  // namespace nadir
