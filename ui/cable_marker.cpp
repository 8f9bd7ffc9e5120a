// Hidden-cable markers: the expectation is only an orientation (the rotation
// does not say where the cable lies), so the line goes through the centre.
#include "ui/cable_marker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace nadir::ui {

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

std::vector<HiddenCableMarker> hidden_cable_markers(const CableViewComparison& comparison,
                                                    int view, int width, int height) {
  std::vector<HiddenCableMarker> markers;
  for (const HiddenCable& h : comparison.hidden) {
    if (h.view == view) continue;  // seen here: the overlay draws the cable itself
    markers.push_back({line_through(width / 2.0, height / 2.0, h.expected_orientation_deg, width,
                                    height),
                       "hidden cable expected here (seen in view " + std::to_string(h.view) +
                           " only)"});
  }
  return markers;
}

}  // namespace nadir::ui
