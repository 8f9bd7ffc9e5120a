// The reference renderer: one ray per pixel against every object (terrain
// march, cable capsules, robot box) and one shadow ray per lit pixel. Slow
// but simple; the fast renderer is checked against it.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/world.h"

namespace nadir::sim {

enum class HitKind { kNone, kTerrain, kCable, kRobot };

struct RayHit {
  HitKind kind = HitKind::kNone;
  int index = -1;  // cable index for kCable
  double t = 0;    // distance along the (unit) ray
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3f albedo = Eigen::Vector3f::Zero();
};

// Nearest hit among terrain, cables and robot along origin + t * dir (dir unit).
RayHit cast_ray(const World& world, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                double t_max = 1e4);

// Whether the sun is hidden from a shadow ray's origin (see shadow_origin);
// a cable does not test the terrain (its own shadow ray would graze it).
bool ray_cast_in_shadow(const World& world, const Eigen::Vector3d& origin,
                        const Eigen::Vector3d& sun, HitKind self);

// Linear radiance (RGB, float) of image rows [row0, row1) into `out`
// (CV_32FC3, the whole image's size), one ray per pixel.
void ray_cast_radiance_rows(const World& world, const Pinhole& camera, const CameraPose& pose,
                            int row0, int row1, cv::Mat& out);

}  // namespace nadir::sim
