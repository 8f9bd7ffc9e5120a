// The states of a mission and the table of transitions between them.
#pragma once

#include <optional>
#include <string_view>

namespace nadir {

enum class MissionState {
  Idle,
  Capture1,
  Rotate,
  Capture2,
  // Only when the plan of the first two views leaves some cable orientation
  // unseen (coverage_plan.h): turn to a yaw that sees it, capture once more.
  Rotate3,
  Capture3,
  ChooseSite,
  // The operator asked for a re-survey: the UAV flies over the place to look
  // at again, then the survey starts over (Capture1).
  Reposition,
  Lower,
  Track,
  Done,
  Aborted
};

// What moves the mission from one state to the next.
enum class Trigger {
  Start,            // operator: begin the mission
  CaptureAnalysed,  // a capture was taken and analysed
  YawReached,       // the vehicle reports the commanded yaw (within tolerance)
  // the second capture is analysed, but the measured yaws leave cable
  // orientations inside both views' blind cones (coverage_plan.h)
  OrientationsUncovered,
  SiteAccepted,       // operator accepted a site that passed every check
  SiteOverridden,     // operator overrode a failed check, with a reason
  ResurveyRequested,  // operator: survey again from over another place
  PositionReached,    // the vehicle hovers over the re-survey point
  TouchDown,          // the robot is on the ground
  Finish,             // operator ends the tracking
  Abort,              // operator aborts (from any state but Done/Aborted)
};

struct Transition {
  MissionState from;
  Trigger trigger;
  MissionState to;
};

// The whole mission on one page. Guards live beside the operator commands
// that fire SiteAccepted / SiteOverridden (Mission::accept_site, override_site).
inline constexpr Transition kTransitions[] = {
    {MissionState::Idle, Trigger::Start, MissionState::Capture1},
    {MissionState::Capture1, Trigger::CaptureAnalysed, MissionState::Rotate},
    {MissionState::Rotate, Trigger::YawReached, MissionState::Capture2},
    {MissionState::Capture2, Trigger::CaptureAnalysed, MissionState::ChooseSite},
    {MissionState::Capture2, Trigger::OrientationsUncovered, MissionState::Rotate3},
    {MissionState::Rotate3, Trigger::YawReached, MissionState::Capture3},
    {MissionState::Capture3, Trigger::CaptureAnalysed, MissionState::ChooseSite},
    {MissionState::ChooseSite, Trigger::SiteAccepted, MissionState::Lower},
    {MissionState::ChooseSite, Trigger::SiteOverridden, MissionState::Lower},
    {MissionState::ChooseSite, Trigger::ResurveyRequested, MissionState::Reposition},
    {MissionState::Reposition, Trigger::PositionReached, MissionState::Capture1},
    {MissionState::Lower, Trigger::TouchDown, MissionState::Track},
    {MissionState::Track, Trigger::Finish, MissionState::Done},
};

// The next state, or nullopt when the trigger does not apply in `from`.
std::optional<MissionState> next_state(MissionState from, Trigger trigger);

bool is_terminal(MissionState state);
const char* mission_state_name(MissionState state);
std::optional<MissionState> mission_state_from_name(std::string_view name);
// 1-based step number of the operator's checklist (Idle = 0). The extra
// view (Rotate3, Capture3) is part of step 3, Recapture: the checklist keeps
// its seven steps whether or not the plan needs it. A re-survey's flight
// (Reposition) starts step 1 over.
int mission_step_number(MissionState state);

}  // namespace nadir
