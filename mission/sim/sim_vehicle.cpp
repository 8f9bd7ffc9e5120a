// The simulated vehicle: commands set the world's targets, step() advances
// it; the winch stops on ground contact and lifts the robot when taut.
#include "mission/sim/sim_vehicle.h"

#include <cmath>
#include <nlohmann/json.hpp>

namespace nadir {

VehiclePoseRecord pose_record(const sim::World& world) {
  const sim::UavPose p = world.uav.pose();
  VehiclePoseRecord r;
  r.east_m = p.position_m.x();
  r.north_m = p.position_m.y();
  r.altitude_m = p.position_m.z();
  r.yaw_deg = p.yaw_deg;
  r.roll_deg = p.roll_deg;
  r.pitch_deg = p.pitch_deg;
  r.tether_m = world.uav.tether_m();
  return r;
}

VehicleState SimVehicle::state() const {
  std::lock_guard lock(shared_.mutex);
  VehicleState s;
  s.pose = pose_record(shared_.world);
  s.commanded_yaw_deg = shared_.world.uav.yaw_target_deg();
  s.robot_on_ground = shared_.world.robot.state() == sim::RobotState::kOnGround;
  s.time_s = shared_.world.uav.time_s();
  s.link.heartbeat_seen = true;
  s.link.heartbeat_age_s = 0;
  s.link.guided = true;
  s.link.armed = true;
  s.link.mode = "SIMULATED";
  s.link.endpoint = "in-process";
  return s;
}

// In process, every command takes effect at once: one Accepted event each.
void SimVehicle::record(VehicleCommand command, const std::string& text) {
  VehicleLinkEvent e;
  e.t_s = shared_.world.uav.time_s();
  e.kind = LinkEventKind::Accepted;
  e.has_command = true;
  e.command = command;
  e.attempts = 1;
  e.result = "ACCEPTED";
  e.text = text + " (in-process simulator)";
  e.data_json = nlohmann::json{{"command", vehicle_command_name(command)}}.dump();
  events_.push_back(std::move(e));
  if (events_.size() > 10000) events_.erase(events_.begin());  // nobody collects them
}

std::vector<VehicleLinkEvent> SimVehicle::take_link_events() {
  std::lock_guard lock(shared_.mutex);
  return std::exchange(events_, {});
}

void SimVehicle::command_yaw(double yaw_deg) {
  std::lock_guard lock(shared_.mutex);
  shared_.world.uav.command_yaw(yaw_deg);
  char text[64];
  std::snprintf(text, sizeof text, "Yaw to %.1f deg", yaw_deg);
  record(VehicleCommand::Yaw, text);
}

void SimVehicle::command_lower(bool lower) {
  std::lock_guard lock(shared_.mutex);
  sim::World& w = shared_.world;
  const bool start = lower && w.robot.state() != sim::RobotState::kOnGround;
  if (start && w.robot.state() == sim::RobotState::kStowed) w.hang_robot(0.0);
  winch_ = start ? Winch::UntilTouchDown : Winch::Hold;
  w.uav.command_tether(start ? w.uav.pose().position_m.z() + 1.0 : w.uav.tether_m());
  record(start ? VehicleCommand::WinchLower : VehicleCommand::WinchStop,
         start ? "Winch: pay out until touch-down" : "Winch: stop");
}

void SimVehicle::command_retract() {
  std::lock_guard lock(shared_.mutex);
  winch_ = Winch::Retract;
  shared_.world.uav.command_tether(0);
  record(VehicleCommand::WinchRetract, "Winch: reel the tether in");
}

void SimVehicle::command_centering(double north_m, double east_m) {
  std::lock_guard lock(shared_.mutex);
  const sim::UavPose p = shared_.world.uav.pose();
  shared_.world.uav.command_position(p.position_m.x() + east_m, p.position_m.y() + north_m);
  // The tracker's calm centering stream is archived as track samples; only
  // real moves are worth an event.
  if (std::hypot(north_m, east_m) >= 0.05) {
    char text[96];
    std::snprintf(text, sizeof text, "Move by N %.2f E %.2f m", north_m, east_m);
    record(VehicleCommand::Move, text);
  }
}

void SimVehicle::command_move_to(double north_m, double east_m) {
  std::lock_guard lock(shared_.mutex);
  shared_.world.uav.command_position(east_m, north_m);
  char text[96];
  std::snprintf(text, sizeof text, "Move to N %.2f E %.2f m", north_m, east_m);
  record(VehicleCommand::Move, text);
}

void SimVehicle::winch_release(double length_m) {
  std::lock_guard lock(shared_.mutex);
  sim::World& w = shared_.world;
  if (length_m > 0 && w.robot.state() == sim::RobotState::kOnGround) return;  // slack: no-op
  if (length_m > 0 && w.robot.state() == sim::RobotState::kStowed) w.hang_robot(0.0);
  winch_ = length_m < 0 ? Winch::Retract : Winch::Length;
  w.uav.command_tether(std::max(0.0, w.uav.tether_m() + length_m));
}

void SimVehicle::winch_rate(double rate_m_s) {
  std::lock_guard lock(shared_.mutex);
  sim::World& w = shared_.world;
  if (rate_m_s > 0 && w.robot.state() == sim::RobotState::kStowed) w.hang_robot(0.0);
  winch_ = rate_m_s == 0 ? Winch::Hold : Winch::Rate;
  winch_rate_m_s_ = rate_m_s;
  w.uav.command_tether(w.uav.tether_m());
}

double SimVehicle::tether_tension_kg() const {
  std::lock_guard lock(shared_.mutex);
  return shared_.world.robot.state() == sim::RobotState::kHanging ? kRobotMassKg : 0.0;
}

void SimVehicle::drive(double forward_m_s, double turn_deg_s) {
  std::lock_guard lock(shared_.mutex);
  forward_m_s_ = forward_m_s;
  turn_deg_s_ = turn_deg_s;
}

void SimVehicle::step(double dt_s) {
  std::lock_guard lock(shared_.mutex);
  sim::World& w = shared_.world;
  const bool was_on_ground = w.robot.state() == sim::RobotState::kOnGround;
  step_winch(w, dt_s);
  w.step(dt_s);
  if (winch_ != Winch::Hold && winch_ != Winch::Retract) touch_down_if_landed(w);
  if (!was_on_ground && w.robot.state() == sim::RobotState::kOnGround) touchdown_ = w.robot.pose();
  if (w.robot.state() == sim::RobotState::kOnGround) {
    if (winch_ == Winch::Retract) lift_if_taut(w);
    if (w.robot.state() == sim::RobotState::kOnGround)
      w.robot.drive(forward_m_s_, turn_deg_s_, dt_s);
  }
  if (w.robot.state() == sim::RobotState::kHanging && w.uav.tether_m() <= 0.005 &&
      w.uav.tether_target_m() <= 0.005)
    w.robot.stow();  // reeled all the way in
}

void SimVehicle::step_winch(sim::World& w, double dt_s) {
  if (winch_ == Winch::Rate)
    w.uav.command_tether(std::max(0.0, w.uav.tether_m() + winch_rate_m_s_ * dt_s));
}

// The hanging robot's base reached the ground: it sits down where it is and
// the winch stops paying out slack.
std::optional<sim::RobotPose> SimVehicle::touchdown() const {
  std::lock_guard lock(shared_.mutex);
  return touchdown_;
}

void SimVehicle::touch_down_if_landed(sim::World& w) {
  if (w.robot.state() == sim::RobotState::kStowed) return;
  const Eigen::Vector3d base = w.robot.pose().base_center_m;
  if (w.robot.state() == sim::RobotState::kHanging &&
      base.z() > w.terrain->height_m(base.x(), base.y()) + 0.005)
    return;
  if (w.robot.state() == sim::RobotState::kHanging)
    w.robot.place(w.terrain, base.x(), base.y(), w.uav.pose().yaw_deg);
  w.uav.command_tether(w.uav.tether_m());
  winch_ = Winch::Hold;
}

// Reeling in: once the line is shorter than the way to the robot's top, it
// lifts the robot off the ground (and it jumps to the swing's angle at once:
// the pendulum's phase runs on while the robot sits, and the jerk of the
// lift-off is not modelled).
void SimVehicle::lift_if_taut(sim::World& w) {
  const Eigen::Vector3d top = w.robot.tag_center_world();
  if (w.uav.tether_m() >= (w.uav.pose().position_m - top).norm()) return;
  w.hang_robot(w.uav.tether_m());
}

}  // namespace nadir
