// SceneSpec: a simulated scene (terrain features, cables, robot, UAV hover,
// cameras, lighting, seed) as described by assets/scenes/*.json.
#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "engine/sim/cable.h"
#include "engine/sim/robot.h"
#include "engine/sim/terrain.h"
#include "engine/sim/uav.h"

namespace nadir::sim {

// Cables drawn from the seed (the default mission scene): the first passes
// through a disc (e.g. the flat ground beside the pallet), the others through
// a wider disc around the view centre.
struct RandomCablesSpec {
  int count_min = 1, count_max = 2;
  Eigen::Vector2d cross_center_m{0, 0};
  double cross_radius_m = 0.3;
  double spread_radius_m = 0.8;
  double height_min_m = 0.6, height_max_m = 1.2;
  double sag_min_m = 0.01, sag_max_m = 0.06;
  double ground_probability = 0.0;  // chance an extra cable lies on the ground
};

struct StereoRigSpec {
  int width_px = 640, height_px = 480;
  double hfov_deg = 50;
  double baseline_m = 0.24;
};

struct NadirCameraSpec {
  int width_px = 1280, height_px = 720;
  double hfov_deg = 60;
  double exposure_ms = 5;  // motion-blur window under vibration
  int blur_samples = 5;    // sub-frame poses averaged when vibrating
};

struct LightingSpec {
  double sun_azimuth_deg = 135;  // compass bearing towards the sun
  double sun_elevation_deg = 55;
  double ambient = 0.35;
  double diffuse = 0.65;
  double gain = 1.3;  // exposure: scene radiance -> DN / 255
  bool shadows = true;
  double noise_sigma_dn = 2.0;  // sensor noise, 8-bit digital numbers
};

struct RobotPlacementSpec {
  RobotState state = RobotState::kStowed;
  Eigen::Vector2d position_m{0, 0};  // on the ground
  double heading_deg = 0;
};

struct SceneSpec {
  std::string name = "unnamed";
  std::uint32_t seed = 1;
  TerrainSpec terrain;
  std::vector<CableSpec> cables;
  std::optional<RandomCablesSpec> random_cables;
  RobotSpec robot;
  RobotPlacementSpec robot_placement;
  UavSpec uav;
  StereoRigSpec stereo;
  NadirCameraSpec nadir;
  LightingSpec lighting;
};

// Parses a scene from JSON text; `where` names the source in the messages
// ("scenes/x.json: cables[1].height_m: expected a number"). Every key is
// optional (defaults above); unknown keys are errors, to catch typos.
Expected<SceneSpec> parse_scene(const std::string& json_text, const std::string& where);
// A bare name ("pallet_site") resolves to <asset dir>/scenes/NAME.json;
// anything with a '/' or ending in .json is a path.
Expected<SceneSpec> load_scene(const std::string& name_or_path);

nlohmann::json scene_to_json(const SceneSpec& spec);

// The spec with random cables drawn from its seed and appended to `cables`
// (random_cables cleared): what the world is built from, and what a capture's
// truth echoes.
SceneSpec resolve_scene(const SceneSpec& spec);

}  // namespace nadir::sim
