// SimAutopilot: the simulated UAV, winch and robot answering MAVLink like an
// ArduPilot copter (type quadrotor, autopilot ArduPilot, custom modes
// GUIDED/LOITER/...): heartbeat at 1 Hz, ATTITUDE, LOCAL_POSITION_NED,
// GLOBAL_POSITION_INT and WINCH_STATUS at the telemetry rate, SYS_STATUS at
// 1 Hz, STATUSTEXT on events, COMMAND_ACK for CONDITION_YAW and DO_WINCH,
// SET_POSITION_TARGET_LOCAL_NED in GUIDED. Plus, simulator only, the robot's
// pose (SIM_ROBOT) and its drive (MANUAL_CONTROL to the robot's system id).
// No I/O: `nadir-cli sim-vehicle` puts it on a socket and a clock.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "mission/mavlink/frame.h"
#include "mission/mavlink/messages.h"
#include "mission/mavlink/parser.h"
#include "mission/sim/sim_vehicle.h"

namespace nadir {

struct SimAutopilotOptions {
  std::uint8_t sysid = 1, compid = 1;
  std::string mode = "GUIDED";  // an ArduPilot Copter mode name
  double telemetry_hz = 20;
  double global_position_hz = 5;
  // Tests: the world advances only when the ground station asks (SIM_STEP),
  // so a mission over the socket steps it as the in-process one does.
  bool lockstep = false;
};

// ArduPilot Copter custom_mode for a mode name (GUIDED, LOITER, ...).
Expected<std::uint32_t> copter_mode_number(const std::string& name);

class SimAutopilot {
 public:
  SimAutopilot(sim::World world, SimAutopilotOptions options);

  // A datagram from the ground station. now_s: the wall clock (rates).
  void on_datagram(const std::uint8_t* data, std::size_t size, double now_s);
  // Advances the simulated world by dt of simulated time (not in lockstep:
  // then the ground station's SIM_STEP requests do).
  void step(double dt_s);
  // Telemetry that is due: one datagram per call at most.
  void tick(double now_s);
  std::vector<std::vector<std::uint8_t>> take_outgoing();
  // What happened, for the console of sim-vehicle (one line each).
  std::vector<std::string> take_log();

  void set_mode(std::uint32_t custom_mode);
  SimVehicle& vehicle() { return vehicle_; }
  double sim_time_s() const;
  const mavlink::ParserStats& parser_stats() const { return parser_.stats(); }
  bool gcs_seen() const { return last_gcs_heartbeat_s_ >= 0; }

 private:
  void on_frame(const mavlink::Frame& f, double now_s);
  void on_command(const mavlink::CommandLong& c);
  void on_position_target(const mavlink::SetPositionTargetLocalNed& t);
  void ack(std::uint16_t command, std::uint8_t result);
  void text(std::uint8_t severity, const std::string& message);
  void add(const mavlink::Payload& p);
  void append_telemetry(double now_s);
  void watch_robot();
  void step_to(double time_s, double now_s);
  void advance(double dt_s);
  bool guided() const;

  SharedWorld shared_;
  SimVehicle vehicle_;
  SimAutopilotOptions options_;
  std::uint32_t custom_mode_ = 4;
  mavlink::FrameEncoder encoder_;
  mavlink::Parser parser_;
  std::vector<std::uint8_t> pending_;  // frames for the next datagram
  std::vector<std::vector<std::uint8_t>> outgoing_;
  std::vector<std::string> log_;
  std::uint8_t gcs_sysid_ = 0, gcs_compid_ = 0;
  double last_gcs_heartbeat_s_ = -1;
  double next_heartbeat_s_ = 0, next_telemetry_s_ = 0, next_global_s_ = 0;
  sim::RobotState robot_state_ = sim::RobotState::kStowed;
  VehiclePoseRecord last_pose_;
  double last_pose_time_s_ = -1;
};

}  // namespace nadir
