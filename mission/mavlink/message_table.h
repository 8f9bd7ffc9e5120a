// The MAVLink message definitions this console speaks, in one table: id,
// name, CRC_EXTRA and fields (as the XML declares them) from the common
// message set, with the over-the-wire layout derived from them the way the
// specification orders it (by field size, extensions last).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace nadir::mavlink {

// Message ids (common.xml).
inline constexpr std::uint32_t kMsgHeartbeat = 0;
inline constexpr std::uint32_t kMsgSysStatus = 1;
inline constexpr std::uint32_t kMsgAttitude = 30;
inline constexpr std::uint32_t kMsgLocalPositionNed = 32;
inline constexpr std::uint32_t kMsgGlobalPositionInt = 33;
inline constexpr std::uint32_t kMsgManualControl = 69;
inline constexpr std::uint32_t kMsgCommandLong = 76;
inline constexpr std::uint32_t kMsgCommandAck = 77;
inline constexpr std::uint32_t kMsgSetPositionTargetLocalNed = 84;
inline constexpr std::uint32_t kMsgDebugVect = 250;
inline constexpr std::uint32_t kMsgNamedValueFloat = 251;
inline constexpr std::uint32_t kMsgStatustext = 253;
inline constexpr std::uint32_t kMsgDebugFloatArray = 350;
inline constexpr std::uint32_t kMsgWinchStatus = 9005;

enum class FieldType : std::uint8_t { U8, I8, U16, I16, U32, I32, U64, I64, F32, F64, Char };
std::size_t field_type_size(FieldType type);
const char* field_type_name(FieldType type);  // as the XML spells it: "uint8_t", "char", ...

struct FieldDef {
  const char* name;
  FieldType type;
  std::uint8_t array_length = 0;  // 0 = a scalar
  bool extension = false;         // a MAVLink 2 extension field
};

struct WireField {
  FieldDef def;
  std::size_t offset = 0;  // in the payload
  std::size_t size = 0;    // bytes (all elements of an array)
};

struct MessageDef {
  std::uint32_t id = 0;
  const char* name = "";
  std::uint8_t crc_extra = 0;    // the published value
  std::vector<FieldDef> fields;  // XML declaration order
  // Derived from the fields:
  std::vector<WireField> wire;  // wire order with offsets
  std::size_t base_length = 0;  // payload bytes without extensions
  std::size_t max_length = 0;   // with them
};

const std::vector<MessageDef>& message_table();
const MessageDef* find_message(std::uint32_t id);  // null for an id not in the table
const WireField* find_field(const MessageDef& message, std::string_view name);

// CRC_EXTRA as the specification computes it from a definition: the CRC of
// the name and of each non-extension field's type and name (and array
// length) in wire order, folded to one byte.
std::uint8_t compute_crc_extra(const MessageDef& message);

}  // namespace nadir::mavlink
