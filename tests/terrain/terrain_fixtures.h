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
inline int cell_start_px(int k, int size, int parts) {
  return int(std::int64_t(k) * size / parts);
}

// Ground x (at the datum) of the boundary between pixel columns start-1 and
// start: a platform edge placed there falls exactly on a cell border.
inline double border_x_m(const testing::SyntheticScene& s, int start_col) {
  return s.altitude_m * (start_col - 0.5 - 0.5 * (s.width - 1)) / focal_px(s);
}
inline double border_y_m(const testing::SyntheticScene& s, int start_row) {
  return s.altitude_m * (start_row - 0.5 - 0.5 * (s.height - 1)) / focal_px(s);
}

// A platform covering grid cells [r0, r1) x [c0, c1) of the default 30 x 30
// grid exactly.
inline testing::SyntheticScene platform_on_cells(int r0, int r1, int c0, int c1,
                                                 double height_m) {
  testing::SyntheticScene s;
  const double x0 = border_x_m(s, cell_start_px(c0, s.width, 30));
  const double x1 = c1 >= 30 ? 100.0 : border_x_m(s, cell_start_px(c1, s.width, 30));
  const double y0 = r0 <= 0 ? -100.0 : border_y_m(s, cell_start_px(r0, s.height, 30));
  const double y1 = r1 >= 30 ? 100.0 : border_y_m(s, cell_start_px(r1, s.height, 30));
  const double xa = c0 <= 0 ? -100.0 : x0;
  s.ground_height_m = testing::platform(xa, y0, x1, y1, height_m);
  return s;
}

}  // namespace nadir::terrain_test
