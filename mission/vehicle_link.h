// VehicleLink: the mission's boundary to the UAV, its winch and the robot on
// the tether. The in-process simulator implements it (mission/sim), and so
// does the MAVLink 2 link to an autopilot (mission/mavlink).
// Every command a link sends, its acknowledgement or timeout, and the link's
// losses and returns come back as VehicleLinkEvents for the mission's record.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mission/mission_records.h"

namespace nadir {

// How well the link carries the vehicle's messages. In-process simulation
// reports a perfect link.
struct LinkQuality {
  bool heartbeat_seen = false;  // a heartbeat has ever arrived
  double heartbeat_age_s = -1;  // since the last one; -1 = never
  double message_rate_hz = 0;   // messages received per second, recent
  double loss_percent = 0;      // from gaps in the sender's sequence numbers
  std::uint64_t received = 0;   // messages decoded
  std::uint64_t lost = 0;       // messages missing from the sequence
  std::uint64_t dropped = 0;    // frames rejected (checksum, unknown id, truncated)
  bool guided = false;          // the vehicle accepts commands from this console
  bool armed = false;
  std::string mode;      // "GUIDED", "LOITER", ... ("" before a heartbeat)
  std::string endpoint;  // "in-process" or the UDP address
};

struct VehicleState {
  VehiclePoseRecord pose;        // altitude, yaw, attitude, tether length
  double commanded_yaw_deg = 0;  // the last yaw command
  bool link_ok = true;           // a live link: heartbeats arrive (in-process: always)
  bool robot_on_ground = false;  // touch-down reported by the tether tension
  // The vehicle's own clock when it reported this (its boot time, s; in
  // process: the simulated time). A mission flown over a link can run on it.
  double time_s = 0;
  LinkQuality link;
};

// Commands are accepted and the vehicle can be trusted to report them: the
// link is alive and the vehicle is armed in a mode that takes this console's
// commands. The mission must not lower, move or yaw the vehicle otherwise.
//
// What a mission flying over a link must do (the in-process simulator never
// loses its link, so nothing here changes an in-process mission):
//  - Record take_link_events() on every update: a warning event as an alarm
//    (key "link:<kind>"), the others as notes, with their data_json.
//  - Before a step commands the vehicle (Rotate's yaw, Lower's move and
//    winch, Track's centering), require link_usable(); otherwise do not
//    command, show link_unusable_reason() and hold the step.
//  - While !state().link_ok: hold. Do not advance Lower on robot_on_ground
//    or Rotate on the yaw (the state is stale), do not count the step's
//    timeouts, do not start captures (their pose would be stale). Resume
//    when link_ok returns; a lowering in progress resumes by itself (the
//    link keeps the request; the winch stopped within one lease).
//  - On a ModeChanged warning (the vehicle left GUIDED) during Lower: the
//    lowering was cancelled; ask the operator to confirm, then call
//    command_lower(true) again once link_usable().
//  - Refuse to start Lower without link_usable() (the site move and the
//    first lease would be refused anyway, but the operator must be told
//    before, not after).
bool link_usable(const VehicleState& state);
// Why not, in plain words ("" when usable).
std::string link_unusable_reason(const VehicleState& state);
// The telemetry row the archive keeps of a state.
TelemetryRecord telemetry_record(double t_s, const VehicleState& state);

enum class VehicleCommand { Yaw, WinchLower, WinchStop, WinchRetract, Move };
const char* vehicle_command_name(VehicleCommand command);

enum class LinkEventKind {
  Sent,      // a command went out (with its parameters)
  Accepted,  // the vehicle acknowledged it (MAV_RESULT_ACCEPTED)
  Rejected,  // the vehicle answered with another result (denied, failed, ...)
  TimedOut,  // no answer after every retry
  Refused,   // not sent: no live link, or the vehicle is not in a guided mode
  LinkLost,  // no heartbeat for the link's timeout
  LinkRegained,
  ModeChanged,  // the vehicle's flight mode changed (guided or not)
  VehicleText,  // the vehicle's own STATUSTEXT message
};
const char* link_event_kind_name(LinkEventKind kind);

// One entry for the mission's archive. Plain data.
struct VehicleLinkEvent {
  double t_s = 0;  // the link's own monotonic clock, seconds
  LinkEventKind kind = LinkEventKind::Sent;
  bool has_command = false;
  VehicleCommand command = VehicleCommand::Yaw;
  int attempts = 0;              // transmissions so far (Sent, Accepted, Rejected, TimedOut)
  std::string result;            // "ACCEPTED", "DENIED", ... for Accepted/Rejected
  std::string text;              // what the operator is told
  std::string data_json = "{}";  // parameters, result, link figures
  // The operator must be warned (the mission raises an alarm), rather than
  // told (a note): rejections, timeouts, refusals, link loss, leaving GUIDED.
  bool warning = false;
};

class VehicleLink {
 public:
  virtual ~VehicleLink() = default;
  // Never blocks (a snapshot of what the vehicle last reported).
  virtual VehicleState state() const = 0;
  virtual void command_yaw(double yaw_deg) = 0;
  // Pays the tether out until the robot touches down (or stops it: false).
  virtual void command_lower(bool lower) = 0;
  // Reels the whole tether back in (lifting the robot, if it is on it).
  virtual void command_retract() = 0;
  // Horizontal correction that keeps the robot below the UAV (metres).
  virtual void command_centering(double north_m, double east_m) = 0;
  // Moves to a horizontal position in the world frame (the site, a point of a
  // search pattern), keeping the altitude.
  virtual void command_move_to(double north_m, double east_m) {
    const VehiclePoseRecord p = state().pose;
    command_centering(north_m - p.north_m, east_m - p.east_m);
  }
  // Advances a simulated vehicle by dt; a real vehicle ignores it.
  virtual void step(double dt_s) = 0;
  // The events since the last call, oldest first (for the mission's record).
  virtual std::vector<VehicleLinkEvent> take_link_events() { return {}; }
};

}  // namespace nadir
