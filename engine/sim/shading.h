// The simulator's lighting model, shared by both renderers so they agree to
// the bit: sun direction, Lambert shading with ambient light, the sky colour,
// and where a shadow ray starts.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <opencv2/core.hpp>

#include "engine/sim/scene.h"

namespace nadir::sim {

// Unit vector towards the sun (world frame).
inline Eigen::Vector3d sun_direction(const LightingSpec& l) {
  const double az = l.sun_azimuth_deg * M_PI / 180.0, el = l.sun_elevation_deg * M_PI / 180.0;
  return Eigen::Vector3d(std::cos(el) * std::sin(az), std::cos(el) * std::cos(az), std::sin(el));
}

// Seen only when looking up.
inline cv::Vec3f sky_radiance() { return cv::Vec3f(0.6f, 0.7f, 0.9f); }

// Linear radiance of a surface of this albedo; lambert = max(0, n . sun),
// already 0 in shadow.
inline cv::Vec3f lit_radiance(const Eigen::Vector3f& albedo, double lambert,
                              const LightingSpec& l) {
  const float light = float((l.ambient + l.diffuse * lambert) * l.gain);
  return cv::Vec3f(albedo[0] * light, albedo[1] * light, albedo[2] * light);
}

// A shadow ray starts just off the surface (along the normal, and a little
// up) so it does not find the surface it leaves.
inline Eigen::Vector3d shadow_origin(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
  return p + n * 2e-3 + Eigen::Vector3d(0, 0, 1e-3);
}

}  // namespace nadir::sim
