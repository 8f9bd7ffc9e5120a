// For a fixed sun direction: per terrain cell, the height above
// which a ray towards the sun, starting anywhere in the block, meets no
// terrain. A cell at horizontal distance >= s along the sun can only stop a
// ray that starts below its top minus s * tan(elevation), so the bound is
// the highest of those over the cells the ray can cross. Shadow
// rays above it need no march. Built once per terrain and sun, and cached.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/sim/terrain.h"

namespace nadir::sim {

struct SunSweep {
  int blocks_x = 0, blocks_y = 0;  // one block per cell
  std::vector<float> clear;        // blocks_y * blocks_x

  // The bound for a ray starting in cell (j, i) of the grid at a height at
  // or above the terrain's lowest point.
  float clear_at_cell(int j, int i) const {
    return clear[size_t(i) * size_t(blocks_x) + size_t(j)];
  }
};

// Null when there is no grid or the sun is not above the horizon. sun: unit
// vector towards the sun.
std::shared_ptr<const SunSweep> sun_sweep(const std::shared_ptr<const Terrain>& terrain,
                                          const Eigen::Vector3d& sun);

}  // namespace nadir::sim
