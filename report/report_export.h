// The supervisor's report of one recorded mission: an HTML page (summary,
// timeline, captures with overlays, site, cables, track map, alarms,
// overrides) with its PNG files, and CSV tables of events, track samples and
// telemetry. Everything comes from the model the replay rebuilds.
#pragma once

#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "replay/replay_timeline.h"

namespace nadir {

// Writes into `dir` (created if missing) index.html, capture<N>_left.png,
// capture<N>_overlay.png, track_map.png, events.csv, track_samples.csv and
// telemetry.csv; each file atomically (temporary file, then rename).
// Returns the absolute paths written. Checks that `dir` is writable before
// writing anything: "out: cannot write the report there (Permission denied)".
Expected<std::vector<std::string>> export_report(const ReplayTimeline& timeline,
                                                 const std::string& dir);

}  // namespace nadir
