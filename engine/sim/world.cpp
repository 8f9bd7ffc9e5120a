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
  const RobotPlacementSpec& rp = w.spec.robot_placement;
  switch (rp.state) {
    case RobotState::kStowed:
      w.robot.stow();
      break;
    case RobotState::kHanging:
      w.robot.hang(w.uav.pose(), w.uav.tether_m());
      break;
    case RobotState::kOnGround:
      w.robot.place(w.terrain, rp.position_m.x(), rp.position_m.y(), rp.heading_deg);
      break;
  }
  return w;
}

void World::step(double dt_s) {
  uav.step(dt_s);
  if (robot.state() == RobotState::kHanging) {
    UavPose level = uav.pose();
    level.roll_deg = level.pitch_deg = 0;  // the tether hangs plumb
    robot.hang(level, uav.tether_m());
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
