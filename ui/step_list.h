// The mission's checklist as the mission panel shows it: every step, with
// the ones done, the current one and (after an abort) where it stopped.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir::ui {

enum class StepStatus { Pending, Current, Done, Aborted };

struct StepItem {
  std::string label;  // "Capture", "Rotate", ...
  MissionState state;
  StepStatus status = StepStatus::Pending;
};

// Capture, Rotate, Recapture, Choose site, Lower, Track, Done.
std::vector<StepItem> step_list(const MissionModel& model);

// The state the mission was in when it was aborted (from the log), or
// nullopt when it was not aborted or the log does not say.
std::optional<MissionState> aborted_in(const MissionModel& model);

}  // namespace nadir::ui
