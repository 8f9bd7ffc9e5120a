// GroundLink: the ground station's side of the MAVLink conversation with
// one vehicle, without any I/O or threads (time comes in as now_s): it
// decodes telemetry into the VehicleState, sends heartbeats at 1 Hz and
// declares the link lost after 3 s without the vehicle's, sends commands
// (COMMAND_LONG, retried until acknowledged or timed out), streams position
// targets, and pays the tether out in short leases so that a lost link
// stops the winch by itself. Every command, answer and timeout becomes a
// VehicleLinkEvent. MavlinkVehicleLink runs it on a socket.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mission/mavlink/frame.h"
#include "mission/mavlink/link_quality_meter.h"
#include "mission/mavlink/messages.h"
#include "mission/mavlink/parser.h"
#include "mission/mavlink/sim_robot_report.h"
#include "mission/vehicle_link.h"

namespace nadir::mavlink {

struct GroundLinkOptions {
  std::uint8_t sysid = 255;   // as QGroundControl identifies itself
  std::uint8_t compid = 190;  // MAV_COMP_ID_MISSIONPLANNER
  double heartbeat_period_s = 1.0;
  double link_timeout_s = 3.0;        // no vehicle heartbeat this long: link lost
  double command_timeout_s = 1.0;     // wait this long for a COMMAND_ACK...
  int command_retries = 3;            // ...then send again, this many times
  double in_progress_timeout_s = 10;  // after an IN_PROGRESS answer
  // Lowering pays out this much line per command, renewed while the link is
  // alive: without a link the winch stops within one lease.
  double winch_lease_m = 0.5;
  double winch_rate_m_s = 0.25;
  // Line out and tension below this: the robot rests on the ground.
  double touchdown_tension_kg = 1.0;
  double touchdown_min_line_m = 0.1;
  double position_stream_hz = 2;   // position targets are repeated (PX4 offboard needs it)
  double move_event_min_m = 0.05;  // centering moves smaller than this are not events
};

class GroundLink {
 public:
  explicit GroundLink(GroundLinkOptions options = {});

  void on_datagram(const std::uint8_t* data, std::size_t size, double now_s);
  // Heartbeats, retries, timeouts, link loss, winch leases, position stream.
  void tick(double now_s);
  // The datagrams to send, oldest first.
  std::vector<std::vector<std::uint8_t>> take_outgoing();

  // The mission's commands: refused (with an event) unless link_usable().
  void command_yaw(double yaw_deg, double now_s);
  void command_lower(bool lower, double now_s);
  void command_retract(double now_s);
  void command_offset(double north_m, double east_m, double now_s);
  void command_position(double north_m, double east_m, double now_s);
  // Simulator only: the simulated robot's drive, and (lockstep) advancing
  // the simulated world to a time of its clock.
  void drive_sim_robot(double forward_m_s, double turn_deg_s);
  void request_sim_step(double vehicle_time_s);

  VehicleState state(double now_s) const;
  std::optional<SimRobotReport> sim_robot() const { return sim_robot_; }
  std::optional<GlobalPositionInt> global_position() const { return global_; }
  std::vector<VehicleLinkEvent> take_events();
  const ParserStats& parser_stats() const { return parser_.stats(); }
  void set_endpoint_text(std::string text) { endpoint_ = std::move(text); }

 private:
  struct Pending {
    VehicleCommand what = VehicleCommand::Yaw;
    CommandLong message;
    std::string text;
    int attempts = 0;
    double deadline_s = 0;
    bool in_progress = false;
  };

  void on_frame(const Frame& f, double now_s);
  void on_heartbeat(const Frame& f, const Heartbeat& h, double now_s);
  void on_winch_status(const WinchStatus& w);
  void on_ack(const CommandAck& ack, double now_s);
  void check_link(double now_s);
  void send(const Payload& p);
  void send_command(VehicleCommand what, std::uint16_t command, const std::array<float, 7>& params,
                    const std::string& text, double now_s);
  void resend_due(double now_s);
  void renew_lease(double now_s);
  void stream_position(double now_s);
  void send_position_target();
  bool refuse_unless_usable(VehicleCommand what, const std::string& text, double now_s);
  void event(LinkEventKind kind, const std::string& text, double now_s, bool warning,
             std::optional<VehicleCommand> what = std::nullopt, int attempts = 0,
             std::string result = "", std::string data_json = "{}");
  std::string describe_vehicle() const;

  GroundLinkOptions options_;
  FrameEncoder encoder_;
  Parser parser_;
  LinkQualityMeter meter_;
  std::vector<std::vector<std::uint8_t>> outgoing_;
  std::vector<VehicleLinkEvent> events_;
  std::string endpoint_;

  // The vehicle: the first autopilot heard.
  std::uint8_t vehicle_sysid_ = 0, vehicle_compid_ = 0;
  std::optional<Heartbeat> heartbeat_;
  double last_heartbeat_s_ = -1;
  bool alive_ = false;
  double lost_since_s_ = -1;
  double next_heartbeat_s_ = 0;

  // What it reported.
  VehiclePoseRecord pose_;
  bool have_position_ = false;
  double line_length_m_ = 0, tension_kg_ = 0;
  bool have_winch_ = false;
  double commanded_yaw_deg_ = 0;
  double vehicle_time_s_ = 0;
  std::optional<GlobalPositionInt> global_;
  std::optional<SimRobotReport> sim_robot_;

  // Commands in flight, by MAV_CMD id (one at a time each, as the protocol has it).
  std::map<std::uint16_t, Pending> pending_;
  bool lowering_ = false;
  double lease_end_m_ = 0;  // line length the last lease pays out to
  bool target_active_ = false;
  double target_north_m_ = 0, target_east_m_ = 0, target_altitude_m_ = 0;
  double next_target_s_ = 0;
};

// ArduPilot Copter / PX4 / generic: the mode's name and whether it takes
// guided commands.
std::string flight_mode_name(const Heartbeat& h);
bool flight_mode_guided(const Heartbeat& h);

}  // namespace nadir::mavlink
