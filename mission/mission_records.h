// The records a mission produces, as the archive stores them: the mission
// itself, events (transitions, alarms, acknowledgements, decisions,
// overrides), captures, analyses and track samples. Plain data, no behaviour.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace nadir {

// Times: `t_s` is mission time in seconds since the mission started (the
// mission clock, which a test steps by hand); `wall_time_utc` is ISO 8601
// UTC ("2026-12-13T02:21:47.123Z") when the record was made.

struct MissionInfo {
  std::string name;
  std::string operator_name;
  std::string scene;  // scene name or file, or "hardware"
  std::uint64_t seed = 0;
  std::string config_json;    // every parameter the mission ran with
  std::string wall_time_utc;  // start
};

// The broad class of an event, as the log shows it.
enum class EventKind {
  Transition,   // state change
  Alarm,        // a warning or caution raised (or repeated)
  Acknowledge,  // an operator acknowledged an alarm
  Decision,     // an operator decision (start, site choice, confirm, ...)
  Override,     // a guard the operator overrode, with the reason
  Note,         // anything else worth keeping (device lost, resumed, ...)
};

const char* event_kind_name(EventKind kind);

// One row of the events table: a typed event (mission_events.h) as stored.
struct EventRecord {
  double t_s = 0;
  std::string wall_time_utc;
  std::string kind;   // the event kind's stable name ("state_changed"; old archives: "transition")
  std::string state;  // mission state when it happened
  std::string text;   // what the operator was told, in plain words
  std::string data_json;  // structured details, versioned ({"v": 2, ...}; "{}" when none)
};

struct VehiclePoseRecord {
  double east_m = 0, north_m = 0, altitude_m = 0;  // world frame (x east, y north, z up)
  double yaw_deg = 0, roll_deg = 0, pitch_deg = 0;
  double tether_m = 0;
};

struct CaptureRecord {
  int capture_index = 1;  // 1 before the rotation, 2 after
  double t_s = 0;
  std::string wall_time_utc;
  VehiclePoseRecord pose;
  // Where the reference camera sits along the vehicle's right axis (m).
  double reference_camera_right_m = 0;
  std::vector<std::uint8_t> left_png;
  std::vector<std::uint8_t> right_png;
  std::vector<std::uint8_t> cloud_blob;  // binary little-endian PLY
};

struct AnalysisRecord {
  int capture_index = 1;
  double t_s = 0;
  std::string params_json;
  std::string result_json;  // as `nadir-cli analyze --json` writes it
};

// The vehicle as the console showed it, a few times a second.
struct TelemetryRecord {
  double t_s = 0;
  VehiclePoseRecord pose;
  double commanded_yaw_deg = 0;
  bool link_ok = true;
  bool robot_on_ground = false;
  // The link as the vehicle panel showed it.
  std::string mode;  // "GUIDED", "SIMULATED", ...
  bool guided = false, armed = false;
  double heartbeat_age_s = -1, message_rate_hz = 0, loss_percent = 0;
};

// A nadir camera frame, as JPEG, kept a few times a second while tracking.
struct FrameRecord {
  double t_s = 0;
  std::vector<std::uint8_t> jpeg;
};

struct TrackSampleRecord {
  double t_s = 0;
  bool detected = false;
  double range_m = 0;
  double offset_x_m = 0, offset_y_m = 0;           // camera frame, metres
  double north_m = 0, east_m = 0;                  // level, north-aligned frame
  int cell_row = -1, cell_col = -1;                // robot's terrain cell, -1 = unknown
  double command_north_m = 0, command_east_m = 0;  // centering command
  // Compass bearing of the robot's forward axis, from the tag's orientation
  // in the frame (the tag's top edge faces the robot's front); NaN when
  // unknown (not seen, or recorded before schema 4).
  double heading_deg = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace nadir
