// MissionListView: the supervisor's first screen — the archive's missions
// (date, operator, scene, duration, outcome, warnings) with a filter; a
// double click, Enter or "Open" picks one to replay.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "db/archived_mission.h"

namespace nadir::ui {

// Does `filter` (case-insensitive words, all must match) match the mission's
// name, operator, scene, outcome or start date? An empty filter matches all.
bool mission_matches(const MissionSummary& m, const std::string& filter);

class MissionListView {
 public:
  // Draws over the whole window. `status` is shown above the list (loading,
  // errors); `enter_pressed`: Enter was pressed this frame (from the key
  // callback: ImGui 1.86 loses a tap within one frame). Returns the mission
  // to open, once, when the supervisor picks it.
  std::optional<std::int64_t> draw(const std::string& archive_path,
                                   const std::vector<MissionSummary>& missions,
                                   const std::string& status, bool enter_pressed);

 private:
  std::string filter_;
  std::int64_t selected_ = -1;
};

}  // namespace nadir::ui
