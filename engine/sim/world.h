// World: the simulated objects built from a scene (terrain, cables, robot,
// UAV) that the renderer draws and the mission's simulated devices drive.
#pragma once

#include <memory>
#include <vector>

#include "engine/common/expected.h"
#include "engine/sim/cable.h"
#include "engine/sim/robot.h"
#include "engine/sim/scene.h"
#include "engine/sim/terrain.h"
#include "engine/sim/uav.h"

namespace nadir::sim {

struct World {
  SceneSpec spec;  // resolved: random cables already drawn
  std::shared_ptr<const Terrain> terrain;
  std::vector<Cable> cables;
  Robot robot;
  Uav uav;

  // Resolves the spec's random cables, generates the terrain and places the
  // robot. Fails with a message on an invalid spec (unknown tag family...).
  static Expected<World> build(const SceneSpec& spec);

  // Advances the UAV and keeps a hanging robot on the tether below it; a
  // hanging robot lowered to the ground touches down there (state kOnGround).
  void step(double dt_s);
};

}  // namespace nadir::sim
