// The checks a chosen site must pass before the robot is lowered there.
// Everything that makes the site unsafe for the robot (its footprint, the
// ground under it, a cable too near) blocks: only an override with a
// reason lowers there.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir {

// Why accepting the chosen site is refused right now (empty: it may be accepted).
std::vector<std::string> site_blockers(const MissionModel& model);

}  // namespace nadir
