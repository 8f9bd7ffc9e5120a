// RecordedMission: a mission as read back from an archive, as typed events
// in recording order. Replay, the report and resume apply them with the same
// reducer the live mission used (mission_reducer.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/mission_events.h"
#include "mission/mission_model.h"
#include "mission/mission_records.h"

namespace nadir {

struct RecordedMission {
  std::int64_t id = 0;
  MissionInfo info;
  // "completed", "aborted", "interrupted", or "in progress" while not ended.
  std::string outcome;
  std::string ended_utc;
  std::vector<MissionEvent> events;  // the first is MissionOpened
  // Records that could not be read or disagree with their re-analysis, each
  // naming the record ("capture 2 at 3.2 s: ..."). The rest still replays.
  std::vector<std::string> problems;
};

// The model after all of the mission's events.
MissionModel final_model(const RecordedMission& mission);

}  // namespace nadir
