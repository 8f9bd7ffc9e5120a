// Hidden-cable markers: the other view's cable pixels go to the ground, into
// this view's camera frame through the two capture poses, and back to the
// pixel of the grid cell they fall in.
#include "ui/cable_marker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "mission/cross_view_site.h"

namespace nadir::ui {
namespace {

struct Pixel {
  double col = 0, row = 0;
};

// A pixel of the cable's line in `to`: the centre of the cell holding one of
// its ground points. The points' median offset across the expected direction
// places the line (a few stray edge pixels must not pull it); of the points
// on it, the one nearest the point below the camera is used. None when no
// such point lies in `to`'s grid.
std::optional<Pixel> cable_pixel_in(const CaptureOutcome& from, const CaptureOutcome& to,
                                    const CableGround& cable, double expected_orientation_deg) {
  const double a = expected_orientation_deg * std::numbers::pi / 180;
  const double nx = -std::sin(a), ny = std::cos(a);  // normal of the expected direction
  std::vector<GroundPoint> points;
  std::vector<double> offsets;
  for (const GroundPoint& g : cable.below_m) {
    points.push_back(transfer_ground_point(from, to, g));
    offsets.push_back(points.back().x_m * nx + points.back().y_m * ny);
  }
  if (points.empty()) return std::nullopt;
  std::vector<double> sorted = offsets;
  std::nth_element(sorted.begin(), sorted.begin() + long(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  constexpr double kOnLineM = 0.03;

  // The points on the line, nearest the camera first; the first that lies in
  // a valid cell gives the pixel (the cell search runs once per frame).
  std::vector<std::pair<double, std::size_t>> on_line;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (std::abs(offsets[i] - median) <= kOnLineM)
      on_line.emplace_back(std::hypot(points[i].x_m, points[i].y_m), i);
  std::sort(on_line.begin(), on_line.end());
  for (const auto& [d, i] : on_line) {
    const GroundPoint& p = points[i];
    for (const CellPlane& c : to.analysis.grid.cells)
      if (c.valid && p.x_m >= c.x_min_m && p.x_m <= c.x_max_m && p.y_m >= c.y_min_m &&
          p.y_m <= c.y_max_m)
        return Pixel{(c.col0 + c.col1) / 2.0, (c.row0 + c.row1) / 2.0};
  }
  return std::nullopt;
}

}  // namespace

ImageSegment line_through(double cc, double cr, double orientation_deg, int width, int height) {
  const double a = orientation_deg * std::numbers::pi / 180;
  const double dc = std::cos(a), dr = std::sin(a);
  // Largest t in both directions that keeps the point inside [0,w]x[0,h].
  auto reach = [&](double sign) {
    double t = std::numeric_limits<double>::max();
    const double vc = sign * dc, vr = sign * dr;
    if (vc > 1e-12) t = std::min(t, (width - cc) / vc);
    if (vc < -1e-12) t = std::min(t, -cc / vc);
    if (vr > 1e-12) t = std::min(t, (height - cr) / vr);
    if (vr < -1e-12) t = std::min(t, -cr / vr);
    return std::max(0.0, t);
  };
  const double t1 = reach(1), t0 = reach(-1);
  return {cc - t0 * dc, cr - t0 * dr, cc + t1 * dc, cr + t1 * dr};
}

std::vector<HiddenCableMarker> hidden_cable_markers(const MissionModel& m, int view, int width,
                                                    int height) {
  std::vector<HiddenCableMarker> markers;
  if (!m.cable_views || !m.capture(1) || !m.capture(2) || view < 1 || view > 2) return markers;
  for (const HiddenCable& h : m.cable_views->hidden) {
    if (h.view == view) continue;  // seen here: the overlay draws the cable itself
    const CaptureOutcome& from = *m.capture(h.view);
    const auto& grounds = from.analysis.cable_grounds;
    std::optional<Pixel> at;
    if (h.cable_index >= 0 && std::size_t(h.cable_index) < grounds.size())
      at = cable_pixel_in(from, *m.capture(view), grounds[std::size_t(h.cable_index)],
                          h.expected_orientation_deg);
    const Pixel through = at.value_or(Pixel{width / 2.0, height / 2.0});
    markers.push_back(
        {line_through(through.col, through.row, h.expected_orientation_deg, width, height),
         "hidden cable expected " + std::string(at ? "here" : "at this angle, outside this view") +
             " (seen in view " + std::to_string(h.view) + " only)"});
  }
  return markers;
}

}  // namespace nadir::ui
