// Names and predicates of the vehicle link's state and events.
#include "mission/vehicle_link.h"

#include <cstdio>

namespace nadir {

bool link_usable(const VehicleState& state) { return link_unusable_reason(state).empty(); }

std::string link_unusable_reason(const VehicleState& state) {
  if (!state.link_ok) {
    if (!state.link.heartbeat_seen) return "no heartbeat from the vehicle yet";
    char text[96];
    std::snprintf(text, sizeof text, "vehicle link lost (last heartbeat %.1f s ago)",
                  state.link.heartbeat_age_s);
    return text;
  }
  if (!state.link.armed) return "vehicle is disarmed";
  if (!state.link.guided)
    return "vehicle is in " +
           (state.link.mode.empty() ? std::string("an unknown") : state.link.mode) +
           " mode, not GUIDED: switch it to GUIDED to let the console command it";
  return "";
}

const char* vehicle_command_name(VehicleCommand command) {
  switch (command) {
    case VehicleCommand::Yaw:
      return "yaw";
    case VehicleCommand::WinchLower:
      return "winch lower";
    case VehicleCommand::WinchStop:
      return "winch stop";
    case VehicleCommand::WinchRetract:
      return "winch retract";
    case VehicleCommand::Move:
      return "move";
  }
  return "?";
}

const char* link_event_kind_name(LinkEventKind kind) {
  switch (kind) {
    case LinkEventKind::Sent:
      return "sent";
    case LinkEventKind::Accepted:
      return "accepted";
    case LinkEventKind::Rejected:
      return "rejected";
    case LinkEventKind::TimedOut:
      return "timed out";
    case LinkEventKind::Refused:
      return "refused";
    case LinkEventKind::LinkLost:
      return "link lost";
    case LinkEventKind::LinkRegained:
      return "link regained";
    case LinkEventKind::ModeChanged:
      return "mode changed";
    case LinkEventKind::VehicleText:
      return "vehicle text";
  }
  return "?";
}

TelemetryRecord telemetry_record(double t_s, const VehicleState& v) {
  return {t_s,
          v.pose,
          v.commanded_yaw_deg,
          v.link_ok,
          v.robot_on_ground,
          v.link.mode,
          v.link.guided,
          v.link.armed,
          v.link.heartbeat_age_s,
          v.link.message_rate_hz,
          v.link.loss_percent};
}

}  // namespace nadir
