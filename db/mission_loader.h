// From the archive's rows to a RecordedMission: every table of a mission
// merged in recording order (sequence numbers), each row decoded into its
// typed event, captures resolved from their blobs. Rows of archives written
// before typed events go through mission/legacy_events.h.
#pragma once

#include <cstdint>

#include "db/archive_reader.h"
#include "db/archived_mission.h"
#include "mission/recorded_mission.h"

namespace nadir {

// `mission` must be loaded with blobs for its captures and frames to
// resolve. Rows that cannot be read are named in RecordedMission::problems.
RecordedMission recorded_mission(const ArchivedMission& mission);

Expected<RecordedMission> load_recorded_mission(ArchiveReader& reader, std::int64_t mission_id);

}  // namespace nadir
