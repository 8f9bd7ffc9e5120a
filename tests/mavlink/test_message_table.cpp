// The message table against the MAVLink specification: ids, names,
// CRC_EXTRA (as published, and as recomputed from our field definitions),
// payload lengths and wire offsets of the generated reference headers.
#include <gtest/gtest.h>

#include "mission/mavlink/mavlink_crc.h"
#include "mission/mavlink/message_table.h"

namespace nadir::mavlink {
namespace {

struct Published {
  std::uint32_t id;
  const char* name;
  int crc_extra;
  int min_length;  // without extension fields
  int max_length;
};

// From the specification's generated MAVLINK_MESSAGE_CRCS (common.xml):
// {msgid, crc_extra, min_len, max_len, ...}.
const Published kSpec[] = {
    {0, "HEARTBEAT", 50, 9, 9},
    {1, "SYS_STATUS", 124, 31, 43},
    {30, "ATTITUDE", 39, 28, 28},
    {32, "LOCAL_POSITION_NED", 185, 28, 28},
    {33, "GLOBAL_POSITION_INT", 104, 28, 28},
    {69, "MANUAL_CONTROL", 243, 11, 30},
    {76, "COMMAND_LONG", 152, 33, 33},
    {77, "COMMAND_ACK", 143, 3, 10},
    {84, "SET_POSITION_TARGET_LOCAL_NED", 143, 53, 53},
    {250, "DEBUG_VECT", 49, 30, 30},
    {251, "NAMED_VALUE_FLOAT", 170, 18, 18},
    {253, "STATUSTEXT", 83, 51, 54},
    {350, "DEBUG_FLOAT_ARRAY", 232, 20, 252},
    {9005, "WINCH_STATUS", 117, 34, 34},
};

TEST(MessageTable, MatchesTheSpecification) {
  EXPECT_EQ(message_table().size(), std::size(kSpec));
  for (const Published& p : kSpec) {
    SCOPED_TRACE(p.name);
    const MessageDef* m = find_message(p.id);
    ASSERT_NE(m, nullptr);
    EXPECT_STREQ(m->name, p.name);
    EXPECT_EQ(int(m->crc_extra), p.crc_extra);
    // The fields, their types, names, array lengths and wire order hash to
    // the published value only if all of them are right.
    EXPECT_EQ(int(compute_crc_extra(*m)), p.crc_extra);
    EXPECT_EQ(int(m->base_length), p.min_length);
    EXPECT_EQ(int(m->max_length), p.max_length);
  }
  EXPECT_EQ(find_message(12345), nullptr);
}

std::size_t offset_of(std::uint32_t id, const char* field) {
  const WireField* f = find_field(*find_message(id), field);
  EXPECT_NE(f, nullptr) << field;
  return f ? f->offset : 9999;
}

TEST(MessageTable, WireOrderSortsBySizeAndKeepsExtensionsLast) {
  // Offsets as in the reference C headers (_mav_put_* positions).
  EXPECT_EQ(offset_of(kMsgHeartbeat, "custom_mode"), 0u);
  EXPECT_EQ(offset_of(kMsgHeartbeat, "type"), 4u);
  EXPECT_EQ(offset_of(kMsgHeartbeat, "mavlink_version"), 8u);
  EXPECT_EQ(offset_of(kMsgCommandLong, "param1"), 0u);
  EXPECT_EQ(offset_of(kMsgCommandLong, "command"), 28u);
  EXPECT_EQ(offset_of(kMsgCommandLong, "target_system"), 30u);
  EXPECT_EQ(offset_of(kMsgCommandLong, "target_component"), 31u);
  EXPECT_EQ(offset_of(kMsgCommandAck, "result"), 2u);
  EXPECT_EQ(offset_of(kMsgCommandAck, "progress"), 3u);  // extensions in XML order
  EXPECT_EQ(offset_of(kMsgCommandAck, "result_param2"), 4u);
  EXPECT_EQ(offset_of(kMsgCommandAck, "target_system"), 8u);
  EXPECT_EQ(offset_of(kMsgSetPositionTargetLocalNed, "type_mask"), 48u);
  EXPECT_EQ(offset_of(kMsgSetPositionTargetLocalNed, "target_system"), 50u);
  EXPECT_EQ(offset_of(kMsgManualControl, "target"), 10u);
  EXPECT_EQ(offset_of(kMsgStatustext, "text"), 1u);
  EXPECT_EQ(offset_of(kMsgDebugFloatArray, "array_id"), 8u);
  EXPECT_EQ(offset_of(kMsgDebugFloatArray, "name"), 10u);
  EXPECT_EQ(offset_of(kMsgDebugFloatArray, "data"), 20u);
  EXPECT_EQ(offset_of(kMsgWinchStatus, "status"), 28u);
  EXPECT_EQ(offset_of(kMsgWinchStatus, "temperature"), 32u);
}

TEST(Crc16, IsMcrf4xx) {
  // The catalogue check value of CRC-16/MCRF4XX.
  Crc16 crc;
  crc.add("123456789");
  EXPECT_EQ(crc.value(), 0x6F91);
}

}  // namespace
}  // namespace nadir::mavlink
