// The hazard next to the tracked robot, in one short sentence an operator
// reads at a glance ("Robot entering unacceptable terrain ahead", "Drop-off
// to the left of the robot"): the one ahead when the robot is moving, else
// the worst one, named by its direction from the robot.
#pragma once

#include <optional>
#include <string>

#include "mission/mission_model.h"

namespace nadir {

// "" when every move from the cell is safe. heading_deg: the robot's
// direction of travel (compass bearing), when known; the directions are
// then "ahead", "to the left", ...; otherwise compass points.
std::string robot_hazard_text(const CaptureOutcome& capture, int row, int col,
                              std::optional<double> heading_deg);

}  // namespace nadir
