// What the operator is told in each step: what to do now, what blocks the
// next step, what comes next, and the one primary action (Enter). The console
// and the headless runner show the same words.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir {

struct StepGuidance {
  std::string title;        // "2. Rotate"
  std::string instruction;  // what to do now, in plain words
  std::vector<std::string> blocking;
  std::string next;           // what comes after this step
  std::string primary_label;  // "" when there is no primary action now
  bool primary_enabled = false;
};

// Live: what the operator is asked to do. Replay: the same step described as
// what was happening, with no prompt and no primary action (read-only).
enum class GuidanceMode { Live, Replay };

StepGuidance step_guidance(const MissionModel& model, GuidanceMode mode = GuidanceMode::Live);

}  // namespace nadir
