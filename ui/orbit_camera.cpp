// view = T(pan, -distance) * Rz(roll) * Rx(pitch) * Ry(yaw) * Flip * T(-target),
// where Flip turns the cloud frame (y down, z forward) into OpenGL's eye frame
// (y up, looking down -z).
#include "ui/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace nadir::ui {
namespace {

using M = std::array<double, 16>;  // column-major

M identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

M multiply(const M& a, const M& b) {
  M r{};
  for (int c = 0; c < 4; ++c)
    for (int row = 0; row < 4; ++row) {
      double s = 0;
      for (int k = 0; k < 4; ++k) s += a[std::size_t(k * 4 + row)] * b[std::size_t(c * 4 + k)];
      r[std::size_t(c * 4 + row)] = s;
    }
  return r;
}

M translate(double x, double y, double z) {
  M m = identity();
  m[12] = x;
  m[13] = y;
  m[14] = z;
  return m;
}

double rad(double deg) { return deg * std::numbers::pi / 180; }

M rotate_axis(int axis, double deg) {
  const double c = std::cos(rad(deg)), s = std::sin(rad(deg));
  M m = identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  m[std::size_t(i * 4 + i)] = c;
  m[std::size_t(j * 4 + j)] = c;
  m[std::size_t(i * 4 + j)] = s;
  m[std::size_t(j * 4 + i)] = -s;
  return m;
}

M perspective(double fov_deg, double aspect, double near_m, double far_m) {
  const double f = 1 / std::tan(rad(fov_deg) / 2);
  M m{};
  m[0] = f / aspect;
  m[5] = f;
  m[10] = (far_m + near_m) / (near_m - far_m);
  m[11] = -1;
  m[14] = 2 * far_m * near_m / (near_m - far_m);
  return m;
}

}  // namespace

void OrbitCamera::reset(double x, double y, double z, double distance_m) {
  target_[0] = x;
  target_[1] = y;
  target_[2] = z;
  reset_distance_m_ = distance_m_ = std::max(distance_m, 1e-3);
  yaw_deg_ = pitch_deg_ = roll_deg_ = 0;
  pan_right_m_ = pan_up_m_ = 0;
  ++version_;
}

void OrbitCamera::rotate(double yaw_deg, double pitch_deg, double roll_deg) {
  yaw_deg_ = std::remainder(yaw_deg_ + yaw_deg, 360.0);
  pitch_deg_ = std::clamp(pitch_deg_ + pitch_deg, -89.0, 89.0);
  roll_deg_ = std::remainder(roll_deg_ + roll_deg, 360.0);
  ++version_;
}

void OrbitCamera::pan(double right, double up) {
  // One view height at the target's distance.
  const double height_m = 2 * distance_m_ * std::tan(rad(kFovDeg) / 2);
  pan_right_m_ += right * height_m;
  pan_up_m_ += up * height_m;
  ++version_;
}

void OrbitCamera::zoom(double factor) {
  distance_m_ = std::clamp(distance_m_ * factor, reset_distance_m_ * 0.01, reset_distance_m_ * 100);
  ++version_;
}

Mat4 OrbitCamera::view_projection(double aspect) const {
  const M flip = {1, 0, 0, 0, 0, -1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1};
  M view = translate(-target_[0], -target_[1], -target_[2]);
  view = multiply(flip, view);
  view = multiply(rotate_axis(1, yaw_deg_), view);
  view = multiply(rotate_axis(0, pitch_deg_), view);
  view = multiply(rotate_axis(2, roll_deg_), view);
  view = multiply(translate(pan_right_m_, pan_up_m_, -distance_m_), view);
  const double near_m = distance_m_ * 0.01;
  const double far_m = distance_m_ * 4 + reset_distance_m_ * 4;
  const M vp = multiply(perspective(kFovDeg, std::max(aspect, 1e-3), near_m, far_m), view);
  Mat4 out;
  for (std::size_t i = 0; i < 16; ++i) out[i] = float(vp[i]);
  return out;
}

std::array<double, 3> OrbitCamera::project(double x, double y, double z, double aspect) const {
  const Mat4 m = view_projection(aspect);
  const double p[4] = {x, y, z, 1};
  double clip[4] = {0, 0, 0, 0};
  for (int row = 0; row < 4; ++row)
    for (int k = 0; k < 4; ++k) clip[row] += m[std::size_t(k * 4 + row)] * p[k];
  return {clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]};
}

}  // namespace nadir::ui
