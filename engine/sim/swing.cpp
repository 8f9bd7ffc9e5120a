// The tether pendulum's phase and angle (see swing.h).
#include "engine/sim/swing.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace nadir::sim {

namespace {
constexpr double kGravityM_s2 = 9.81;
constexpr double kShortestM = 0.05;  // a stowed robot: no infinite rate
}  // namespace

Swing::Swing(std::uint32_t seed) {
  std::mt19937 rng(seed ^ 0x5A1A6u);
  std::uniform_real_distribution<double> turn(0, 2 * M_PI), ratio(0.2, 1.0);
  phase_rad_ = turn(rng);
  // From a flat ellipse (a swing mostly in one plane) to a circle (a conical
  // swing): touch-downs fall anywhere between 0.2 and 1 times the amplitude.
  minor_ratio_ = ratio(rng);
  azimuth_rad_ = turn(rng);
}

void Swing::step(double dt_s, double length_m) {
  const double rate_rad_s = std::sqrt(kGravityM_s2 / std::max(length_m, kShortestM));
  phase_rad_ = std::fmod(phase_rad_ + rate_rad_s * dt_s, 2 * M_PI);
}

Eigen::Vector2d Swing::angle_deg(double amplitude_deg) const {
  const double major = amplitude_deg * std::cos(phase_rad_);
  const double minor = amplitude_deg * minor_ratio_ * std::sin(phase_rad_);
  const double c = std::cos(azimuth_rad_), s = std::sin(azimuth_rad_);
  return {major * c - minor * s, major * s + minor * c};
}

}  // namespace nadir::sim
