// A detected cable as a 3D model in its capture's level camera frame: a
// hanging cable lies in a vertical plane, so its vertical projection is a
// straight line, and its height along that line a shallow parabola (a
// catenary with little sag).
#pragma once

#include <vector>

#include "engine/analysis/level_transform.h"
#include "engine/terrain/site.h"

namespace nadir {

// One of the cable's own stereo points (camera frame, metres) and its height
// above the ground beside it.
struct CablePoint {
  double x_m = 0, y_m = 0;
  double height_m = 0;
};

struct CableLine {
  bool fitted = false;
  // The vertical projection: through (x0_m, y0_m), the middle of the seen
  // span, along the unit vector (dir_x, dir_y); s_m is the signed distance
  // along it from there.
  double x0_m = 0, y0_m = 0;
  double dir_x = 1, dir_y = 0;
  double s_min_m = 0, s_max_m = 0;  // the span its points cover
  // Height above the ground over the span: h(s) = a s^2 + b s + c.
  double a = 0, b = 0, c = 0;
  // How far the span's middle hangs below the straight line between its
  // ends (a (L/2)^2); negative when the fit bows up (noise on a short span).
  double sag_m = 0;
  double rms_m = 0;  // the points' horizontal distance from the line, rms
  int points = 0;    // the points the fit kept

  // The height at s_m, held at the span's ends beyond it (a cable rises
  // towards its poles, so that is the lower, cautious figure), never below 0.
  double height_at_m(double s_m) const;
  double min_height_m() const;  // over the span
  double length_m() const { return s_max_m - s_min_m; }
};

// A robust fit (outliers trimmed at 3 robust sigmas, at least 2 cm): the
// line through the points' principal axis, then the parabola of their
// heights (a straight height under min_parabola_span_m or too few points).
// Not fitted with fewer than min_points.
CableLine fit_cable_line(const std::vector<CablePoint>& points, int min_points = 20);

// Two fits of one cable (say, from the two views, in one frame): parallel
// within max_angle_deg, each one's middle within max_offset_m of the other's
// line, heights within max_height_m. Stereo places a cable to about 1 cm.
bool same_cable(const CableLine& p, const CableLine& q, double max_angle_deg = 5,
                double max_offset_m = 0.10, double max_height_m = 0.15);

// The line moved into another frame.
CableLine transformed(const CableLine& line, const LevelTransform& t);

// Points under the line every spacing_m wherever it crosses the box
// [x_min_m, x_max_m] x [y_min_m, y_max_m], each with the line's height there:
// the cable continues beyond the stretch whose points were seen, and the
// site must keep its distance from all of it.
struct GroundBox {
  double x_min_m, x_max_m, y_min_m, y_max_m;
};
std::vector<GroundPoint> sample_cable_line(const CableLine& line, const GroundBox& box,
                                           double spacing_m);

}  // namespace nadir
