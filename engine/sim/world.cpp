// Building a World from a scene and stepping it.
#include "engine/sim/world.h"

namespace nadir::sim {

Expected<World> World::build(const SceneSpec& input) {
  World w;
  w.spec = resolve_scene(input);
  const TerrainSpec& ts = w.spec.terrain;
  if (!(ts.cell_m > 0) || !(ts.texel_m > 0) || !(ts.size_m.minCoeff() > 0) ||
      ts.size_m.maxCoeff() / ts.cell_m > 4000 || ts.size_m.maxCoeff() / ts.texel_m > 8000)
    return Error{"scene '" + w.spec.name + "': terrain size_m/cell_m/texel_m out of range"};
  Expected<Robot> robot = Robot::create(w.spec.robot);
  if (!robot) return Error{"scene '" + w.spec.name + "': " + robot.error().message};
  w.robot = std::move(*robot);
  w.terrain = std::make_shared<const Terrain>(Terrain::generate(ts, w.spec.seed));
  for (const CableSpec& c : w.spec.cables) w.cables.push_back(Cable::build(c, *w.terrain));
  w.uav = Uav(w.spec.uav, w.spec.seed);
  w.swing = Swing(w.spec.seed);
  const RobotPlacementSpec& rp = w.spec.robot_placement;
  switch (rp.state) {
    case RobotState::kStowed:
      w.robot.stow();
      break;
    case RobotState::kHanging:
      w.hang_robot(w.uav.tether_m());
      break;
    case RobotState::kOnGround:
      w.robot.place(w.terrain, rp.position_m.x(), rp.position_m.y(), rp.heading_deg);
      break;
  }
  return w;
}

Eigen::Vector2d World::swing_deg() const {
  const UavSpec& u = uav.spec();
  return u.swing_enabled ? swing.angle_deg(u.swing_amplitude_deg) : Eigen::Vector2d::Zero();
}

void World::hang_robot(double tether_m) {
  UavPose level = uav.pose();
  level.roll_deg = level.pitch_deg = 0;
  robot.hang(level, tether_m, swing_deg());
}

void World::step(double dt_s) {
  uav.step(dt_s);
  // The pendulum's length: the line and half the robot (its centre of mass).
  swing.step(dt_s, uav.tether_m() + 0.5 * robot.spec().size_m.z());
  if (robot.state() == RobotState::kHanging) {
    hang_robot(uav.tether_m());
    // Paid out far enough: it touches down and sits on the terrain under it,
    // tilting with it, instead of passing through the ground.
    if (terrain) {
      const Eigen::Vector3d base = robot.pose().base_center_m;
      Robot landed = robot;
      landed.place(terrain, base.x(), base.y(), robot.pose().heading_deg);
      if (landed.pose().base_center_m.z() >= base.z()) robot = std::move(landed);
    }
  }
}

}  // namespace nadir::sim
