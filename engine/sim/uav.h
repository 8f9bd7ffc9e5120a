// The simulated UAV: hover position and altitude, yaw that follows commands
// at a limited rate and acceleration, roll/pitch sway and vibration, and the
// tether winch.
#pragma once

#include <cstdint>

#include "engine/sim/frames.h"

namespace nadir::sim {

struct UavSpec {
  Eigen::Vector2d position_m{0, 0};
  double altitude_m = 2.5;  // above the ground datum (Z = 0)
  double yaw_deg = 0;
  double max_yaw_rate_deg_s = 20;
  double yaw_accel_deg_s2 = 40;
  double max_speed_m_s = 0.5;  // horizontal repositioning (centering)
  bool sway_enabled = true;    // slow roll/pitch wander of a hovering vehicle
  double sway_amplitude_deg = 1.0;
  double sway_period_s = 4.0;
  bool vibration_enabled = false;  // airframe vibration (blurs the nadir camera)
  double vibration_amplitude_deg = 0.3;
  double vibration_frequency_hz = 35;
  double tether_m = 0.0;  // paid-out tether below the UAV
  double winch_speed_m_s = 0.25;
  // The hanging robot swings on the tether (engine/sim/swing.h), so it
  // touches down off the point under the winch. 1 deg, the vehicle's own
  // sway: a hovering multirotor tilting by it accelerates the line's top by
  // g tan(1 deg), and the load swings by about as much; at the 2.5 m hover
  // that is at most (2.3 m of line and robot) x sin(1 deg) = 4 cm, the
  // scatter the site choice allows for (SiteParams::sway_deg).
  bool swing_enabled = true;
  double swing_amplitude_deg = 1.0;
};

class Uav {
 public:
  Uav() = default;
  Uav(const UavSpec& spec, std::uint32_t seed);

  void command_yaw(double target_deg) { yaw_target_deg_ = wrap360(target_deg); }
  void command_position(double x_m, double y_m) { target_xy_ = Eigen::Vector2d(x_m, y_m); }
  void command_tether(double length_m) { tether_target_m_ = length_m < 0 ? 0 : length_m; }
  // Jumps to a yaw with no transient (scene setup, --yaw-deg).
  void set_yaw(double yaw_deg);

  void step(double dt_s);

  // Pose now, and pose at an offset from now with the yaw and position
  // frozen (sway and vibration are functions of time): sub-frame poses for
  // motion blur.
  UavPose pose() const { return pose_at_offset(0); }
  UavPose pose_at_offset(double dt_s) const;

  double time_s() const { return time_s_; }
  double yaw_deg() const { return yaw_deg_; }
  double yaw_target_deg() const { return yaw_target_deg_; }
  double yaw_rate_deg_s() const { return yaw_rate_deg_s_; }
  double tether_m() const { return tether_m_; }
  double tether_target_m() const { return tether_target_m_; }
  const UavSpec& spec() const { return spec_; }
  UavSpec& mutable_spec() { return spec_; }  // e.g. switch sway/vibration

  static double wrap360(double deg);
  static double wrap180(double deg);  // (-180, 180]

 private:
  void substep(double dt_s);

  UavSpec spec_;
  double time_s_ = 0;
  Eigen::Vector2d xy_{0, 0}, target_xy_{0, 0};
  double yaw_deg_ = 0, yaw_target_deg_ = 0, yaw_rate_deg_s_ = 0;
  double tether_m_ = 0, tether_target_m_ = 0;
  double phase_[8] = {};  // seeded phases of the sway / vibration sinusoids
  double freq_jitter_[4] = {};
};

}  // namespace nadir::sim
