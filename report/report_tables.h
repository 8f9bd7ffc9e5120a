// The report's CSV tables, one row per recorded event, track sample or
// telemetry sample (header row first, RFC 4180 quoting).
#pragma once

#include <string>

#include "mission/recorded_mission.h"

namespace nadir {

std::string events_csv(const RecordedMission& mission);
std::string track_samples_csv(const RecordedMission& mission);
std::string telemetry_csv(const RecordedMission& mission);

}  // namespace nadir
