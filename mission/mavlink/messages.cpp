// Encoding and decoding by field name: the layout is the message table's.
#include "mission/mavlink/messages.h"

#include "mission/mavlink/mavlink_enums.h"

namespace nadir::mavlink {
namespace {

std::optional<PayloadReader> reader(const Frame& f, std::uint32_t id) {
  if (!f.verified || f.message_id != id) return std::nullopt;
  return PayloadReader(id, f.payload.data(), f.payload.size());
}

template <typename T>
T as(const PayloadReader& r, const char* field) {
  return T(r.get(field));
}

}  // namespace

Payload encode(const Heartbeat& m) {
  PayloadWriter w(kMsgHeartbeat);
  w.set("type", m.type).set("autopilot", m.autopilot).set("base_mode", m.base_mode);
  w.set("custom_mode", m.custom_mode).set("system_status", m.system_status);
  w.set("mavlink_version", m.mavlink_version);
  return w.payload();
}

std::optional<Heartbeat> decode_heartbeat(const Frame& f) {
  const auto r = reader(f, kMsgHeartbeat);
  if (!r) return std::nullopt;
  Heartbeat m;
  m.type = as<std::uint8_t>(*r, "type");
  m.autopilot = as<std::uint8_t>(*r, "autopilot");
  m.base_mode = as<std::uint8_t>(*r, "base_mode");
  m.custom_mode = as<std::uint32_t>(*r, "custom_mode");
  m.system_status = as<std::uint8_t>(*r, "system_status");
  m.mavlink_version = as<std::uint8_t>(*r, "mavlink_version");
  return m;
}

Payload encode(const SysStatus& m) {
  PayloadWriter w(kMsgSysStatus);
  w.set("onboard_control_sensors_present", m.sensors_present);
  w.set("onboard_control_sensors_enabled", m.sensors_enabled);
  w.set("onboard_control_sensors_health", m.sensors_health);
  w.set("load", m.load_permille).set("voltage_battery", m.voltage_mv);
  w.set("current_battery", m.current_ca).set("battery_remaining", m.battery_remaining_percent);
  w.set("drop_rate_comm", m.drop_rate_comm_cpercent).set("errors_comm", m.errors_comm);
  return w.payload();
}

std::optional<SysStatus> decode_sys_status(const Frame& f) {
  const auto r = reader(f, kMsgSysStatus);
  if (!r) return std::nullopt;
  SysStatus m;
  m.sensors_present = as<std::uint32_t>(*r, "onboard_control_sensors_present");
  m.sensors_enabled = as<std::uint32_t>(*r, "onboard_control_sensors_enabled");
  m.sensors_health = as<std::uint32_t>(*r, "onboard_control_sensors_health");
  m.load_permille = as<std::uint16_t>(*r, "load");
  m.voltage_mv = as<std::uint16_t>(*r, "voltage_battery");
  m.current_ca = as<std::int16_t>(*r, "current_battery");
  m.battery_remaining_percent = as<std::int8_t>(*r, "battery_remaining");
  m.drop_rate_comm_cpercent = as<std::uint16_t>(*r, "drop_rate_comm");
  m.errors_comm = as<std::uint16_t>(*r, "errors_comm");
  return m;
}

Payload encode(const Attitude& m) {
  PayloadWriter w(kMsgAttitude);
  w.set("time_boot_ms", m.time_boot_ms).set("roll", m.roll_rad).set("pitch", m.pitch_rad);
  w.set("yaw", m.yaw_rad).set("rollspeed", m.rollspeed_rad_s);
  w.set("pitchspeed", m.pitchspeed_rad_s).set("yawspeed", m.yawspeed_rad_s);
  return w.payload();
}

std::optional<Attitude> decode_attitude(const Frame& f) {
  const auto r = reader(f, kMsgAttitude);
  if (!r) return std::nullopt;
  Attitude m;
  m.time_boot_ms = as<std::uint32_t>(*r, "time_boot_ms");
  m.roll_rad = as<float>(*r, "roll");
  m.pitch_rad = as<float>(*r, "pitch");
  m.yaw_rad = as<float>(*r, "yaw");
  m.rollspeed_rad_s = as<float>(*r, "rollspeed");
  m.pitchspeed_rad_s = as<float>(*r, "pitchspeed");
  m.yawspeed_rad_s = as<float>(*r, "yawspeed");
  return m;
}

Payload encode(const LocalPositionNed& m) {
  PayloadWriter w(kMsgLocalPositionNed);
  w.set("time_boot_ms", m.time_boot_ms).set("x", m.x_m).set("y", m.y_m).set("z", m.z_m);
  w.set("vx", m.vx_m_s).set("vy", m.vy_m_s).set("vz", m.vz_m_s);
  return w.payload();
}

std::optional<LocalPositionNed> decode_local_position_ned(const Frame& f) {
  const auto r = reader(f, kMsgLocalPositionNed);
  if (!r) return std::nullopt;
  LocalPositionNed m;
  m.time_boot_ms = as<std::uint32_t>(*r, "time_boot_ms");
  m.x_m = as<float>(*r, "x");
  m.y_m = as<float>(*r, "y");
  m.z_m = as<float>(*r, "z");
  m.vx_m_s = as<float>(*r, "vx");
  m.vy_m_s = as<float>(*r, "vy");
  m.vz_m_s = as<float>(*r, "vz");
  return m;
}

Payload encode(const GlobalPositionInt& m) {
  PayloadWriter w(kMsgGlobalPositionInt);
  w.set("time_boot_ms", m.time_boot_ms).set("lat", m.lat_e7).set("lon", m.lon_e7);
  w.set("alt", m.alt_mm).set("relative_alt", m.relative_alt_mm);
  w.set("vx", m.vx_cm_s).set("vy", m.vy_cm_s).set("vz", m.vz_cm_s).set("hdg", m.hdg_cdeg);
  return w.payload();
}

std::optional<GlobalPositionInt> decode_global_position_int(const Frame& f) {
  const auto r = reader(f, kMsgGlobalPositionInt);
  if (!r) return std::nullopt;
  GlobalPositionInt m;
  m.time_boot_ms = as<std::uint32_t>(*r, "time_boot_ms");
  m.lat_e7 = as<std::int32_t>(*r, "lat");
  m.lon_e7 = as<std::int32_t>(*r, "lon");
  m.alt_mm = as<std::int32_t>(*r, "alt");
  m.relative_alt_mm = as<std::int32_t>(*r, "relative_alt");
  m.vx_cm_s = as<std::int16_t>(*r, "vx");
  m.vy_cm_s = as<std::int16_t>(*r, "vy");
  m.vz_cm_s = as<std::int16_t>(*r, "vz");
  m.hdg_cdeg = as<std::uint16_t>(*r, "hdg");
  return m;
}

Payload encode(const StatusText& m) {
  PayloadWriter w(kMsgStatustext);
  w.set("severity", m.severity).set_text("text", m.text);
  w.set("id", m.id).set("chunk_seq", m.chunk_seq);
  return w.payload();
}

std::optional<StatusText> decode_statustext(const Frame& f) {
  const auto r = reader(f, kMsgStatustext);
  if (!r) return std::nullopt;
  StatusText m;
  m.severity = as<std::uint8_t>(*r, "severity");
  m.text = r->get_text("text");
  m.id = as<std::uint16_t>(*r, "id");
  m.chunk_seq = as<std::uint8_t>(*r, "chunk_seq");
  return m;
}

Payload encode(const CommandLong& m) {
  PayloadWriter w(kMsgCommandLong);
  w.set("target_system", m.target_system).set("target_component", m.target_component);
  w.set("command", m.command).set("confirmation", m.confirmation);
  static const char* const kParams[] = {"param1", "param2", "param3", "param4",
                                        "param5", "param6", "param7"};
  for (int i = 0; i < 7; ++i) w.set(kParams[i], m.params[i]);
  return w.payload();
}

std::optional<CommandLong> decode_command_long(const Frame& f) {
  const auto r = reader(f, kMsgCommandLong);
  if (!r) return std::nullopt;
  CommandLong m;
  m.target_system = as<std::uint8_t>(*r, "target_system");
  m.target_component = as<std::uint8_t>(*r, "target_component");
  m.command = as<std::uint16_t>(*r, "command");
  m.confirmation = as<std::uint8_t>(*r, "confirmation");
  static const char* const kParams[] = {"param1", "param2", "param3", "param4",
                                        "param5", "param6", "param7"};
  for (int i = 0; i < 7; ++i) m.params[i] = as<float>(*r, kParams[i]);
  return m;
}

Payload encode(const CommandAck& m) {
  PayloadWriter w(kMsgCommandAck);
  w.set("command", m.command).set("result", m.result).set("progress", m.progress);
  w.set("result_param2", m.result_param2).set("target_system", m.target_system);
  w.set("target_component", m.target_component);
  return w.payload();
}

std::optional<CommandAck> decode_command_ack(const Frame& f) {
  const auto r = reader(f, kMsgCommandAck);
  if (!r) return std::nullopt;
  CommandAck m;
  m.command = as<std::uint16_t>(*r, "command");
  m.result = as<std::uint8_t>(*r, "result");
  m.progress = as<std::uint8_t>(*r, "progress");
  m.result_param2 = as<std::int32_t>(*r, "result_param2");
  m.target_system = as<std::uint8_t>(*r, "target_system");
  m.target_component = as<std::uint8_t>(*r, "target_component");
  return m;
}

Payload encode(const SetPositionTargetLocalNed& m) {
  PayloadWriter w(kMsgSetPositionTargetLocalNed);
  w.set("time_boot_ms", m.time_boot_ms).set("target_system", m.target_system);
  w.set("target_component", m.target_component).set("coordinate_frame", m.coordinate_frame);
  w.set("type_mask", m.type_mask).set("x", m.x_m).set("y", m.y_m).set("z", m.z_m);
  w.set("vx", m.vx_m_s).set("vy", m.vy_m_s).set("vz", m.vz_m_s);
  w.set("afx", m.afx).set("afy", m.afy).set("afz", m.afz);
  w.set("yaw", m.yaw_rad).set("yaw_rate", m.yaw_rate_rad_s);
  return w.payload();
}

std::optional<SetPositionTargetLocalNed> decode_set_position_target_local_ned(const Frame& f) {
  const auto r = reader(f, kMsgSetPositionTargetLocalNed);
  if (!r) return std::nullopt;
  SetPositionTargetLocalNed m;
  m.time_boot_ms = as<std::uint32_t>(*r, "time_boot_ms");
  m.target_system = as<std::uint8_t>(*r, "target_system");
  m.target_component = as<std::uint8_t>(*r, "target_component");
  m.coordinate_frame = as<std::uint8_t>(*r, "coordinate_frame");
  m.type_mask = as<std::uint16_t>(*r, "type_mask");
  m.x_m = as<float>(*r, "x");
  m.y_m = as<float>(*r, "y");
  m.z_m = as<float>(*r, "z");
  m.vx_m_s = as<float>(*r, "vx");
  m.vy_m_s = as<float>(*r, "vy");
  m.vz_m_s = as<float>(*r, "vz");
  m.afx = as<float>(*r, "afx");
  m.afy = as<float>(*r, "afy");
  m.afz = as<float>(*r, "afz");
  m.yaw_rad = as<float>(*r, "yaw");
  m.yaw_rate_rad_s = as<float>(*r, "yaw_rate");
  return m;
}

Payload encode(const WinchStatus& m) {
  PayloadWriter w(kMsgWinchStatus);
  w.set_u64("time_usec", m.time_usec).set("line_length", m.line_length_m);
  w.set("speed", m.speed_m_s).set("tension", m.tension_kg).set("voltage", m.voltage_v);
  w.set("current", m.current_a).set("temperature", m.temperature_c).set("status", m.status);
  return w.payload();
}

std::optional<WinchStatus> decode_winch_status(const Frame& f) {
  const auto r = reader(f, kMsgWinchStatus);
  if (!r) return std::nullopt;
  WinchStatus m;
  m.time_usec = r->get_u64("time_usec");
  m.line_length_m = as<float>(*r, "line_length");
  m.speed_m_s = as<float>(*r, "speed");
  m.tension_kg = as<float>(*r, "tension");
  m.voltage_v = as<float>(*r, "voltage");
  m.current_a = as<float>(*r, "current");
  m.temperature_c = as<std::int16_t>(*r, "temperature");
  m.status = as<std::uint32_t>(*r, "status");
  return m;
}

Payload encode(const NamedValueFloat& m) {
  PayloadWriter w(kMsgNamedValueFloat);
  w.set("time_boot_ms", m.time_boot_ms).set_text("name", m.name).set("value", m.value);
  return w.payload();
}

std::optional<NamedValueFloat> decode_named_value_float(const Frame& f) {
  const auto r = reader(f, kMsgNamedValueFloat);
  if (!r) return std::nullopt;
  NamedValueFloat m;
  m.time_boot_ms = as<std::uint32_t>(*r, "time_boot_ms");
  m.name = r->get_text("name");
  m.value = as<float>(*r, "value");
  return m;
}

Payload encode(const DebugVect& m) {
  PayloadWriter w(kMsgDebugVect);
  w.set_text("name", m.name).set_u64("time_usec", m.time_usec);
  w.set("x", m.x).set("y", m.y).set("z", m.z);
  return w.payload();
}

std::optional<DebugVect> decode_debug_vect(const Frame& f) {
  const auto r = reader(f, kMsgDebugVect);
  if (!r) return std::nullopt;
  DebugVect m;
  m.name = r->get_text("name");
  m.time_usec = r->get_u64("time_usec");
  m.x = as<float>(*r, "x");
  m.y = as<float>(*r, "y");
  m.z = as<float>(*r, "z");
  return m;
}

Payload encode(const DebugFloatArray& m) {
  PayloadWriter w(kMsgDebugFloatArray);
  w.set_u64("time_usec", m.time_usec).set_text("name", m.name).set("array_id", m.array_id);
  for (std::size_t i = 0; i < m.data.size(); ++i) w.set_element("data", i, m.data[i]);
  return w.payload();
}

std::optional<DebugFloatArray> decode_debug_float_array(const Frame& f) {
  const auto r = reader(f, kMsgDebugFloatArray);
  if (!r) return std::nullopt;
  DebugFloatArray m;
  m.time_usec = r->get_u64("time_usec");
  m.name = r->get_text("name");
  m.array_id = as<std::uint16_t>(*r, "array_id");
  for (std::size_t i = 0; i < m.data.size(); ++i) m.data[i] = float(r->get_element("data", i));
  return m;
}

Payload encode(const ManualControl& m) {
  PayloadWriter w(kMsgManualControl);
  w.set("target", m.target).set("x", m.x).set("y", m.y).set("z", m.z).set("r", m.r);
  w.set("buttons", m.buttons);
  return w.payload();
}

std::optional<ManualControl> decode_manual_control(const Frame& f) {
  const auto r = reader(f, kMsgManualControl);
  if (!r) return std::nullopt;
  ManualControl m;
  m.target = as<std::uint8_t>(*r, "target");
  m.x = as<std::int16_t>(*r, "x");
  m.y = as<std::int16_t>(*r, "y");
  m.z = as<std::int16_t>(*r, "z");
  m.r = as<std::int16_t>(*r, "r");
  m.buttons = as<std::uint16_t>(*r, "buttons");
  return m;
}

const char* mav_result_name(int result) {
  switch (result) {
    case kResultAccepted:
      return "ACCEPTED";
    case kResultTemporarilyRejected:
      return "TEMPORARILY_REJECTED";
    case kResultDenied:
      return "DENIED";
    case kResultUnsupported:
      return "UNSUPPORTED";
    case kResultFailed:
      return "FAILED";
    case kResultInProgress:
      return "IN_PROGRESS";
    case kResultCancelled:
      return "CANCELLED";
  }
  return "UNKNOWN";
}

}  // namespace nadir::mavlink
