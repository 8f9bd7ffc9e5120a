// GroundLink, commanding side: COMMAND_LONG with retries and timeouts,
// winch leases, position targets.
#include <cmath>
#include <nlohmann/json.hpp>

#include "mission/mavlink/ground_link.h"
#include "mission/mavlink/mavlink_enums.h"

namespace nadir::mavlink {
namespace {

nlohmann::json params_json(const std::array<float, 7>& p) {
  return nlohmann::json::array({p[0], p[1], p[2], p[3], p[4], p[5], p[6]});
}

}  // namespace

bool GroundLink::refuse_unless_usable(VehicleCommand what, const std::string& text, double now_s) {
  const std::string why = link_unusable_reason(state(now_s));
  if (why.empty()) return false;
  event(LinkEventKind::Refused, text + " not sent: " + why, now_s, true, what, 0, "",
        nlohmann::json{{"command", vehicle_command_name(what)}, {"reason", why}}.dump());
  return true;
}

void GroundLink::send_command(VehicleCommand what, std::uint16_t command,
                              const std::array<float, 7>& params, const std::string& text,
                              double now_s) {
  if (auto it = pending_.find(command); it != pending_.end()) {
    // One command per id in flight: its answer could not be told from the
    // new one's. The newer command wins; the older is closed unanswered.
    event(LinkEventKind::Rejected, it->second.text + ": superseded before its answer", now_s, false,
          it->second.what, it->second.attempts, "SUPERSEDED");
    pending_.erase(it);
  }
  Pending p;
  p.what = what;
  p.text = text;
  p.message.target_system = vehicle_sysid_;
  p.message.target_component = vehicle_compid_;
  p.message.command = command;
  p.message.params = params;
  p.attempts = 1;
  p.deadline_s = now_s + options_.command_timeout_s;
  send(encode(p.message));
  event(LinkEventKind::Sent, text, now_s, false, what, 1, "",
        nlohmann::json{{"command", vehicle_command_name(what)},
                       {"mav_cmd", command},
                       {"params", params_json(params)}}
            .dump());
  pending_[command] = std::move(p);
}

void GroundLink::on_ack(const CommandAck& ack, double now_s) {
  if (ack.target_system != 0 && ack.target_system != options_.sysid) return;  // someone else's
  auto it = pending_.find(ack.command);
  if (it == pending_.end()) return;  // late (after a timeout) or a duplicate
  Pending& p = it->second;
  if (ack.result == kResultInProgress) {  // do not resend: it is being done
    p.in_progress = true;
    p.deadline_s = now_s + options_.in_progress_timeout_s;
    return;
  }
  const bool accepted = ack.result == kResultAccepted;
  const std::string result = mav_result_name(ack.result);
  event(accepted ? LinkEventKind::Accepted : LinkEventKind::Rejected,
        p.text + (accepted ? ": accepted" : ": " + result), now_s, !accepted, p.what, p.attempts,
        result,
        nlohmann::json{{"command", vehicle_command_name(p.what)},
                       {"mav_cmd", ack.command},
                       {"result", result},
                       {"attempts", p.attempts}}
            .dump());
  if (!accepted && p.what == VehicleCommand::WinchLower) lowering_ = false;  // do not insist
  pending_.erase(it);
}

void GroundLink::resend_due(double now_s) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    Pending& p = it->second;
    if (now_s < p.deadline_s) {
      ++it;
      continue;
    }
    if (!p.in_progress && p.attempts <= options_.command_retries) {
      ++p.attempts;
      ++p.message.confirmation;  // each retransmission is numbered
      p.deadline_s = now_s + options_.command_timeout_s;
      send(encode(p.message));
      ++it;
      continue;
    }
    char text[64];
    std::snprintf(text, sizeof text, ": no answer after %d attempt%s", p.attempts,
                  p.attempts == 1 ? "" : "s");
    event(LinkEventKind::TimedOut, p.text + text, now_s, true, p.what, p.attempts, "",
          nlohmann::json{{"command", vehicle_command_name(p.what)},
                         {"mav_cmd", p.message.command},
                         {"attempts", p.attempts}}
              .dump());
    it = pending_.erase(it);
  }
}

void GroundLink::command_yaw(double yaw_deg, double now_s) {
  const double target = std::fmod(std::fmod(yaw_deg, 360.0) + 360.0, 360.0);
  char text[64];
  std::snprintf(text, sizeof text, "Yaw to %.1f deg", target);
  if (refuse_unless_usable(VehicleCommand::Yaw, text, now_s)) return;
  commanded_yaw_deg_ = target;
  // MAV_CMD_CONDITION_YAW: angle, rate (0: the vehicle's default), direction
  // (0: the shortest way), absolute (0).
  send_command(VehicleCommand::Yaw, kCmdConditionYaw, {float(target), 0, 0, 0, 0, 0, 0}, text,
               now_s);
}

