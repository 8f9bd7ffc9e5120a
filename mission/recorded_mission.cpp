// The model at the end of a recorded mission (resume, summaries).
#include "mission/recorded_mission.h"

#include "mission/mission_reducer.h"

namespace nadir {

MissionModel final_model(const RecordedMission& mission) {
  MissionModel m;
  for (const MissionEvent& e : mission.events) apply(m, e);
  return m;
}

}  // namespace nadir
