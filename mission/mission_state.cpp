// Looking up the transition table; state names as stored in the archive.
#include "mission/mission_state.h"

namespace nadir {

std::optional<MissionState> next_state(MissionState from, Trigger trigger) {
  if (trigger == Trigger::Abort)
    return is_terminal(from) ? std::nullopt : std::optional(MissionState::Aborted);
  for (const Transition& t : kTransitions)
    if (t.from == from && t.trigger == trigger) return t.to;
  return std::nullopt;
}

bool is_terminal(MissionState state) {
  return state == MissionState::Done || state == MissionState::Aborted;
}

const char* mission_state_name(MissionState state) {
  switch (state) {
    case MissionState::Idle:
      return "Idle";
    case MissionState::Capture1:
      return "Capture1";
    case MissionState::Rotate:
      return "Rotate";
    case MissionState::Capture2:
      return "Capture2";
    case MissionState::Rotate3:
      return "Rotate3";
    case MissionState::Capture3:
      return "Capture3";
    case MissionState::ChooseSite:
      return "ChooseSite";
    case MissionState::Reposition:
      return "Reposition";
    case MissionState::Lower:
      return "Lower";
    case MissionState::Track:
      return "Track";
    case MissionState::Done:
      return "Done";
    case MissionState::Aborted:
      return "Aborted";
  }
  return "Idle";
}

std::optional<MissionState> mission_state_from_name(std::string_view name) {
  for (int s = 0; s <= int(MissionState::Aborted); ++s)
    if (name == mission_state_name(MissionState(s))) return MissionState(s);
  return std::nullopt;
}

int mission_step_number(MissionState state) {
  switch (state) {
    case MissionState::Idle:
      return 0;
    case MissionState::Capture1:
    case MissionState::Reposition:
      return 1;
    case MissionState::Rotate:
      return 2;
    case MissionState::Capture2:
    case MissionState::Rotate3:
    case MissionState::Capture3:
      return 3;
    case MissionState::ChooseSite:
      return 4;
    case MissionState::Lower:
      return 5;
    case MissionState::Track:
      return 6;
    case MissionState::Done:
      return 7;
    case MissionState::Aborted:
      return 8;
  }
  return 0;
}

}  // namespace nadir
