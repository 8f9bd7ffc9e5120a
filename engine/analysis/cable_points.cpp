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
        const float z = depth.at<float>(p.row, p.col);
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
  cv::Mat depth(cloud.height, cloud.width, CV_32F, cv::Scalar(0));  // 0: hole
  for (const CloudPoint& p : cloud.points)
    if (p.row < cloud.height && p.col < cloud.width) depth.at<float>(p.row, p.col) = p.z_m;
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
    flags[k] = ground.at<float>(p.row, p.col) - p.z_m >= min_height_m;
  }
  return flags;
}

PointCloud without_flagged(const PointCloud& cloud, const std::vector<std::uint8_t>& flags) {
  PointCloud out;
  out.width = cloud.width;
  out.height = cloud.height;
  out.time = cloud.time;
  out.image = cloud.image;
  out.points.reserve(cloud.points.size());
  for (std::size_t k = 0; k < cloud.points.size(); ++k)
    if (k >= flags.size() || !flags[k]) out.points.push_back(cloud.points[k]);
  return out;
}

}  // namespace nadir
