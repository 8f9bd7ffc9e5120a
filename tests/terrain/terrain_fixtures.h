// Shared helpers for the terrain tests: the synthetic camera's numbers and
// scenes whose steps line up with the 30 x 30 grid's cell borders.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "engine/terrain/plane_grid.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir::terrain_test {

// make_synthetic_cloud's pinhole: f = (w/2) / tan(hfov/2), centre (w-1)/2.
inline double focal_px(const testing::SyntheticScene& s) {
  return 0.5 * s.width / std::tan(0.5 * s.hfov_deg * std::numbers::pi / 180.0);
}

// Ground footprint of the whole image at depth z (pixel edges included).
inline double footprint_m2(const testing::SyntheticScene& s, double depth_m) {
  const double f = focal_px(s);
  return (s.width * depth_m / f) * (s.height * depth_m / f);
}

// Start pixel of grid cell k of `parts` over `size` pixels.
inline int cell_start_px(int k, int size, int parts) { return int(std::int64_t(k) * size / parts); }

// Ray direction u = x/z (or v = y/z) of the boundary between pixels start-1
// and start.
inline double border_u(const testing::SyntheticScene& s, int start_col) {
  return (start_col - 0.5 - 0.5 * (s.width - 1)) / focal_px(s);
}
inline double border_v(const testing::SyntheticScene& s, int start_row) {
  return (start_row - 0.5 - 0.5 * (s.height - 1)) / focal_px(s);
}

// Ground coordinate of a platform edge that the camera sees exactly on the
// pixel border with ray slope `w`: make_synthetic_cloud marks a pixel as
// platform when both its ground-level and its platform-top intersection lie
// on the platform, so the edge is at the depth of whichever is nearer the
// image centre. `platform_at_larger` = the platform lies at larger x (or y).
inline double edge_m(const testing::SyntheticScene& s, double w, double height_m,
                     bool platform_at_larger) {
  const bool outward = platform_at_larger ? w > 0 : w < 0;
  return (outward ? s.altitude_m - height_m : s.altitude_m) * w;
}

// A raised platform covering grid cells [r0, r1) x [c0, c1) of the default
// 30 x 30 grid exactly (bounds at the grid's outer edge extend far beyond).
inline testing::SyntheticScene platform_on_cells(int r0, int r1, int c0, int c1, double height_m) {
  testing::SyntheticScene s;
  constexpr double kFar = 100.0;
  const double x0 =
      c0 <= 0 ? -kFar : edge_m(s, border_u(s, cell_start_px(c0, s.width, 30)), height_m, true);
  const double x1 =
      c1 >= 30 ? kFar : edge_m(s, border_u(s, cell_start_px(c1, s.width, 30)), height_m, false);
  const double y0 =
      r0 <= 0 ? -kFar : edge_m(s, border_v(s, cell_start_px(r0, s.height, 30)), height_m, true);
  const double y1 =
      r1 >= 30 ? kFar : edge_m(s, border_v(s, cell_start_px(r1, s.height, 30)), height_m, false);
  s.ground_height_m = testing::platform(x0, y0, x1, y1, height_m);
  return s;
}

}  // namespace nadir::terrain_test
