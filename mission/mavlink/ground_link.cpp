// GroundLink, receiving side: telemetry into the vehicle state, heartbeats
// both ways, link loss and return, flight modes.
#include "mission/mavlink/ground_link.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/common/printable_text.h"
#include "mission/mavlink/mavlink_enums.h"

namespace nadir::mavlink {

std::string flight_mode_name(const Heartbeat& h) {
  if (h.autopilot == kMavAutopilotArdupilotmega) {
    switch (h.custom_mode) {
      case kCopterStabilize:
        return "STABILIZE";
      case 1:
        return "ACRO";
      case kCopterAltHold:
        return "ALT_HOLD";
      case kCopterAuto:
        return "AUTO";
      case kCopterGuided:
        return "GUIDED";
      case kCopterLoiter:
        return "LOITER";
      case kCopterRtl:
        return "RTL";
      case kCopterLand:
        return "LAND";
      case kCopterPosHold:
        return "POSHOLD";
      case kCopterBrake:
        return "BRAKE";
    }
    return "mode " + std::to_string(h.custom_mode);
  }
  if (h.autopilot == kMavAutopilotPx4) {
    static const char* const kMain[] = {"?",    "MANUAL",   "ALTCTL",     "POSCTL",   "AUTO",
                                        "ACRO", "OFFBOARD", "STABILIZED", "RATTITUDE"};
    const std::uint32_t main = (h.custom_mode >> 16) & 0xFF;
    return main < 9 ? kMain[main] : "PX4 mode " + std::to_string(main);
  }
  return (h.base_mode & kModeFlagGuidedEnabled) ? "GUIDED" : "not guided";
}

bool flight_mode_guided(const Heartbeat& h) {
  if (h.autopilot == kMavAutopilotArdupilotmega) return h.custom_mode == kCopterGuided;
  if (h.autopilot == kMavAutopilotPx4)
    return ((h.custom_mode >> 16) & 0xFF) == kPx4MainModeOffboard;
  return (h.base_mode & kModeFlagGuidedEnabled) != 0;
}

GroundLink::GroundLink(GroundLinkOptions options)
    : options_(options), encoder_(options.sysid, options.compid) {}

void GroundLink::send(const Payload& p) {
  std::vector<std::uint8_t> datagram;
  encoder_.append(datagram, p);
  outgoing_.push_back(std::move(datagram));
}

std::vector<std::vector<std::uint8_t>> GroundLink::take_outgoing() {
  return std::exchange(outgoing_, {});
}

std::vector<VehicleLinkEvent> GroundLink::take_events() { return std::exchange(events_, {}); }

void GroundLink::event(LinkEventKind kind, const std::string& text, double now_s, bool warning,
                       std::optional<VehicleCommand> what, int attempts, std::string result,
                       std::string data_json) {
  VehicleLinkEvent e;
  e.t_s = now_s;
  e.kind = kind;
  e.has_command = what.has_value();
  if (what) e.command = *what;
  e.attempts = attempts;
  e.result = std::move(result);
  e.text = text;
  e.data_json = std::move(data_json);
  e.warning = warning;
  events_.push_back(std::move(e));
}

void GroundLink::on_datagram(const std::uint8_t* data, std::size_t size, double now_s) {
  std::vector<Frame> frames;
  parser_.feed(data, size, frames);
  parser_.end_of_datagram(frames);
  for (const Frame& f : frames) on_frame(f, now_s);
}

void GroundLink::on_frame(const Frame& f, double now_s) {
  if (f.sysid == options_.sysid && f.compid == options_.compid) return;  // our own echo
  if (vehicle_sysid_ == 0) {
    // The vehicle is the first autopilot that announces itself.
    const auto h = decode_heartbeat(f);
    if (!h || h->type == kMavTypeGcs || h->autopilot == kMavAutopilotInvalid) return;
    vehicle_sysid_ = f.sysid;
    vehicle_compid_ = f.compid;
  }
  if (f.sysid != vehicle_sysid_) return;  // another system: not ours to follow
  meter_.on_frame(f.sysid, f.compid, f.seq, now_s);
  if (const auto h = decode_heartbeat(f)) {
    if (f.compid == vehicle_compid_) on_heartbeat(f, *h, now_s);
  } else if (const auto a = decode_attitude(f)) {
    if (!std::isfinite(a->roll_rad) || !std::isfinite(a->pitch_rad) || !std::isfinite(a->yaw_rad))
      return;  // a broken sensor reading must not become the vehicle's pose
    pose_.roll_deg = a->roll_rad * 180 / M_PI;
    pose_.pitch_deg = a->pitch_rad * 180 / M_PI;
    pose_.yaw_deg = std::fmod(a->yaw_rad * 180 / M_PI + 360.0, 360.0);
    vehicle_time_s_ = a->time_boot_ms * 1e-3;
  } else if (const auto p = decode_local_position_ned(f)) {
    if (!std::isfinite(p->x_m) || !std::isfinite(p->y_m) || !std::isfinite(p->z_m)) return;
    pose_.north_m = p->x_m;
    pose_.east_m = p->y_m;
    pose_.altitude_m = -p->z_m;
    have_position_ = true;
  } else if (const auto g = decode_global_position_int(f)) {
    global_ = *g;
  } else if (const auto w = decode_winch_status(f)) {
    on_winch_status(*w);
  } else if (const auto ack = decode_command_ack(f)) {
    on_ack(*ack, now_s);
  } else if (const auto t = decode_statustext(f)) {
    // The vehicle's bytes are not ours to trust: invalid UTF-8 would make the
    // JSON writer throw, and a control character would break the log line.
    const std::string text = printable_text(t->text);
    event(LinkEventKind::VehicleText, "Vehicle: " + text, now_s, t->severity <= kSeverityWarning,
          std::nullopt, 0, "", nlohmann::json{{"severity", t->severity}, {"text", text}}.dump());
  } else if (const auto d = decode_debug_float_array(f)) {
    if (auto r = decode_sim_robot(*d)) sim_robot_ = *r;
  }
}

void GroundLink::on_heartbeat(const Frame&, const Heartbeat& h, double now_s) {
  const bool was_guided = heartbeat_ && flight_mode_guided(*heartbeat_);
  const bool was_armed = heartbeat_ && (heartbeat_->base_mode & kModeFlagSafetyArmed);
  const std::string old_mode = heartbeat_ ? flight_mode_name(*heartbeat_) : "";
  const bool first = !heartbeat_;
  heartbeat_ = h;
  last_heartbeat_s_ = now_s;
  if (!alive_) {
    alive_ = true;
    char text[160];
    if (first)
      std::snprintf(text, sizeof text, "Vehicle link up: %s", describe_vehicle().c_str());
    else
      std::snprintf(text, sizeof text, "Vehicle link regained after %.1f s without heartbeat",
                    now_s - lost_since_s_);
    event(LinkEventKind::LinkRegained, text, now_s, false, std::nullopt, 0, "",
          nlohmann::json{
              {"sysid", vehicle_sysid_}, {"compid", vehicle_compid_}, {"mode", flight_mode_name(h)}}
              .dump());
  }
  const bool guided = flight_mode_guided(h);
  const bool armed = h.base_mode & kModeFlagSafetyArmed;
  if (!first && (guided != was_guided || armed != was_armed || flight_mode_name(h) != old_mode)) {
    const std::string text = "Vehicle mode " + old_mode + " -> " + flight_mode_name(h) +
                             (armed ? "" : " (disarmed)") +
                             (guided ? "" : ": the console cannot command it");
    event(
        LinkEventKind::ModeChanged, text, now_s, !guided || !armed, std::nullopt, 0, "",
        nlohmann::json{{"mode", flight_mode_name(h)}, {"guided", guided}, {"armed", armed}}.dump());
  }
  if (!guided) {
    // The pilot (or a failsafe) took the vehicle: back in GUIDED, an old
    // target must not pull it away, nor the winch resume on its own.
    target_active_ = false;
    if (lowering_) {
      lowering_ = false;
      event(LinkEventKind::Refused,
            "Winch lower cancelled: the vehicle left GUIDED (lower again once it is back)", now_s,
            true, VehicleCommand::WinchLower);
    }
  }
}

void GroundLink::on_winch_status(const WinchStatus& w) {
  if (!std::isfinite(w.line_length_m) || !std::isfinite(w.tension_kg)) return;
  have_winch_ = true;
  line_length_m_ = w.line_length_m;
  tension_kg_ = w.tension_kg;
  pose_.tether_m = w.line_length_m;
}

void GroundLink::check_link(double now_s) {
  if (!alive_ || now_s - last_heartbeat_s_ <= options_.link_timeout_s) return;
  alive_ = false;
  lost_since_s_ = last_heartbeat_s_;
  meter_.forget_sequences();
  char text[200];
  std::snprintf(text, sizeof text, "Vehicle link lost: no heartbeat for %.1f s%s",
                now_s - last_heartbeat_s_,
                lowering_ ? "; the winch stops at the end of its lease" : "");
  event(LinkEventKind::LinkLost, text, now_s, true, std::nullopt, 0, "",
        nlohmann::json{{"last_heartbeat_age_s", now_s - last_heartbeat_s_},
                       {"tether_m", line_length_m_},
                       {"lease_end_m", lease_end_m_},
                       {"lowering", lowering_}}
            .dump());
}

std::string GroundLink::describe_vehicle() const {
  if (!heartbeat_) return "none";
  const char* autopilot = heartbeat_->autopilot == kMavAutopilotArdupilotmega ? "ArduPilot"
                          : heartbeat_->autopilot == kMavAutopilotPx4         ? "PX4"
                                                                              : "autopilot";
  return std::string(autopilot) + " system " + std::to_string(vehicle_sysid_) + " in " +
         flight_mode_name(*heartbeat_) +
         ((heartbeat_->base_mode & kModeFlagSafetyArmed) ? ", armed" : ", disarmed");
}

VehicleState GroundLink::state(double now_s) const {
  VehicleState s;
  s.pose = pose_;
  s.commanded_yaw_deg = commanded_yaw_deg_;
  s.time_s = vehicle_time_s_;
  s.link_ok = alive_ && now_s - last_heartbeat_s_ <= options_.link_timeout_s;
  s.robot_on_ground = have_winch_ && line_length_m_ > options_.touchdown_min_line_m &&
                      tension_kg_ < options_.touchdown_tension_kg;
  LinkQuality& q = s.link;
  q.heartbeat_seen = heartbeat_.has_value();
  q.heartbeat_age_s = heartbeat_ ? now_s - last_heartbeat_s_ : -1;
  q.message_rate_hz = meter_.rate_hz(now_s);
  q.loss_percent = meter_.loss_percent(now_s);
  q.received = meter_.received();
  q.lost = meter_.lost();
  q.dropped = parser_.stats().dropped();
  q.guided = heartbeat_ && flight_mode_guided(*heartbeat_);
  q.armed = heartbeat_ && (heartbeat_->base_mode & kModeFlagSafetyArmed);
  q.mode = heartbeat_ ? flight_mode_name(*heartbeat_) : "";
  q.endpoint = endpoint_;
  return s;
}

void GroundLink::tick(double now_s) {
  if (now_s >= next_heartbeat_s_) {
    Heartbeat h;
    h.type = kMavTypeGcs;
    h.autopilot = kMavAutopilotInvalid;
    h.system_status = kMavStateActive;
    send(encode(h));
    next_heartbeat_s_ = now_s + options_.heartbeat_period_s;
  }
  check_link(now_s);
  resend_due(now_s);
  renew_lease(now_s);
  stream_position(now_s);
}

}  // namespace nadir::mavlink
