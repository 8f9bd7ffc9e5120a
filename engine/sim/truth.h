// Ground truth of a simulated capture: where each cable really is in a
// camera's image (orientation, distance, inside or not), for checking the
// cable detector and the mission.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/world.h"

namespace nadir::sim {

struct CableTruth {
  int index = 0;               // in world.cables / the resolved scene's cables
  double orientation_deg = 0;  // in the image, frames.h convention, [0, 180)
  // Along the optical axis (camera z) at the cable point imaged nearest the
  // image centre.
  double distance_m = 0;
  bool elevated = true;              // false for a cable lying on the ground
  bool inside = false;               // some part projects inside the image
  double visible_length_px = 0;      // length of the part inside the image (occlusion ignored)
  Eigen::Vector2d nearest_px{0, 0};  // that point's pixel (col, row)
  double bearing_deg = 0;
};

std::vector<CableTruth> cable_truth(const World& world, const Pinhole& camera,
                                    const CameraPose& pose);

}  // namespace nadir::sim
