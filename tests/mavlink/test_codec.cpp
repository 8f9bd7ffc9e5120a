// Every message this link uses survives encode -> frame -> parse -> decode
// with every field intact; frames match a reference encoding; trailing
// zeros are truncated on the wire and restored on receipt.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/mavlink/mavlink_enums.h"
#include "mission/mavlink/messages.h"
#include "mission/mavlink/sim_robot_report.h"
#include "tests/mavlink/mavlink_test_util.h"

namespace nadir::mavlink {
namespace {

using testing::framed;
using testing::through_the_wire;

TEST(Codec, HeartbeatMatchesAReferenceFrame) {
  // A MAVLink 2 heartbeat as another implementation (rust-mavlink's tests)
  // encodes it: seq 239, system 1, component 1, custom_mode 5, quadrotor,
  // ArduPilot, base_mode 0x59, MAV_STATE_STANDBY.
  const std::vector<std::uint8_t> reference = {0xFD, 0x09, 0,    0,    0xEF, 0x01, 0x01,
                                               0,    0,    0,    0x05, 0,    0,    0,
                                               0x02, 0x03, 0x59, 0x03, 0x03, 16,   240};
  Heartbeat h;
  h.custom_mode = 5;
  h.type = 2;
  h.autopilot = 3;
  h.base_mode = 0x59;
  h.system_status = 3;
  EXPECT_EQ(framed(encode(h), 239, 1, 1), reference);

  Parser parser;
  const auto frames = testing::parse_datagram(parser, reference);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 239);
  const auto back = decode_heartbeat(frames[0]);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->custom_mode, 5u);
  EXPECT_EQ(back->base_mode, 0x59);
  EXPECT_EQ(back->mavlink_version, 3);
}

TEST(Codec, TrailingZerosAreTruncatedAndRestored) {
  CommandAck ack;
  ack.command = kCmdDoWinch;
  ack.result = kResultAccepted;  // zero: and so is every extension field
  const auto bytes = framed(encode(ack));
  EXPECT_EQ(bytes[1], 2);  // "command" alone: 42600 = 0xA668; result 0 cut off
  EXPECT_EQ(bytes.size(), kHeaderLength + 2 + kChecksumLength);
  const auto back = decode_command_ack(through_the_wire(encode(ack)));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->command, kCmdDoWinch);
  EXPECT_EQ(back->result, kResultAccepted);
  EXPECT_EQ(back->target_system, 0);

  // An all-zero payload keeps its first byte.
  EXPECT_EQ(framed(encode(Heartbeat{0, 0, 0, 0, 0, 0}))[1], 1);
}

TEST(Codec, ExtensionFieldsTravel) {
  CommandAck ack{kCmdConditionYaw, kResultInProgress, 40, -7, 255, 190};
  const auto back = decode_command_ack(through_the_wire(encode(ack)));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->progress, 40);
  EXPECT_EQ(back->result_param2, -7);
  EXPECT_EQ(back->target_system, 255);
  EXPECT_EQ(back->target_component, 190);

  StatusText t{kSeverityWarning, "Winch stopped: ground contact", 3, 1};
  const auto text = decode_statustext(through_the_wire(encode(t)));
  ASSERT_TRUE(text);
  EXPECT_EQ(text->text, t.text);
  EXPECT_EQ(text->id, 3);
  EXPECT_EQ(text->chunk_seq, 1);
}

