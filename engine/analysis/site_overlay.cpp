// Draws the site analysis over the reference image.
#include "engine/analysis/site_overlay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string>

namespace nadir {
namespace {

cv::Rect cell_rect(const CellPlane& c) {
  return {c.col0, c.row0, c.col1 - c.col0, c.row1 - c.row0};
}

void tint(cv::Mat& image, const cv::Rect& rect, const cv::Scalar& color, double alpha) {
  cv::Mat roi = image(rect & cv::Rect(0, 0, image.cols, image.rows));
  cv::Mat fill(roi.size(), roi.type(), color);
  cv::addWeighted(roi, 1.0 - alpha, fill, alpha, 0.0, roi);
}

void draw_cells(cv::Mat& image, const SiteAnalysis& a) {
  const Traversability& t = a.traversability;
  for (std::size_t i = 0; i < a.grid.cells.size(); ++i) {
    const CellPlane& cell = a.grid.cells[i];
    if (!cell.valid) continue;
    const bool in_largest =
        t.largest_region >= 0 && t.region_of_cell[i] == t.regions[std::size_t(t.largest_region)].id;
    const cv::Scalar& color = in_largest        ? overlay_colors::kLargestRegion
                              : t.acceptable[i] ? overlay_colors::kAcceptable
                                                : overlay_colors::kUnacceptable;
    tint(image, cell_rect(cell), color, 0.35);
    cv::rectangle(image, cell_rect(cell), color * 0.6, 1);
  }
}

// The shared border of two 4-adjacent cells, drawn thick in red.
void draw_dropoffs(cv::Mat& image, const SiteAnalysis& a) {
  for (const DropOff& d : a.traversability.dropoffs) {
    const CellPlane& p = a.grid.cells[std::size_t(d.cell_a)];
    const CellPlane& q = a.grid.cells[std::size_t(d.cell_b)];
    cv::Point from, to;
    if (p.row == q.row) {
      const int col = std::max(p.col0, q.col0);
      from = {col, p.row0};
      to = {col, p.row1};
    } else {
      const int row = std::max(p.row0, q.row0);
      from = {p.col0, row};
      to = {p.col1, row};
    }
    cv::line(image, from, to, overlay_colors::kDropOff, 2);
  }
}

void draw_cables(cv::Mat& image, const SiteAnalysis& a) {
  for (const Cable& cable : a.cables.cables) {
    const cv::Vec3b color =
        cable.cls == CableClass::Primary ? cv::Vec3b(0, 0, 255) : cv::Vec3b(200, 40, 160);
    for (const PixelRC& px : cable.pixels)
      if (px.row < image.rows && px.col < image.cols) image.at<cv::Vec3b>(px.row, px.col) = color;
  }
}

// Where a ground point (camera x/y) is in the image: its ray through the
// plane of the cell it falls in, found from the ray at the mean depth.
std::optional<cv::Point> ground_pixel(const PlaneGrid& g, const GroundPoint& p, double mean_z) {
  double z = mean_z;
  for (int pass = 0; pass < 2; ++pass) {
    const double col = g.fx_px * p.x_m / z + g.cx_px, row = g.fy_px * p.y_m / z + g.cy_px;
    const int index = g.cell_index_of_pixel(row, col);
    if (index < 0 || !g.cells[std::size_t(index)].valid) break;
    const CellPlane& c = g.cells[std::size_t(index)];
    const double on_plane = c.a * p.x_m + c.b * p.y_m + c.c;
    if (on_plane > 0) z = on_plane;
  }
  const double col = g.fx_px * p.x_m / z + g.cx_px, row = g.fy_px * p.y_m / z + g.cy_px;
  if (!std::isfinite(col) || !std::isfinite(row)) return std::nullopt;
  return cv::Point(int(std::lround(col)), int(std::lround(row)));
}

// Text with a dark outline: readable on any cell colour.
void outlined_text(cv::Mat& image, const std::string& text, cv::Point at) {
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  cv::putText(image, text, at, font, 0.45, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
  cv::putText(image, text, at, font, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

// Every cable's height above the ground beside it, written at the middle of
// the ground under it. A map without cables of its own (the fused map) also
// dots that ground: the cables of both views it keeps clear of.
void draw_cable_grounds(cv::Mat& image, const SiteAnalysis& a) {
  const PlaneGrid& g = a.grid;
  if (a.cable_grounds.empty() || !g.has_camera) return;
  double z_sum = 0;
  int n = 0;
  for (const CellPlane& c : g.cells)
    if (c.valid) z_sum += c.centroid_z_m, ++n;
  if (n == 0) return;
  const bool dotted = a.cables.cables.empty();
  for (const CableGround& cable : a.cable_grounds) {
    if (cable.below_m.empty()) continue;
    for (std::size_t k = 0; dotted && k < cable.below_m.size(); k += 3)
      if (const auto px = ground_pixel(g, cable.below_m[k], z_sum / n))
        cv::circle(image, *px, 2, overlay_colors::kPrimaryCable, cv::FILLED);
    if (cable.elevated_points <= 0) continue;  // no height measured
    // The label sits at the middle of what was seen of the cable.
    const CableLine& l = cable.line;
    const GroundPoint at =
        l.fitted ? GroundPoint{l.x0_m, l.y0_m} : cable.below_m[cable.below_m.size() / 2];
    const auto mid = ground_pixel(g, at, z_sum / n);
    if (!mid) continue;
    char text[48];
    // A sag under 2 cm (or a fit bowing up) is within stereo's noise on a
    // 2 m span: the height alone is told.
    if (l.fitted && l.sag_m >= 0.02)
      std::snprintf(text, sizeof text, "%.2f m up, sags %.2f m", l.min_height_m(), l.sag_m);
    else if (l.fitted)
      std::snprintf(text, sizeof text, "%.2f m up", l.min_height_m());
    else
      std::snprintf(text, sizeof text, "%.2f m up", cable.height_m);
    outlined_text(image, text, {mid->x + 6, mid->y - 6});
  }
}

void draw_site(cv::Mat& image, const SiteAnalysis& a) {
  if (!a.site.found) return;
  const CellPlane& cell = a.grid.at(a.site.row, a.site.col);
  const cv::Rect r = cell_rect(cell);
  const cv::Point centre(r.x + r.width / 2, r.y + r.height / 2);
  const int radius = std::max(r.width, r.height);
  cv::circle(image, centre, radius, cv::Scalar(0, 0, 0), 4, cv::LINE_AA);
  cv::circle(image, centre, radius, overlay_colors::kSite, 2, cv::LINE_AA);
  cv::drawMarker(image, centre, overlay_colors::kSite, cv::MARKER_CROSS, radius, 2);
}

}  // namespace

cv::Mat cloud_background(const PointCloud& cloud) {
  if (!cloud.image.empty() && cloud.image.width == cloud.width &&
      cloud.image.height == cloud.height) {
    cv::Mat rgb(cloud.height, cloud.width, CV_8UC3,
                const_cast<std::uint8_t*>(cloud.image.rgb.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    return bgr;
  }
  // No image: nearer points brighter, holes black.
  cv::Mat grey(std::max(cloud.height, 1), std::max(cloud.width, 1), CV_8UC1, cv::Scalar(0));
  float z_min = 1e30f, z_max = -1e30f;
  for (const CloudPoint& p : cloud.points) {
    z_min = std::min(z_min, p.z_m);
    z_max = std::max(z_max, p.z_m);
  }
  const float span = std::max(z_max - z_min, 1e-6f);
  for (const CloudPoint& p : cloud.points)
    grey.at<std::uint8_t>(p.row, p.col) = std::uint8_t(60 + 195 * (z_max - p.z_m) / span);
  cv::Mat bgr;
  cv::cvtColor(grey, bgr, cv::COLOR_GRAY2BGR);
  return bgr;
}

cv::Mat draw_site_overlay(const PointCloud& cloud, const SiteAnalysis& analysis) {
  cv::Mat image = cloud_background(cloud);
  draw_cells(image, analysis);
  draw_dropoffs(image, analysis);
  draw_cables(image, analysis);
  draw_cable_grounds(image, analysis);
  draw_site(image, analysis);
  return image;
}

}  // namespace nadir
