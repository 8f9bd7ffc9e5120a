// A level rigid motion between two nadir camera frames, for moving points
// and cable models from one capture's frame into another's.
#pragma once

#include <array>

namespace nadir {

// Camera frames: x right, y down the image, z along the optical axis; the
// yaw is a rotation about z, altitude a shift of z.
// x' = r00 x + r01 y + tx, y' = r10 x + r11 y + ty, z' = z + tz.
struct LevelTransform {
  double r00 = 1, r01 = 0, r10 = 0, r11 = 1;
  double tx_m = 0, ty_m = 0, tz_m = 0;

  std::array<double, 3> apply(double x_m, double y_m, double z_m) const {
    return {r00 * x_m + r01 * y_m + tx_m, r10 * x_m + r11 * y_m + ty_m, z_m + tz_m};
  }
  // A direction (no translation).
  std::array<double, 2> rotate(double dx, double dy) const {
    return {r00 * dx + r01 * dy, r10 * dx + r11 * dy};
  }
};

}  // namespace nadir
