// What stands against finishing the mission now: the robot's marker not in
// view, warnings still active or unacknowledged. Finishing despite them is
// an explicit operator decision, recorded with these facts.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir {

// Empty: the mission may finish with a plain confirmation.
std::vector<std::string> finish_concerns(const MissionModel& model);

}  // namespace nadir
