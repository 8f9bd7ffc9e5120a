// World: the simulated objects built from a scene (terrain, cables, robot,
// UAV) that the renderer draws and the mission's simulated devices drive.
#pragma once

#include <memory>
#include <vector>

#include "engine/common/expected.h"
#include "engine/sim/cable.h"
#include "engine/sim/robot.h"
#include "engine/sim/scene.h"
#include "engine/sim/swing.h"
#include "engine/sim/terrain.h"
#include "engine/sim/uav.h"

namespace nadir::sim {

struct World {
  SceneSpec spec;  // resolved: random cables already drawn
  std::shared_ptr<const Terrain> terrain;
  std::vector<Cable> cables;
  Robot robot;
  Uav uav;
  Swing swing;  // the hanging robot's pendulum (uav.spec().swing_*)

  // Resolves the spec's random cables, generates the terrain and places the
  // robot. Fails with a message on an invalid spec (unknown tag family...).
  static Expected<World> build(const SceneSpec& spec);

  // Advances the UAV and the swing and keeps a hanging robot on the tether
  // below it; a hanging robot lowered to the ground touches down where it
  // swung to (state kOnGround).
  void step(double dt_s);

  // Hangs the robot on tether_m of line below the UAV, swung as it is now
  // (the UAV's own roll and pitch do not tilt the line: it hangs from a
  // gimbal-free winch, and gravity sets it).
  void hang_robot(double tether_m);
  // The line's angle off the vertical now (east, north; deg): zero with the
  // swing switched off.
  Eigen::Vector2d swing_deg() const;
};

}  // namespace nadir::sim
