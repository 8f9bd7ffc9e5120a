// The supervisor's report of one recorded mission: an HTML page (summary,
// timeline, captures with overlays, site, cables, track map, alarms,
// overrides) with its PNG files, and CSV tables of events and track samples.
#pragma once

#include <string>
#include <vector>

#include "db/replay_timeline.h"
#include "engine/common/expected.h"

namespace nadir {

// Writes into `dir` (created if missing) index.html, capture<N>_left.png,
// capture<N>_overlay.png, track_map.png, events.csv and track_samples.csv;
// each file atomically (temporary file, then rename). Returns the paths
// written. Checks that `dir` is writable before writing anything: "out:
// cannot write the report there (Permission denied)".
Expected<std::vector<std::string>> export_report(const ReplayTimeline& timeline,
                                                 const std::string& dir);

// The CSV tables (header row, then one row per record, RFC 4180 quoting).
std::string events_csv(const ArchivedMission& mission);
std::string track_samples_csv(const ArchivedMission& mission);

}  // namespace nadir
