// What the archive records about a simulated mission: its name, operator,
// scene, seed, and the configuration and scene it ran with (so a replay or a
// rerun knows exactly what was simulated).
#pragma once

#include <cstdint>
#include <string>

#include "mission/mission_config.h"
#include "mission/mission_records.h"
#include "mission/sim/sim_devices.h"

namespace nadir {

// name: "<prefix> <scene> seed <seed>", e.g. "console mission_default seed 1".
MissionInfo sim_mission_info(const std::string& prefix, const std::string& scene,
                             std::uint64_t seed, const MissionConfig& config,
                             const SimDevices& sim);

}  // namespace nadir
