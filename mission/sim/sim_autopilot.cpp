// The simulated autopilot's protocol: commands in, telemetry and answers out.
#include "mission/sim/sim_autopilot.h"

#include <cmath>

#include "mission/mavlink/mavlink_enums.h"
#include "mission/mavlink/sim_robot_report.h"

namespace nadir {

using namespace mavlink;

namespace {

struct ModeName {
  const char* name;
  std::uint32_t number;
};
constexpr ModeName kModes[] = {
    {"STABILIZE", kCopterStabilize}, {"ALT_HOLD", kCopterAltHold}, {"AUTO", kCopterAuto},
    {"GUIDED", kCopterGuided},       {"LOITER", kCopterLoiter},    {"RTL", kCopterRtl},
    {"LAND", kCopterLand},           {"POSHOLD", kCopterPosHold},  {"BRAKE", kCopterBrake}};

// ArduPilot SITL's default home (CMAC, Canberra), for GLOBAL_POSITION_INT.
constexpr double kHomeLatDeg = -35.363261, kHomeLonDeg = 149.165230, kHomeAltM = 584.0;
constexpr double kEarthRadiusM = 6378137.0;

}  // namespace

Expected<std::uint32_t> copter_mode_number(const std::string& name) {
  for (const ModeName& m : kModes)
    if (name == m.name) return m.number;
  std::string known;
  for (const ModeName& m : kModes) known += std::string(known.empty() ? "" : ", ") + m.name;
  return Error{"unknown flight mode '" + name + "' (one of " + known + ")"};
}

SimAutopilot::SimAutopilot(sim::World world, SimAutopilotOptions options)
    : vehicle_(shared_), options_(std::move(options)), encoder_(options_.sysid, options_.compid) {
  shared_.world = std::move(world);
  robot_state_ = shared_.world.robot.state();
  if (auto mode = copter_mode_number(options_.mode)) custom_mode_ = *mode;
}

double SimAutopilot::sim_time_s() const {
  std::lock_guard lock(shared_.mutex);
  return shared_.world.uav.time_s();
}

bool SimAutopilot::guided() const { return custom_mode_ == kCopterGuided; }

void SimAutopilot::set_mode(std::uint32_t custom_mode) {
  if (custom_mode == custom_mode_) return;
  custom_mode_ = custom_mode;
  for (const ModeName& m : kModes)
    if (m.number == custom_mode) text(kSeverityNotice, std::string("Mode ") + m.name);
}

void SimAutopilot::add(const Payload& p) { encoder_.append(pending_, p); }

void SimAutopilot::text(std::uint8_t severity, const std::string& message) {
  StatusText t;
  t.severity = severity;
  t.text = message.substr(0, 50);
  add(encode(t));
  log_.push_back(message);
}

void SimAutopilot::ack(std::uint16_t command, std::uint8_t result) {
  CommandAck a;
  a.command = command;
  a.result = result;
  a.target_system = gcs_sysid_;
  a.target_component = gcs_compid_;
  add(encode(a));
}

std::vector<std::vector<std::uint8_t>> SimAutopilot::take_outgoing() {
  if (!pending_.empty()) outgoing_.push_back(std::exchange(pending_, {}));
  return std::exchange(outgoing_, {});
}

std::vector<std::string> SimAutopilot::take_log() { return std::exchange(log_, {}); }

void SimAutopilot::on_datagram(const std::uint8_t* data, std::size_t size, double now_s) {
  std::vector<Frame> frames;
  parser_.feed(data, size, frames);
  parser_.end_of_datagram(frames);
  for (const Frame& f : frames) on_frame(f, now_s);
}

void SimAutopilot::on_frame(const Frame& f, double now_s) {
  if (const auto h = decode_heartbeat(f)) {
    if (h->type == kMavTypeGcs) {
      if (last_gcs_heartbeat_s_ < 0)
        log_.push_back("Ground station " + std::to_string(f.sysid) + " connected");
      gcs_sysid_ = f.sysid;
      gcs_compid_ = f.compid;
      last_gcs_heartbeat_s_ = now_s;
    }
  } else if (const auto c = decode_command_long(f)) {
    if (c->target_system == options_.sysid || c->target_system == 0) on_command(*c);
  } else if (const auto t = decode_set_position_target_local_ned(f)) {
    if (t->target_system == options_.sysid || t->target_system == 0) on_position_target(*t);
  } else if (const auto n = decode_named_value_float(f)) {
    if (const auto target = decode_sim_step(*n); target && options_.lockstep)
      step_to(*target, now_s);
  } else if (const auto m = decode_manual_control(f)) {
    if (m->target == kSimRobotSystemId) {
      const SimRobotDrive d = decode_sim_robot_drive(*m);
      vehicle_.drive(d.forward_m_s, d.turn_deg_s);
    }
  }
}

void SimAutopilot::on_command(const CommandLong& c) {
  if (c.command != kCmdConditionYaw && c.command != kCmdDoWinch) {
    ack(c.command, kResultUnsupported);
    return;
  }
  for (float p : c.params)
    if (!std::isfinite(p)) {
      ack(c.command, kResultFailed);  // a NaN angle or length is no command
      return;
    }
  if (!guided()) {
    ack(c.command, kResultDenied);
    text(kSeverityWarning, "Command denied: not in GUIDED");
    return;
  }
  if (c.command == kCmdConditionYaw) {
    // param1 angle, param3 direction (-1 ccw, 1 cw, 0 shortest), param4 relative.
    double target = c.params[0];
    if (c.params[3] != 0)
      target = vehicle_.state().pose.yaw_deg + (c.params[2] < 0 ? -1 : 1) * target;
    vehicle_.command_yaw(target);
    ack(c.command, kResultAccepted);
    return;
  }
  const int action = int(std::lround(c.params[1]));
  if (action == kWinchRelativeLengthControl) {
    vehicle_.winch_release(c.params[2]);
  } else if (action == kWinchRateControl) {
    vehicle_.winch_rate(c.params[3]);
  } else if (action == kWinchRelaxed) {
    vehicle_.winch_rate(0);  // a free-spooling winch would drop the robot; the simulator holds
  } else {
    ack(c.command, kResultUnsupported);
    return;
  }
  ack(c.command, kResultAccepted);
}

void SimAutopilot::on_position_target(const SetPositionTargetLocalNed& t) {
  if (!guided() || t.coordinate_frame != kFrameLocalNed) return;
  if (t.type_mask & 0x3) return;           // x or y ignored: not a position target
  vehicle_.command_move_to(t.x_m, t.y_m);  // altitude is held by the simulator
  vehicle_.take_link_events();             // the in-process record is not the MAVLink record
}

void SimAutopilot::step(double dt_s) {
  if (!options_.lockstep) advance(dt_s);
}

void SimAutopilot::advance(double dt_s) {
  vehicle_.step(dt_s);
  vehicle_.take_link_events();
  watch_robot();
}

// Lockstep: up to the requested time in the steps the mission ticks in,
// then the telemetry of that instant at once.
void SimAutopilot::step_to(double time_s, double now_s) {
  while (sim_time_s() < time_s - 1e-9) advance(std::min(0.1, time_s - sim_time_s()));
  append_telemetry(now_s);
}

// Events worth a STATUSTEXT, as an autopilot announces its winch's.
void SimAutopilot::watch_robot() {
  sim::RobotState now;
  double tether_m;
  {
    std::lock_guard lock(shared_.mutex);
    now = shared_.world.robot.state();
    tether_m = shared_.world.uav.tether_m();
  }
  if (now == robot_state_) return;
  char message[64];
  if (now == sim::RobotState::kOnGround)
    std::snprintf(message, sizeof message, "Winch: ground contact at %.2f m, holding", tether_m);
  else if (now == sim::RobotState::kStowed)
    std::snprintf(message, sizeof message, "Winch: fully retracted, robot stowed");
  else
    std::snprintf(message, sizeof message, "Winch: robot hanging at %.2f m", tether_m);
  robot_state_ = now;
  text(kSeverityInfo, message);
}

void SimAutopilot::tick(double now_s) {
  if (now_s >= next_heartbeat_s_) {
    Heartbeat h;
    h.type = kMavTypeQuadrotor;
    h.autopilot = kMavAutopilotArdupilotmega;
    h.base_mode = kModeFlagCustomModeEnabled | kModeFlagStabilizeEnabled | kModeFlagSafetyArmed |
                  (custom_mode_ == kCopterGuided || custom_mode_ == kCopterLoiter ||
                           custom_mode_ == kCopterAuto
                       ? kModeFlagGuidedEnabled
                       : 0);
    h.custom_mode = custom_mode_;
    h.system_status = kMavStateActive;
    add(encode(h));
    SysStatus s;
    s.sensors_present = s.sensors_enabled = s.sensors_health = 0x0000'3C2F;
    s.load_permille = 250;
    s.voltage_mv = 16200;
    s.current_ca = 1850;
    s.battery_remaining_percent = 80;
    add(encode(s));
    next_heartbeat_s_ = now_s + 1.0;
  }
  if (now_s >= next_telemetry_s_) {
    append_telemetry(now_s);
    next_telemetry_s_ = now_s + 1.0 / options_.telemetry_hz;
  }
  if (!pending_.empty()) outgoing_.push_back(std::exchange(pending_, {}));
}

void SimAutopilot::append_telemetry(double now_s) {
  const VehicleState s = vehicle_.state();
  const double time_s = sim_time_s();
  const std::uint32_t boot_ms = std::uint32_t(std::llround(time_s * 1000));
  const VehiclePoseRecord& p = s.pose;
  double vn = 0, ve = 0;
  if (last_pose_time_s_ >= 0 && time_s > last_pose_time_s_) {
    vn = (p.north_m - last_pose_.north_m) / (time_s - last_pose_time_s_);
    ve = (p.east_m - last_pose_.east_m) / (time_s - last_pose_time_s_);
  }
  last_pose_ = p;
  last_pose_time_s_ = time_s;

  Attitude a;
  a.time_boot_ms = boot_ms;
  a.roll_rad = float(p.roll_deg * M_PI / 180);
  a.pitch_rad = float(p.pitch_deg * M_PI / 180);
  a.yaw_rad = float(std::remainder(p.yaw_deg, 360.0) * M_PI / 180);  // (-pi, pi]
  add(encode(a));
  LocalPositionNed l;
  l.time_boot_ms = boot_ms;
  l.x_m = float(p.north_m);
  l.y_m = float(p.east_m);
  l.z_m = float(-p.altitude_m);
  l.vx_m_s = float(vn);
  l.vy_m_s = float(ve);
  add(encode(l));
  WinchStatus w;
  w.time_usec = std::uint64_t(time_s * 1e6);
  w.line_length_m = float(p.tether_m);
  w.tension_kg = float(vehicle_.tether_tension_kg());
  w.voltage_v = 16.2f;
  w.temperature_c = 30;
  w.status = kWinchStatusHealthy | (p.tether_m < 0.005 ? kWinchStatusFullyRetracted : 0);
  add(encode(w));
  SimRobotReport r;
  r.time_s = time_s;
  r.lockstep = options_.lockstep;
  {
    std::lock_guard lock(shared_.mutex);
    const sim::Robot& robot = shared_.world.robot;
    r.state = robot.state() == sim::RobotState::kStowed    ? 0
              : robot.state() == sim::RobotState::kHanging ? 1
                                                           : 2;
    r.east_m = robot.pose().base_center_m.x();
    r.north_m = robot.pose().base_center_m.y();
    r.heading_deg = robot.pose().heading_deg;
  }
  add(encode(encode_sim_robot(r)));
  if (now_s >= next_global_s_) {
    GlobalPositionInt g;
    g.time_boot_ms = boot_ms;
    const double lat = kHomeLatDeg + p.north_m / kEarthRadiusM * 180 / M_PI;
    const double lon =
        kHomeLonDeg + p.east_m / (kEarthRadiusM * std::cos(kHomeLatDeg * M_PI / 180)) * 180 / M_PI;
    g.lat_e7 = std::int32_t(std::lround(lat * 1e7));
    g.lon_e7 = std::int32_t(std::lround(lon * 1e7));
    g.alt_mm = std::int32_t(std::lround((kHomeAltM + p.altitude_m) * 1000));
    g.relative_alt_mm = std::int32_t(std::lround(p.altitude_m * 1000));
    g.vx_cm_s = std::int16_t(std::lround(vn * 100));
    g.vy_cm_s = std::int16_t(std::lround(ve * 100));
    g.hdg_cdeg = std::uint16_t(std::lround(std::fmod(p.yaw_deg + 360, 360) * 100)) % 36000;
    add(encode(g));
    next_global_s_ = now_s + 1.0 / options_.global_position_hz;
  }
}

}  // namespace nadir
