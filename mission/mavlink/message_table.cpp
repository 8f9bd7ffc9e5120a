// The definitions, transcribed from the MAVLink common message set
// (message_definitions/v1.0/common.xml) in XML order; CRC_EXTRA as published
// in the generated MAVLINK_MESSAGE_CRCS. The test recomputes each CRC_EXTRA
// from these fields, so a wrong name, type, order or array length fails.
#include "mission/mavlink/message_table.h"

#include <algorithm>

#include "mission/mavlink/mavlink_crc.h"

namespace nadir::mavlink {
namespace {

using T = FieldType;

FieldDef ext(FieldDef f) {
  f.extension = true;
  return f;
}

MessageDef def(std::uint32_t id, const char* name, std::uint8_t crc_extra,
               std::vector<FieldDef> fields) {
  MessageDef m;
  m.id = id;
  m.name = name;
  m.crc_extra = crc_extra;
  m.fields = std::move(fields);
  return m;
}

MessageDef with_layout(MessageDef m) {
  std::vector<FieldDef> base, extensions;
  for (const FieldDef& f : m.fields) (f.extension ? extensions : base).push_back(f);
  // Largest element type first; equal sizes keep their XML order.
  std::stable_sort(base.begin(), base.end(), [](const FieldDef& a, const FieldDef& b) {
    return field_type_size(a.type) > field_type_size(b.type);
  });
  std::size_t offset = 0;
  auto place = [&](const FieldDef& f) {
    const std::size_t size = field_type_size(f.type) * std::max<std::size_t>(1, f.array_length);
    m.wire.push_back({f, offset, size});
    offset += size;
  };
  for (const FieldDef& f : base) place(f);
  m.base_length = offset;
  for (const FieldDef& f : extensions) place(f);  // XML order, unsorted
  m.max_length = offset;
  return m;
}

std::vector<MessageDef> build_table() {
  std::vector<MessageDef> t;
  t.push_back(def(kMsgHeartbeat, "HEARTBEAT", 50,
                  {{"type", T::U8},
                   {"autopilot", T::U8},
                   {"base_mode", T::U8},
                   {"custom_mode", T::U32},
                   {"system_status", T::U8},
                   // uint8_t_mavlink_version in the XML: a uint8_t the protocol fills in.
                   {"mavlink_version", T::U8}}));
  t.push_back(def(kMsgSysStatus, "SYS_STATUS", 124,
                  {{"onboard_control_sensors_present", T::U32},
                   {"onboard_control_sensors_enabled", T::U32},
                   {"onboard_control_sensors_health", T::U32},
                   {"load", T::U16},
                   {"voltage_battery", T::U16},
                   {"current_battery", T::I16},
                   {"battery_remaining", T::I8},
                   {"drop_rate_comm", T::U16},
                   {"errors_comm", T::U16},
                   {"errors_count1", T::U16},
                   {"errors_count2", T::U16},
                   {"errors_count3", T::U16},
                   {"errors_count4", T::U16},
                   ext({"onboard_control_sensors_present_extended", T::U32}),
                   ext({"onboard_control_sensors_enabled_extended", T::U32}),
                   ext({"onboard_control_sensors_health_extended", T::U32})}));
  t.push_back(def(kMsgAttitude, "ATTITUDE", 39,
                  {{"time_boot_ms", T::U32},
                   {"roll", T::F32},
                   {"pitch", T::F32},
                   {"yaw", T::F32},
                   {"rollspeed", T::F32},
                   {"pitchspeed", T::F32},
                   {"yawspeed", T::F32}}));
  t.push_back(def(kMsgLocalPositionNed, "LOCAL_POSITION_NED", 185,
                  {{"time_boot_ms", T::U32},
                   {"x", T::F32},
                   {"y", T::F32},
                   {"z", T::F32},
                   {"vx", T::F32},
                   {"vy", T::F32},
                   {"vz", T::F32}}));
  t.push_back(def(kMsgGlobalPositionInt, "GLOBAL_POSITION_INT", 104,
                  {{"time_boot_ms", T::U32},
                   {"lat", T::I32},
                   {"lon", T::I32},
                   {"alt", T::I32},
                   {"relative_alt", T::I32},
                   {"vx", T::I16},
                   {"vy", T::I16},
                   {"vz", T::I16},
                   {"hdg", T::U16}}));
  t.push_back(def(kMsgManualControl, "MANUAL_CONTROL", 243,
                  {{"target", T::U8},
                   {"x", T::I16},
                   {"y", T::I16},
                   {"z", T::I16},
                   {"r", T::I16},
                   {"buttons", T::U16},
                   ext({"buttons2", T::U16}),
                   ext({"enabled_extensions", T::U8}),
                   ext({"s", T::I16}),
                   ext({"t", T::I16}),
                   ext({"aux1", T::I16}),
                   ext({"aux2", T::I16}),
                   ext({"aux3", T::I16}),
                   ext({"aux4", T::I16}),
                   ext({"aux5", T::I16}),
                   ext({"aux6", T::I16})}));
  t.push_back(def(kMsgCommandLong, "COMMAND_LONG", 152,
                  {{"target_system", T::U8},
                   {"target_component", T::U8},
                   {"command", T::U16},
                   {"confirmation", T::U8},
                   {"param1", T::F32},
                   {"param2", T::F32},
                   {"param3", T::F32},
                   {"param4", T::F32},
                   {"param5", T::F32},
                   {"param6", T::F32},
                   {"param7", T::F32}}));
  t.push_back(def(kMsgCommandAck, "COMMAND_ACK", 143,
                  {{"command", T::U16},
                   {"result", T::U8},
                   ext({"progress", T::U8}),
                   ext({"result_param2", T::I32}),
                   ext({"target_system", T::U8}),
                   ext({"target_component", T::U8})}));
  t.push_back(def(kMsgSetPositionTargetLocalNed, "SET_POSITION_TARGET_LOCAL_NED", 143,
                  {{"time_boot_ms", T::U32},
                   {"target_system", T::U8},
                   {"target_component", T::U8},
                   {"coordinate_frame", T::U8},
                   {"type_mask", T::U16},
                   {"x", T::F32},
                   {"y", T::F32},
                   {"z", T::F32},
                   {"vx", T::F32},
                   {"vy", T::F32},
                   {"vz", T::F32},
                   {"afx", T::F32},
                   {"afy", T::F32},
                   {"afz", T::F32},
                   {"yaw", T::F32},
                   {"yaw_rate", T::F32}}));
  t.push_back(def(
      kMsgDebugVect, "DEBUG_VECT", 49,
      {{"name", T::Char, 10}, {"time_usec", T::U64}, {"x", T::F32}, {"y", T::F32}, {"z", T::F32}}));
  t.push_back(def(kMsgNamedValueFloat, "NAMED_VALUE_FLOAT", 170,
                  {{"time_boot_ms", T::U32}, {"name", T::Char, 10}, {"value", T::F32}}));
  t.push_back(def(kMsgStatustext, "STATUSTEXT", 83,
                  {{"severity", T::U8},
                   {"text", T::Char, 50},
                   ext({"id", T::U16}),
                   ext({"chunk_seq", T::U8})}));
  t.push_back(def(kMsgDebugFloatArray, "DEBUG_FLOAT_ARRAY", 232,
                  {{"time_usec", T::U64},
                   {"name", T::Char, 10},
                   {"array_id", T::U16},
                   ext({"data", T::F32, 58})}));
  t.push_back(def(kMsgWinchStatus, "WINCH_STATUS", 117,
                  {{"time_usec", T::U64},
                   {"line_length", T::F32},
                   {"speed", T::F32},
                   {"tension", T::F32},
                   {"voltage", T::F32},
                   {"current", T::F32},
                   {"temperature", T::I16},
                   {"status", T::U32}}));
  for (MessageDef& m : t) m = with_layout(std::move(m));
  return t;
}

}  // namespace

std::size_t field_type_size(FieldType type) {
  switch (type) {
    case T::U8:
    case T::I8:
    case T::Char:
      return 1;
    case T::U16:
    case T::I16:
      return 2;
    case T::U32:
    case T::I32:
    case T::F32:
      return 4;
    case T::U64:
    case T::I64:
    case T::F64:
      return 8;
  }
  return 1;
}

const char* field_type_name(FieldType type) {
  switch (type) {
    case T::U8:
      return "uint8_t";
    case T::I8:
      return "int8_t";
    case T::U16:
      return "uint16_t";
    case T::I16:
      return "int16_t";
    case T::U32:
      return "uint32_t";
    case T::I32:
      return "int32_t";
    case T::U64:
      return "uint64_t";
    case T::I64:
      return "int64_t";
    case T::F32:
      return "float";
    case T::F64:
      return "double";
    case T::Char:
      return "char";
  }
  return "?";
}

const std::vector<MessageDef>& message_table() {
  static const std::vector<MessageDef> table = build_table();
  return table;
}

const MessageDef* find_message(std::uint32_t id) {
  for (const MessageDef& m : message_table())
    if (m.id == id) return &m;
  return nullptr;
}

const WireField* find_field(const MessageDef& message, std::string_view name) {
  for (const WireField& f : message.wire)
    if (name == f.def.name) return &f;
  return nullptr;
}

std::uint8_t compute_crc_extra(const MessageDef& message) {
  Crc16 crc;
  crc.add(message.name);
  crc.add(" ");
  for (const WireField& f : message.wire) {
    if (f.def.extension) continue;
    crc.add(field_type_name(f.def.type));
    crc.add(" ");
    crc.add(f.def.name);
    crc.add(" ");
    if (f.def.array_length) crc.add(f.def.array_length);
  }
  return std::uint8_t((crc.value() & 0xFF) ^ (crc.value() >> 8));
}

}  // namespace nadir::mavlink
