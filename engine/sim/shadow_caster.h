// Shadow rays towards the sun, exact (the reference's tests), with what a
// fixed sun direction lets us skip: the sun sweep map (sun_sweep.h) ends a
// ray's march over the terrain where it clears all it can still meet; and the cable segments and
// the robot binned by where their shadows fall on a plane across the sun's rays, so a ray tests
// only the few that can shade it.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "engine/sim/ray_cast.h"
#include "engine/sim/sun_sweep.h"
#include "engine/sim/terrain.h"
#include "engine/sim/world.h"

namespace nadir::sim {

class ShadowCaster {
 public:
  // sun: unit vector towards the sun. Keeps a reference to world.
  ShadowCaster(const World& world, const Eigen::Vector3d& sun);

  // The answer of ray_cast_in_shadow(world, origin, sun, self).
  bool in_shadow(const Eigen::Vector3d& origin, HitKind self) const;

 private:
  struct SegmentRef {
    int cable, segment;
  };
  void build_shadow_bins();
  bool terrain_blocks(const Eigen::Vector3d& o) const;
  bool march_cells(const Eigen::Vector3d& o, int j, int i) const;
  bool cables_block(const Eigen::Vector3d& o, double u, double v) const;

  const World& world_;
  Eigen::Vector3d sun_;
  // Terrain: the sun sweep map (null: march rays in full).
  Terrain::Grid grid_;
  double inv_cell_ = 0;
  std::shared_ptr<const SunSweep> sweep_;
  // Light plane: u = o . e1, v = o . e2; bins of segments whose shadow
  // (their capsule projected along the sun) touches the bin.
  Eigen::Vector3d e1_ = Eigen::Vector3d::UnitX(), e2_ = Eigen::Vector3d::UnitY();
  double u0_ = 0, v0_ = 0, bin_m_ = 1, inv_bin_ = 1;
  int bins_u_ = 0, bins_v_ = 0;
  std::vector<int> bin_start_;  // bins_u_ * bins_v_ + 1 offsets into entries_
  std::vector<SegmentRef> entries_;
  bool robot_casts_ = false;
  double robot_u_lo_ = 0, robot_u_hi_ = 0, robot_v_lo_ = 0, robot_v_hi_ = 0;
};

}  // namespace nadir::sim
