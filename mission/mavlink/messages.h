// The messages this console and the simulated vehicle exchange, as plain
// structs in SI-ish units as the specification defines them, with their
// encoding to a payload and decoding from a received frame (through the
// message table). DEBUG_FLOAT_ARRAY "SIM_ROBOT" and MANUAL_CONTROL to the
// robot's system id are simulator-only (see SimRobotReport).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "mission/mavlink/frame.h"

namespace nadir::mavlink {

struct Heartbeat {
  std::uint8_t type = 0, autopilot = 0, base_mode = 0, system_status = 0;
  std::uint32_t custom_mode = 0;
  std::uint8_t mavlink_version = 3;
};

struct SysStatus {
  std::uint32_t sensors_present = 0, sensors_enabled = 0, sensors_health = 0;
  std::uint16_t load_permille = 0;  // "load": 0..1000
  std::uint16_t voltage_mv = 0;     // UINT16_MAX: unknown
  std::int16_t current_ca = -1;     // centiamperes, -1 unknown
  std::int8_t battery_remaining_percent = -1;
  std::uint16_t drop_rate_comm_cpercent = 0;
  std::uint16_t errors_comm = 0;
};

struct Attitude {
  std::uint32_t time_boot_ms = 0;
  float roll_rad = 0, pitch_rad = 0, yaw_rad = 0;
  float rollspeed_rad_s = 0, pitchspeed_rad_s = 0, yawspeed_rad_s = 0;
};

struct LocalPositionNed {
  std::uint32_t time_boot_ms = 0;
  float x_m = 0, y_m = 0, z_m = 0;  // north, east, down
  float vx_m_s = 0, vy_m_s = 0, vz_m_s = 0;
};

struct GlobalPositionInt {
  std::uint32_t time_boot_ms = 0;
  std::int32_t lat_e7 = 0, lon_e7 = 0;
  std::int32_t alt_mm = 0, relative_alt_mm = 0;
  std::int16_t vx_cm_s = 0, vy_cm_s = 0, vz_cm_s = 0;
  std::uint16_t hdg_cdeg = 65535;  // UINT16_MAX: unknown
};

struct StatusText {
  std::uint8_t severity = 6;
  std::string text;  // up to 50 characters
  std::uint16_t id = 0;
  std::uint8_t chunk_seq = 0;
};

struct CommandLong {
  std::uint8_t target_system = 0, target_component = 0;
  std::uint16_t command = 0;
  std::uint8_t confirmation = 0;  // 0 first, then +1 for each retransmission
  std::array<float, 7> params{};
};

struct CommandAck {
  std::uint16_t command = 0;
  std::uint8_t result = 0;
  std::uint8_t progress = 0;
  std::int32_t result_param2 = 0;
  std::uint8_t target_system = 0, target_component = 0;
};

struct SetPositionTargetLocalNed {
  std::uint32_t time_boot_ms = 0;
  std::uint8_t target_system = 0, target_component = 0;
  std::uint8_t coordinate_frame = 1;  // MAV_FRAME_LOCAL_NED
  std::uint16_t type_mask = 0;
  float x_m = 0, y_m = 0, z_m = 0;
  float vx_m_s = 0, vy_m_s = 0, vz_m_s = 0;
  float afx = 0, afy = 0, afz = 0;
  float yaw_rad = 0, yaw_rate_rad_s = 0;
};

struct WinchStatus {
  std::uint64_t time_usec = 0;
  float line_length_m = 0, speed_m_s = 0, tension_kg = 0;
  float voltage_v = 0, current_a = 0;
  std::int16_t temperature_c = 0;
  std::uint32_t status = 0;  // MAV_WINCH_STATUS_FLAG
};

struct NamedValueFloat {
  std::uint32_t time_boot_ms = 0;
  std::string name;  // up to 10 characters
  float value = 0;
};

struct DebugVect {
  std::uint64_t time_usec = 0;
  std::string name;
  float x = 0, y = 0, z = 0;
};

struct DebugFloatArray {
  std::uint64_t time_usec = 0;
  std::string name;
  std::uint16_t array_id = 0;
  std::array<float, 58> data{};
};

struct ManualControl {
  std::uint8_t target = 0;
  std::int16_t x = 0, y = 0, z = 0, r = 0;  // -1000..1000 (z: 0..1000 on some vehicles)
  std::uint16_t buttons = 0;
};

Payload encode(const Heartbeat& m);
Payload encode(const SysStatus& m);
Payload encode(const Attitude& m);
Payload encode(const LocalPositionNed& m);
Payload encode(const GlobalPositionInt& m);
Payload encode(const StatusText& m);
Payload encode(const CommandLong& m);
Payload encode(const CommandAck& m);
Payload encode(const SetPositionTargetLocalNed& m);
Payload encode(const WinchStatus& m);
Payload encode(const NamedValueFloat& m);
Payload encode(const DebugVect& m);
Payload encode(const DebugFloatArray& m);
Payload encode(const ManualControl& m);

// Each returns nullopt unless the frame is a verified frame of that message.
std::optional<Heartbeat> decode_heartbeat(const Frame& f);
std::optional<SysStatus> decode_sys_status(const Frame& f);
std::optional<Attitude> decode_attitude(const Frame& f);
std::optional<LocalPositionNed> decode_local_position_ned(const Frame& f);
std::optional<GlobalPositionInt> decode_global_position_int(const Frame& f);
std::optional<StatusText> decode_statustext(const Frame& f);
std::optional<CommandLong> decode_command_long(const Frame& f);
std::optional<CommandAck> decode_command_ack(const Frame& f);
std::optional<SetPositionTargetLocalNed> decode_set_position_target_local_ned(const Frame& f);
std::optional<WinchStatus> decode_winch_status(const Frame& f);
std::optional<NamedValueFloat> decode_named_value_float(const Frame& f);
std::optional<DebugVect> decode_debug_vect(const Frame& f);
std::optional<DebugFloatArray> decode_debug_float_array(const Frame& f);
std::optional<ManualControl> decode_manual_control(const Frame& f);

}  // namespace nadir::mavlink
