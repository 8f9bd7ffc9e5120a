// Step statuses from the mission state; an abort's step comes from the log.
#include "ui/step_list.h"

namespace nadir::ui {

std::optional<MissionState> aborted_in(const MissionModel& model) {
  if (model.state != MissionState::Aborted) return std::nullopt;
  for (auto it = model.log.rbegin(); it != model.log.rend(); ++it)
    if (const auto* s = std::get_if<ev::StateChanged>(&it->what);
        s && s->to == MissionState::Aborted)
      return s->from;
  return std::nullopt;
}

std::vector<StepItem> step_list(const MissionModel& model) {
  std::vector<StepItem> steps = {
      {"Capture", MissionState::Capture1},   {"Rotate", MissionState::Rotate},
      {"Recapture", MissionState::Capture2}, {"Choose site", MissionState::ChooseSite},
      {"Lower", MissionState::Lower},        {"Track", MissionState::Track},
      {"Done", MissionState::Done},
  };
  MissionState at = model.state;
  const bool aborted = model.state == MissionState::Aborted;
  if (aborted) at = aborted_in(model).value_or(MissionState::Idle);
  const int current = mission_step_number(at);  // Idle = 0: nothing done yet
  for (StepItem& s : steps) {
    const int n = mission_step_number(s.state);
    if (n < current)
      s.status = StepStatus::Done;
    else if (n == current)
      s.status = aborted ? StepStatus::Aborted : StepStatus::Current;
    // Done is a state, not work: once there it counts as done.
    if (s.state == MissionState::Done && model.state == MissionState::Done)
      s.status = StepStatus::Done;
  }
  return steps;
}

}  // namespace nadir::ui
