// UAV dynamics: rate- and acceleration-limited yaw, sway and vibration as
// seeded sums of sinusoids, horizontal repositioning and the winch.
#include "engine/sim/uav.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace nadir::sim {

Uav::Uav(const UavSpec& spec, std::uint32_t seed) : spec_(spec) {
  xy_ = target_xy_ = spec.position_m;
  yaw_deg_ = yaw_target_deg_ = wrap360(spec.yaw_deg);
  tether_m_ = tether_target_m_ = spec.tether_m;
  std::mt19937 rng(seed ^ 0x5EEDA11u);
  std::uniform_real_distribution<double> phase(0, 2 * M_PI), jitter(0.8, 1.25);
  for (double& p : phase_) p = phase(rng);
  for (double& f : freq_jitter_) f = jitter(rng);
}

double Uav::wrap360(double deg) {
  double d = std::fmod(deg, 360.0);
  if (d < 0) d += 360.0;
  return d >= 360.0 ? d - 360.0 : d;
}

double Uav::wrap180(double deg) {
  double d = wrap360(deg);
  return d > 180.0 ? d - 360.0 : d;
}

void Uav::set_yaw(double yaw_deg) {
  yaw_deg_ = yaw_target_deg_ = wrap360(yaw_deg);
  yaw_rate_deg_s_ = 0;
}

void Uav::step(double dt_s) {
  // Fixed small sub-steps keep the result independent of the caller's dt
  // granularity (to within one sub-step).
  const double h = 0.005;
  while (dt_s > 1e-12) {
    const double s = std::min(h, dt_s);
    substep(s);
    dt_s -= s;
  }
}

void Uav::substep(double dt) {
  time_s_ += dt;
  // Yaw: bang-bang with a braking curve, so it arrives without overshoot.
  const double err = wrap180(yaw_target_deg_ - yaw_deg_);
  const double a = spec_.yaw_accel_deg_s2;
  double want =
      std::copysign(std::min(spec_.max_yaw_rate_deg_s, std::sqrt(2 * a * std::abs(err))), err);
  if (std::abs(err) < 1e-6) want = 0;
  yaw_rate_deg_s_ += std::clamp(want - yaw_rate_deg_s_, -a * dt, a * dt);
  double move = yaw_rate_deg_s_ * dt;
  if (std::abs(move) >= std::abs(err) && std::abs(yaw_rate_deg_s_) <= a * 0.05 + 1e-9) {
    yaw_deg_ = yaw_target_deg_;  // arrived
    yaw_rate_deg_s_ = 0;
  } else {
    yaw_deg_ = wrap360(yaw_deg_ + move);
  }
  // Position: straight to the target at the speed limit.
  const Eigen::Vector2d dxy = target_xy_ - xy_;
  const double reach = spec_.max_speed_m_s * dt;
  xy_ = dxy.norm() <= reach ? target_xy_ : Eigen::Vector2d(xy_ + dxy.normalized() * reach);
  // Winch.
  const double dl = tether_target_m_ - tether_m_, wl = spec_.winch_speed_m_s * dt;
  tether_m_ = std::abs(dl) <= wl ? tether_target_m_ : tether_m_ + std::copysign(wl, dl);
}

UavPose Uav::pose_at_offset(double dt_s) const {
  const double t = time_s_ + dt_s;
  UavPose p;
  p.position_m = Eigen::Vector3d(xy_.x(), xy_.y(), spec_.altitude_m);
  p.yaw_deg = yaw_deg_;
  if (spec_.sway_enabled && spec_.sway_period_s > 0) {
    const double w = 2 * M_PI / spec_.sway_period_s, A = spec_.sway_amplitude_deg;
    p.roll_deg += A * (0.7 * std::sin(w * freq_jitter_[0] * t + phase_[0]) +
                       0.3 * std::sin(2.3 * w * freq_jitter_[1] * t + phase_[1]));
    p.pitch_deg += A * (0.7 * std::sin(w * freq_jitter_[2] * t + phase_[2]) +
                        0.3 * std::sin(2.3 * w * freq_jitter_[3] * t + phase_[3]));
  }
  if (spec_.vibration_enabled) {
    const double w = 2 * M_PI * spec_.vibration_frequency_hz, A = spec_.vibration_amplitude_deg;
    p.roll_deg +=
        A * (0.8 * std::sin(w * t + phase_[4]) + 0.4 * std::sin(1.37 * w * t + phase_[5]));
    p.pitch_deg +=
        A * (0.8 * std::sin(1.09 * w * t + phase_[6]) + 0.4 * std::sin(1.61 * w * t + phase_[7]));
  }
  return p;
}

}  // namespace nadir::sim
