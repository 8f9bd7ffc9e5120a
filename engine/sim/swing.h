// The hanging robot's swing on the tether: a seeded, deterministic pendulum
// below the UAV that puts the touch-down off the vertical (issue 10).
#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace nadir::sim {

// A spherical pendulum in its steady small-angle motion: an ellipse traced at
// the natural rate sqrt(g / length), the length that of the line to the
// robot's centre of mass. Its amplitude is given rather than integrated from
// the forcing: the UAV's sway and the air keep a hanging load swinging about
// as much as they tilt the vehicle, and only the angle at touch-down matters.
class Swing {
 public:
  Swing() = default;
  // Seeds the ellipse's phase, shape (minor/major axis) and heading.
  explicit Swing(std::uint32_t seed);

  // Advances the phase by dt_s at the natural rate of a pendulum that long
  // (the winch changes the length slowly: a step's rate is its length's).
  void step(double dt_s, double length_m);

  // The line's angle off the vertical now, as (east, north) components in
  // degrees, for a swing of amplitude_deg: its magnitude is at most that.
  Eigen::Vector2d angle_deg(double amplitude_deg) const;

 private:
  double phase_rad_ = 0;
  double minor_ratio_ = 1;  // minor / major axis of the ellipse
  double azimuth_rad_ = 0;  // major axis, from east towards north
};

}  // namespace nadir::sim
