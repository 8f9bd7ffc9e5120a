// The report's HTML page, section by section, from the replayed model.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"
#include "replay/replay_timeline.h"

namespace nadir {

// `images`: the PNG files written beside the page (linked where present).
std::string report_index_html(const ReplayTimeline& timeline, const MissionModel& end_state,
                              const std::vector<std::string>& images);

// printf into a std::string (the report's formatting helper).
std::string report_fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));

}  // namespace nadir
