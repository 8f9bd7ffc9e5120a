// OrbitCamera: the 3D view's camera. It orbits a target point of the cloud
// (yaw/pitch/roll), pans and zooms; reset looks straight down the capture
// camera's axis, so the default 3D view matches the 2D image.
#pragma once

#include <array>

namespace nadir::ui {

using Mat4 = std::array<float, 16>;  // column-major, as OpenGL takes it

class OrbitCamera {
 public:
  // target: the point orbited (cloud frame: x right, y down, z depth);
  // distance: from the eye to it.
  void reset(double target_x, double target_y, double target_z, double distance_m);
  void rotate(double yaw_deg, double pitch_deg, double roll_deg = 0);
  // Pan by a fraction of the view height (1 = one view height).
  void pan(double right, double up);
  // factor < 1 comes closer; the distance stays within [1 %, 100x] of reset.
  void zoom(double factor);

  double yaw_deg() const { return yaw_deg_; }
  double pitch_deg() const { return pitch_deg_; }
  double roll_deg() const { return roll_deg_; }
  double distance_m() const { return distance_m_; }
  const double* target() const { return target_; }  // x, y, z
  // Changes whenever the view does (the 3D view re-renders only then).
  unsigned version() const { return version_; }

  Mat4 view_projection(double aspect) const;
  // Normalised device coordinates of a cloud point (for tests and picking).
  std::array<double, 3> project(double x, double y, double z, double aspect) const;

  static constexpr double kFovDeg = 50;

 private:
  double target_[3] = {0, 0, 1};
  double reset_distance_m_ = 1;
  double distance_m_ = 1;
  double yaw_deg_ = 0, pitch_deg_ = 0, roll_deg_ = 0;
  double pan_right_m_ = 0, pan_up_m_ = 0;
  unsigned version_ = 0;
};

}  // namespace nadir::ui
