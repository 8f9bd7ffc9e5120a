// The Mission and its vehicle link: what the link reports is archived and
// raised as alarms, and without a live link every step holds.
#include <algorithm>

#include "mission/alarm_keys.h"
#include "mission/mission.h"

namespace nadir {

void Mission::record_link_events() {
  for (VehicleLinkEvent& e : devices_.vehicle->take_link_events()) {
    const bool warning = e.warning;
    const std::string text = e.text, kind = link_event_kind_name(e.kind);
    const bool left_guided = e.kind == LinkEventKind::ModeChanged && warning;
    const bool regained = e.kind == LinkEventKind::LinkRegained;
    record(text, ev::LinkReport{std::move(e)});
    if (regained) clear_alarm(alarm_key::kVehicleLinkLost, text);
    if (warning)
      raise_alarm(std::string(alarm_key::kVehicleLink) + ":" + kind, AlarmSeverity::Warning, text);
    // Out of GUIDED the link cancelled the lowering: the operator resumes it.
    if (left_guided && model_.state == MissionState::Lower &&
        model_.lower.phase == ev::LowerPhase::PayingOut) {
      ev::LowerProgress paused = model_.lower;
      paused.phase = ev::LowerPhase::Paused;
      record("Lowering paused: the vehicle left the guided mode (Enter resumes)", paused);
    }
  }
}

// Without a live link the vehicle's state is stale: no step may act on it,
// and the step's timeouts stand still until the link is back.
bool Mission::hold_for_link(double dt_s) {
  const bool lost =
      !vehicle_.link_ok && !is_terminal(model_.state) && model_.state != MissionState::Idle;
  if (lost != holding_) {
    holding_ = lost;
    record(lost ? "Holding: " + link_unusable_reason(vehicle_) : "Vehicle link back; continuing",
           ev::Note{});
  }
  if (!lost) return false;
  state_entered_s_ += std::max(0.0, dt_s);
  yaw_within_since_s_ = -1;
  return true;
}

}  // namespace nadir
