// The mission record of a simulated run.
#include "mission/sim/sim_mission_info.h"

#include <nlohmann/json.hpp>

#include "engine/analysis/analysis_json.h"

namespace nadir {

MissionInfo sim_mission_info(const std::string& prefix, const std::string& scene,
                             std::uint64_t seed, const MissionConfig& config,
                             const SimDevices& sim) {
  MissionInfo info;
  info.name = prefix + " " + scene + " seed " + std::to_string(seed);
  info.operator_name = config.operator_name;
  info.scene = scene;
  info.seed = seed;
  info.config_json = nlohmann::json{{"analysis", analysis_params_to_json(config.analysis)},
                                    {"rotation_deg", config.rotation_deg},
                                    {"scene", nlohmann::json::parse(sim.scene_json())}}
                         .dump();
  return info;
}

}  // namespace nadir
