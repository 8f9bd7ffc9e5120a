// Cable points: near a cable's edge pixels and well above the ground there.
#include "engine/analysis/cable_points.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace nadir {
namespace {

// The band around the edges a cable can fill: its widest expected width at
// the nearest depth seen on its edges.
int band_px(const PointCloud& cloud, const cv::Mat& depth, const PlaneGrid& grid,
            const std::vector<Cable>& cables, double max_cable_width_m) {
  constexpr int kFallbackPx = 12, kMaxPx = 60;
  float nearest = 0;
  for (const Cable& c : cables)
    for (const PixelRC& p : c.pixels)
      if (p.row < cloud.height && p.col < cloud.width) {
        const float z = depth.at<std::uint16_t>(p.row, p.col) * 1e-3f;
        if (z > 0 && (nearest == 0 || z < nearest)) nearest = z;
      }
  if (!grid.has_camera || nearest <= 0) return kFallbackPx;
  return std::clamp(int(std::ceil(max_cable_width_m * grid.fx_px / nearest)) + 2, 3, kMaxPx);
}

}  // namespace

std::vector<std::uint8_t> cable_point_flags(const PointCloud& cloud, const PlaneGrid& grid,
                                            const std::vector<Cable>& cables,
                                            double max_cable_width_m, double min_height_m) {
  std::vector<std::uint8_t> flags(cloud.points.size(), 0);
  if (cables.empty() || cloud.width <= 0 || cloud.height <= 0) return flags;
  // Depth in millimetres (0: hole): integer dilation is many times faster
  // than float, and a millimetre is far below the heights compared.
  cv::Mat depth(cloud.height, cloud.width, CV_16U, cv::Scalar(0));
  for (const CloudPoint& p : cloud.points)
    if (p.row < cloud.height && p.col < cloud.width)
      depth.at<std::uint16_t>(p.row, p.col) =
          std::uint16_t(std::clamp(double(p.z_m) * 1000 + 0.5, 0.0, 65535.0));
  cv::Mat edges(cloud.height, cloud.width, CV_8U, cv::Scalar(0));
  for (const Cable& c : cables)
    for (const PixelRC& p : c.pixels)
      if (p.row < cloud.height && p.col < cloud.width) edges.at<std::uint8_t>(p.row, p.col) = 255;
  const int r = band_px(cloud, depth, grid, cables, max_cable_width_m);
  const cv::Mat square = cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1});
  cv::Mat band, ground;
  cv::dilate(edges, band, square);
  cv::dilate(depth, ground, square);  // the farthest point within the band's reach
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    if (p.row >= cloud.height || p.col >= cloud.width || !band.at<std::uint8_t>(p.row, p.col))
      continue;
    flags[k] = ground.at<std::uint16_t>(p.row, p.col) * 1e-3 - p.z_m >= min_height_m;
  }
  return flags;
}

void copy_unflagged(const PointCloud& cloud, const std::vector<std::uint8_t>& flags,
                    PointCloud& out) {
  out.width = cloud.width;
  out.height = cloud.height;
  out.time = cloud.time;
  out.points.clear();
  // Once, to the cloud's size: growing by doubling would touch about twice
  // the memory, and fresh pages are what a cold analysis pays most for.
  out.points.reserve(cloud.points.size());
  for (std::size_t k = 0; k < cloud.points.size(); ++k)
    if (k >= flags.size() || !flags[k]) out.points.push_back(cloud.points[k]);
}

}  // namespace nadir
