// apply(): the one interpretation of a mission's events. The live mission
// applies each event as it records it; replay applies the archived events up
// to the cursor. Whatever the console shows comes out of this function.
#pragma once

#include "mission/mission_events.h"
#include "mission/mission_model.h"

namespace nadir {

void apply(MissionModel& model, const MissionEvent& event);

// "Capturing stereo pair 2 and analysing it": what the model says while a
// capture is being taken.
std::string capture_busy_text(int capture_index);

}  // namespace nadir