TEST(Codec, EveryMessageRoundTrips) {
  {
    SysStatus m{0x3F, 0x3E, 0x3C, 312, 16012, -150, 81, 25, 3};
    const auto b = decode_sys_status(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->sensors_present, 0x3Fu);
    EXPECT_EQ(b->sensors_health, 0x3Cu);
    EXPECT_EQ(b->load_permille, 312);
    EXPECT_EQ(b->voltage_mv, 16012);
    EXPECT_EQ(b->current_ca, -150);
    EXPECT_EQ(b->battery_remaining_percent, 81);
    EXPECT_EQ(b->drop_rate_comm_cpercent, 25);
    EXPECT_EQ(b->errors_comm, 3);
  }
  {
    Attitude m{123456, 0.01f, -0.02f, 3.1f, 0.1f, -0.2f, 0.3f};
    const auto b = decode_attitude(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->time_boot_ms, 123456u);
    EXPECT_FLOAT_EQ(b->roll_rad, 0.01f);
    EXPECT_FLOAT_EQ(b->pitch_rad, -0.02f);
    EXPECT_FLOAT_EQ(b->yaw_rad, 3.1f);
    EXPECT_FLOAT_EQ(b->yawspeed_rad_s, 0.3f);
  }
  {
    LocalPositionNed m{99, 1.5f, -2.25f, -2.5f, 0.1f, 0.2f, -0.3f};
    const auto b = decode_local_position_ned(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_FLOAT_EQ(b->x_m, 1.5f);
    EXPECT_FLOAT_EQ(b->y_m, -2.25f);
    EXPECT_FLOAT_EQ(b->z_m, -2.5f);
    EXPECT_FLOAT_EQ(b->vz_m_s, -0.3f);
  }
  {
    GlobalPositionInt m{5, -353632610, 1491652300, 584000, 2500, -12, 34, -5, 4500};
    const auto b = decode_global_position_int(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->lat_e7, -353632610);
    EXPECT_EQ(b->lon_e7, 1491652300);
    EXPECT_EQ(b->alt_mm, 584000);
    EXPECT_EQ(b->relative_alt_mm, 2500);
    EXPECT_EQ(b->vx_cm_s, -12);
    EXPECT_EQ(b->vz_cm_s, -5);
    EXPECT_EQ(b->hdg_cdeg, 4500);
  }
  {
    CommandLong m{1, 1, kCmdDoWinch, 2, {1, 1, 0.3f, 0.25f, 0, 0, -1}};
    const auto b = decode_command_long(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->target_system, 1);
    EXPECT_EQ(b->command, kCmdDoWinch);
    EXPECT_EQ(b->confirmation, 2);
    EXPECT_FLOAT_EQ(b->params[2], 0.3f);
    EXPECT_FLOAT_EQ(b->params[3], 0.25f);
    EXPECT_FLOAT_EQ(b->params[6], -1.0f);
  }
  {
    SetPositionTargetLocalNed m;
    m.time_boot_ms = 77;
    m.target_system = 1;
    m.target_component = 1;
    m.type_mask = kTypeMaskPositionOnly;
    m.x_m = 0.4f;
    m.y_m = -0.6f;
    m.z_m = -2.5f;
    m.yaw_rad = 0.7f;
    m.afz = 9.0f;
    const auto b = decode_set_position_target_local_ned(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->coordinate_frame, kFrameLocalNed);
    EXPECT_EQ(b->type_mask, kTypeMaskPositionOnly);
    EXPECT_FLOAT_EQ(b->x_m, 0.4f);
    EXPECT_FLOAT_EQ(b->y_m, -0.6f);
    EXPECT_FLOAT_EQ(b->z_m, -2.5f);
    EXPECT_FLOAT_EQ(b->yaw_rad, 0.7f);
    EXPECT_FLOAT_EQ(b->afz, 9.0f);
  }
  {
    WinchStatus m{123456789012ull, 1.25f, 0.25f, 6.0f, 24.5f, 1.5f, 31, 5};
    const auto b = decode_winch_status(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->time_usec, 123456789012ull);
    EXPECT_FLOAT_EQ(b->line_length_m, 1.25f);
    EXPECT_FLOAT_EQ(b->tension_kg, 6.0f);
    EXPECT_EQ(b->temperature_c, 31);
    EXPECT_EQ(b->status, 5u);
  }
  {
    NamedValueFloat m{12, "tension", 6.5f};
    const auto b = decode_named_value_float(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->name, "tension");
    EXPECT_FLOAT_EQ(b->value, 6.5f);
  }
  {
    DebugVect m{42, "ROBOT_XYZ", 1, 2, 3};
    const auto b = decode_debug_vect(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->time_usec, 42u);
    EXPECT_EQ(b->name, "ROBOT_XYZ");
    EXPECT_FLOAT_EQ(b->z, 3);
  }
  {
    ManualControl m{2, 300, -5, 500, -250, 0x11};
    const auto b = decode_manual_control(through_the_wire(encode(m)));
    ASSERT_TRUE(b);
    EXPECT_EQ(b->target, 2);
    EXPECT_EQ(b->x, 300);
    EXPECT_EQ(b->r, -250);
    EXPECT_EQ(b->buttons, 0x11);
  }
}

TEST(Codec, TextFieldsFillTheirWholeWidth) {
  // A 10-character name has no terminating NUL on the wire.
  NamedValueFloat m{1, "abcdefghij", 1};
  const auto b = decode_named_value_float(through_the_wire(encode(m)));
  ASSERT_TRUE(b);
  EXPECT_EQ(b->name, "abcdefghij");
  NamedValueFloat longer{1, "abcdefghijKLM", 1};
  EXPECT_EQ(decode_named_value_float(through_the_wire(encode(longer)))->name, "abcdefghij");
}

TEST(Codec, SimRobotReportTravelsInADebugArray) {
  SimRobotReport r{12.5, 2, 1.25, -0.75, 271.5};
  const auto msg = decode_debug_float_array(through_the_wire(encode(encode_sim_robot(r))));
  ASSERT_TRUE(msg);
  const auto back = decode_sim_robot(*msg);
  ASSERT_TRUE(back);
  EXPECT_DOUBLE_EQ(back->time_s, 12.5);
  EXPECT_EQ(back->state, 2);
  EXPECT_DOUBLE_EQ(back->east_m, 1.25);
  EXPECT_DOUBLE_EQ(back->north_m, -0.75);
  EXPECT_DOUBLE_EQ(back->heading_deg, 271.5);
  // Most of the 58 floats are zero: truncation keeps the frame short.
  EXPECT_LT(framed(encode(encode_sim_robot(r))).size(), 60u);

  DebugFloatArray other = encode_sim_robot(r);
  other.name = "OTHER";
  EXPECT_FALSE(decode_sim_robot(other));
  other = encode_sim_robot(r);
  other.data[0] = 7;  // no such robot state
  EXPECT_FALSE(decode_sim_robot(other));

  const SimRobotDrive drive = decode_sim_robot_drive(encode_sim_robot_drive({0.15, 30}));
  EXPECT_NEAR(drive.forward_m_s, 0.15, 1e-9);
  EXPECT_NEAR(drive.turn_deg_s, 30, 1e-9);
  EXPECT_EQ(encode_sim_robot_drive({5, -500}).x, 1000);  // saturates at full scale
  EXPECT_EQ(encode_sim_robot_drive({5, -500}).r, -1000);
}

TEST(Codec, DecodersRejectOtherMessagesAndUnverifiedFrames) {
  Frame f = through_the_wire(encode(Heartbeat{}));
  EXPECT_TRUE(decode_heartbeat(f));
  EXPECT_FALSE(decode_attitude(f));
  f.verified = false;
  EXPECT_FALSE(decode_heartbeat(f));
}

TEST(Codec, NumbersSaturateInsteadOfWrapping) {
  PayloadWriter w(kMsgGlobalPositionInt);
  w.set("vx", 1e9).set("vy", -1e9).set("hdg", -5).set("lat", std::nan(""));
  const Payload& p = w.payload();
  PayloadReader r(kMsgGlobalPositionInt, p.bytes.data(), p.length);
  EXPECT_EQ(r.get("vx"), 32767);
  EXPECT_EQ(r.get("vy"), -32768);
  EXPECT_EQ(r.get("hdg"), 0);
  EXPECT_EQ(r.get("lat"), 0);
  EXPECT_THROW(w.set("no_such_field", 1), std::logic_error);
  EXPECT_THROW(w.set("hdg", 1).set_text("vx", "x"), std::logic_error);
}

}  // namespace
}  // namespace nadir::mavlink