void GroundLink::command_lower(bool lower, double now_s) {
  if (lower) {
    if (refuse_unless_usable(VehicleCommand::WinchLower, "Winch lower", now_s)) return;
    lowering_ = true;
    lease_end_m_ = line_length_m_;  // the first lease goes out now
    renew_lease(now_s);
    return;
  }
  lowering_ = false;
  // Stop at once (rate 0 holds the line where it is).
  if (refuse_unless_usable(VehicleCommand::WinchStop, "Winch stop", now_s)) return;
  send_command(VehicleCommand::WinchStop, kCmdDoWinch, {1, float(kWinchRateControl), 0, 0, 0, 0, 0},
               "Winch stop", now_s);
}

void GroundLink::command_retract(double now_s) {
  lowering_ = false;
  char text[64];
  std::snprintf(text, sizeof text, "Winch retract %.2f m", line_length_m_);
  if (refuse_unless_usable(VehicleCommand::WinchRetract, text, now_s)) return;
  send_command(VehicleCommand::WinchRetract, kCmdDoWinch,
               {1, float(kWinchRelativeLengthControl), float(-line_length_m_),
                float(options_.winch_rate_m_s), 0, 0, 0},
               text, now_s);
}

// While lowering, with a live link in GUIDED and the robot still hanging:
// once half the last lease is paid out (and it was acknowledged), the next.
void GroundLink::renew_lease(double now_s) {
  if (!lowering_ || pending_.count(kCmdDoWinch)) return;
  const VehicleState s = state(now_s);
  if (!link_usable(s) || s.robot_on_ground) return;
  if (lease_end_m_ - line_length_m_ > 0.5 * options_.winch_lease_m) return;
  lease_end_m_ = line_length_m_ + options_.winch_lease_m;
  char text[96];
  std::snprintf(text, sizeof text, "Winch lower %.2f m more (to %.2f m)", options_.winch_lease_m,
                lease_end_m_);
  send_command(VehicleCommand::WinchLower, kCmdDoWinch,
               {1, float(kWinchRelativeLengthControl), float(options_.winch_lease_m),
                float(options_.winch_rate_m_s), 0, 0, 0},
               text, now_s);
}

void GroundLink::command_offset(double north_m, double east_m, double now_s) {
  if (!have_position_) {
    event(LinkEventKind::Refused, "Move not sent: no position from the vehicle yet", now_s, true,
          VehicleCommand::Move);
    return;
  }
  const bool big = std::hypot(north_m, east_m) >= options_.move_event_min_m;
  char text[96];
  std::snprintf(text, sizeof text, "Move by N %.2f E %.2f m", north_m, east_m);
  if (!big && !link_usable(state(now_s))) return;  // the calm stream: not worth a refusal each
  if (refuse_unless_usable(VehicleCommand::Move, text, now_s)) return;
  if (!target_active_) target_altitude_m_ = pose_.altitude_m;
  target_north_m_ = pose_.north_m + north_m;
  target_east_m_ = pose_.east_m + east_m;
  target_active_ = true;
  send_position_target();
  next_target_s_ = now_s + 1.0 / options_.position_stream_hz;
  if (big)
    event(LinkEventKind::Sent, text, now_s, false, VehicleCommand::Move, 1, "",
          nlohmann::json{{"command", "move"},
                         {"target_north_m", target_north_m_},
                         {"target_east_m", target_east_m_}}
              .dump());
}

void GroundLink::command_position(double north_m, double east_m, double now_s) {
  char text[96];
  std::snprintf(text, sizeof text, "Move to N %.2f E %.2f m", north_m, east_m);
  if (refuse_unless_usable(VehicleCommand::Move, text, now_s)) return;
  if (!have_position_) {
    event(LinkEventKind::Refused, std::string(text) + " not sent: no position from the vehicle yet",
          now_s, true, VehicleCommand::Move);
    return;
  }
  if (!target_active_) target_altitude_m_ = pose_.altitude_m;
  target_north_m_ = north_m;
  target_east_m_ = east_m;
  target_active_ = true;
  send_position_target();
  next_target_s_ = now_s + 1.0 / options_.position_stream_hz;
  event(LinkEventKind::Sent, text, now_s, false, VehicleCommand::Move, 1, "",
        nlohmann::json{{"command", "move"}, {"target_north_m", north_m}, {"target_east_m", east_m}}
            .dump());
}

void GroundLink::send_position_target() {
  SetPositionTargetLocalNed t;
  t.target_system = vehicle_sysid_;
  t.target_component = vehicle_compid_;
  t.coordinate_frame = kFrameLocalNed;
  t.type_mask = kTypeMaskPositionOnly;
  t.x_m = float(target_north_m_);
  t.y_m = float(target_east_m_);
  t.z_m = float(-target_altitude_m_);
  send(encode(t));
}

// Repeats the current target while the link is usable (lost datagrams do
// not leave the vehicle without one).
void GroundLink::stream_position(double now_s) {
  if (!target_active_ || now_s < next_target_s_) return;
  if (!link_usable(state(now_s))) return;
  send_position_target();
  next_target_s_ = now_s + 1.0 / options_.position_stream_hz;
}

void GroundLink::drive_sim_robot(double forward_m_s, double turn_deg_s) {
  send(encode(encode_sim_robot_drive({forward_m_s, turn_deg_s})));
}

void GroundLink::request_sim_step(double vehicle_time_s) {
  send(encode(encode_sim_step(vehicle_time_s)));
}

}  // namespace nadir::mavlink
