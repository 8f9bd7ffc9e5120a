// The ground station's protocol, on a hand-stepped clock: heartbeats both
// ways, link lost after 3 s and regained, commands only in GUIDED, retries
// and timeouts, winch leases, position targets, link quality.
#include <gtest/gtest.h>

#include "tests/mavlink/fake_vehicle.h"

namespace nadir::mavlink {
namespace {

using testing::count_events;
using testing::FakeVehicle;

TEST(GroundLink, SendsItsHeartbeatAtOneHertz) {
  GroundLink link;
  FakeVehicle v(link);
  int heartbeats = 0;
  for (double t = 0; t < 3.55; t += 0.05)
    for (const Frame& f : v.tick(t))
      if (auto h = decode_heartbeat(f)) {
        ++heartbeats;
        EXPECT_EQ(h->type, kMavTypeGcs);
        EXPECT_EQ(f.sysid, 255);
        EXPECT_EQ(f.compid, 190);
      }
  EXPECT_EQ(heartbeats, 4);  // at 0, 1, 2 and 3 s
}

TEST(GroundLink, LinkIsLostAfterThreeSecondsWithoutHeartbeatAndRegained) {
  GroundLink link;
  FakeVehicle v(link);
  EXPECT_FALSE(link.state(0).link_ok);
  EXPECT_EQ(link_unusable_reason(link.state(0)), "no heartbeat from the vehicle yet");
  v.heartbeat(0);
  v.tick(0);
  EXPECT_TRUE(link.state(0).link_ok);
  EXPECT_TRUE(link_usable(link.state(0)));
  auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::LinkRegained);
  EXPECT_NE(events[0].text.find("GUIDED"), std::string::npos);

  v.tick(2.9);
  EXPECT_TRUE(link.state(2.9).link_ok);
  v.tick(3.05);
  EXPECT_FALSE(link.state(3.05).link_ok);
  events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::LinkLost);
  EXPECT_TRUE(events[0].warning);
  v.tick(5);
  EXPECT_TRUE(link.take_events().empty());  // said once
  EXPECT_NE(link_unusable_reason(link.state(5)).find("lost"), std::string::npos);

  v.heartbeat(6);
  v.tick(6);
  EXPECT_TRUE(link.state(6).link_ok);
  events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::LinkRegained);
  EXPECT_NE(events[0].text.find("6.0 s"), std::string::npos);
}

TEST(GroundLink, CommandsAreRefusedOutsideGuided) {
  GroundLink link;
  FakeVehicle v(link);
  v.heartbeat(0, kCopterLoiter);
  v.position(0, 0, 2.5, 0);
  v.tick(0);
  link.take_events();
  link.command_yaw(45, 0.1);
  link.command_lower(true, 0.1);
  link.command_offset(0.5, 0, 0.1);
  EXPECT_TRUE(FakeVehicle::commands(v.tick(0.2)).empty());
  const auto events = link.take_events();
  ASSERT_EQ(events.size(), 3u);
  for (const auto& e : events) {
    EXPECT_EQ(e.kind, LinkEventKind::Refused);
    EXPECT_TRUE(e.warning);
    EXPECT_NE(e.text.find("LOITER"), std::string::npos) << e.text;
  }
  // Disarmed in GUIDED: refused as well.
  v.heartbeat(0.5, kCopterGuided, /*armed=*/false);
  link.take_events();
  link.command_yaw(45, 0.6);
  EXPECT_EQ(link.take_events().back().kind, LinkEventKind::Refused);

  // In GUIDED the mode change is noted, and commands go out.
  v.heartbeat(1, kCopterGuided);
  link.take_events();
  link.command_yaw(45, 1.1);
  const auto sent = FakeVehicle::commands(v.sent());
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_EQ(sent[0].command, kCmdConditionYaw);
  EXPECT_FLOAT_EQ(sent[0].params[0], 45);
  EXPECT_EQ(sent[0].target_system, 1);
}

TEST(GroundLink, LeavingGuidedIsAWarning) {
  GroundLink link;
  FakeVehicle v(link);
  v.heartbeat(0);
  link.take_events();
  v.heartbeat(1, kCopterLoiter);
  const auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::ModeChanged);
  EXPECT_TRUE(events[0].warning);
  EXPECT_NE(events[0].text.find("GUIDED -> LOITER"), std::string::npos);
}

struct Ready {
  GroundLink link;
  FakeVehicle v{link};
  Ready() {
    v.heartbeat(0);
    v.position(1.0, 2.0, 2.5, 0);
    v.winch(0, 0, 0);
    v.tick(0);
    link.take_events();
  }
};

TEST(GroundLink, RetriesACommandUntilAcknowledged) {
  Ready r;
  r.link.command_yaw(400, 0.0);  // wrapped to 40
  std::vector<CommandLong> sent = FakeVehicle::commands(r.v.sent());
  for (double t = 0.05; t < 2.5; t += 0.05) {
    if (t > 2.0) r.v.heartbeat(t);
    for (const auto& c : FakeVehicle::commands(r.v.tick(t))) sent.push_back(c);
  }
  ASSERT_EQ(sent.size(), 3u);  // at 0, 1 and 2 s
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(sent[i].confirmation, i);  // each retransmission numbered
    EXPECT_FLOAT_EQ(sent[i].params[0], 40);
  }
  r.v.ack(kCmdConditionYaw, kResultAccepted, 2.5);
  EXPECT_TRUE(FakeVehicle::commands(r.v.tick(3.6)).empty());  // no more retries
  const auto events = r.link.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].kind, LinkEventKind::Sent);
  EXPECT_EQ(events[1].kind, LinkEventKind::Accepted);
  EXPECT_EQ(events[1].attempts, 3);
  EXPECT_EQ(events[1].result, "ACCEPTED");
  EXPECT_DOUBLE_EQ(r.link.state(3.6).commanded_yaw_deg, 40);
}

TEST(GroundLink, TimesOutAfterEveryRetry) {
  Ready r;
  r.link.command_yaw(45, 0.0);
  int sent = int(FakeVehicle::commands(r.v.sent()).size());
  for (double t = 0.05; t < 8; t += 0.05) {
    r.v.heartbeat(t);  // the link itself is fine: only the command goes unanswered
    sent += int(FakeVehicle::commands(r.v.tick(t)).size());
  }
  EXPECT_EQ(sent, 4);  // the first and 3 retries
  const auto events = r.link.take_events();
  ASSERT_EQ(count_events(events, LinkEventKind::TimedOut), 1);
  const auto& e = events.back();
  EXPECT_EQ(e.kind, LinkEventKind::TimedOut);
  EXPECT_EQ(e.attempts, 4);
  EXPECT_TRUE(e.warning);
  EXPECT_NE(e.text.find("no answer after 4 attempts"), std::string::npos);
  // A late answer changes nothing.
  r.v.ack(kCmdConditionYaw, kResultAccepted, 8.1);
  EXPECT_TRUE(r.link.take_events().empty());
}

TEST(GroundLink, ARejectionAndWorkInProgressAreReported) {
  Ready r;
  r.link.command_yaw(45, 0);
  r.v.ack(kCmdConditionYaw, kResultDenied, 0.1);
  auto events = r.link.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[1].kind, LinkEventKind::Rejected);
  EXPECT_EQ(events[1].result, "DENIED");
  EXPECT_TRUE(events[1].warning);

  r.link.command_yaw(90, 1);
  r.v.sent();
  r.v.ack(kCmdConditionYaw, kResultInProgress, 1.1);
  int resent = 0;
  for (double t = 1.15; t < 9; t += 0.05) {
    r.v.heartbeat(t);
    resent += int(FakeVehicle::commands(r.v.tick(t)).size());
  }
  EXPECT_EQ(resent, 0);  // in progress: not resent
  r.v.ack(kCmdConditionYaw, kResultAccepted, 9);
  events = r.link.take_events();
  EXPECT_EQ(events.back().kind, LinkEventKind::Accepted);
}

// The winch pays out in leases: each is acknowledged before the next, the
// next goes only once half the last is out, and none without a live link.
TEST(GroundLink, LowersInLeasesThatStopWithTheLink) {
  Ready r;
  auto winch_commands = [&](double t) {
    int n = 0;
    for (const auto& c : FakeVehicle::commands(r.v.tick(t))) {
      EXPECT_EQ(c.command, kCmdDoWinch);
      EXPECT_FLOAT_EQ(c.params[1], kWinchRelativeLengthControl);
      EXPECT_FLOAT_EQ(c.params[2], 0.5f);
      ++n;
    }
    return n;
  };
  r.link.command_lower(true, 0);
  EXPECT_EQ(FakeVehicle::commands(r.v.sent()).size(), 1u);
  r.v.ack(kCmdDoWinch, kResultAccepted, 0.05);
  r.v.winch(0.2, 6, 0.1);
  EXPECT_EQ(winch_commands(0.1), 0);  // 0.3 m of the lease left
  r.v.winch(0.3, 6, 0.5);
  EXPECT_EQ(winch_commands(0.5), 1);  // half out: the next lease (to 0.8 m)
  r.v.ack(kCmdDoWinch, kResultAccepted, 0.55);

  // 0.28 m of this lease left: no new one yet.
  r.v.winch(0.52, 6, 0.6);
  EXPECT_EQ(winch_commands(0.6), 0);
  // The link goes (the last heartbeat was at 0 s): however far the line
  // runs, no new lease.
  EXPECT_FALSE(r.link.state(3.1).link_ok);
  r.v.winch(0.7, 6, 3.2);
  for (double t = 3.2; t < 5; t += 0.1) EXPECT_EQ(winch_commands(t), 0);
  // Back: the lowering resumes.
  r.v.heartbeat(5.1);
  EXPECT_EQ(winch_commands(5.1), 1);
  r.v.ack(kCmdDoWinch, kResultAccepted, 5.15);

  // Touch-down: the line goes slack; no more leases.
  r.v.winch(1.0, 0.2, 5.3);
  EXPECT_TRUE(r.link.state(5.3).robot_on_ground);
  r.v.winch(1.2, 0.1, 5.6);
  EXPECT_EQ(winch_commands(5.6), 0);
  r.link.command_lower(false, 5.7);
  const auto stop = FakeVehicle::commands(r.v.sent());
  ASSERT_EQ(stop.size(), 1u);
  EXPECT_FLOAT_EQ(stop[0].params[1], kWinchRateControl);
  EXPECT_FLOAT_EQ(stop[0].params[3], 0);
}

TEST(GroundLink, LeavingGuidedCancelsTheLowering) {
  Ready r;
  r.link.command_lower(true, 0);
  r.v.sent();
  r.v.ack(kCmdDoWinch, kResultAccepted, 0.05);
  r.v.heartbeat(0.5, kCopterLoiter);
  const auto events = r.link.take_events();
  EXPECT_EQ(count_events(events, LinkEventKind::Refused), 1);  // "lower cancelled"
  r.v.heartbeat(1.0, kCopterGuided);
  r.v.winch(0.5, 6, 1.0);
  EXPECT_TRUE(FakeVehicle::commands(r.v.tick(1.1)).empty());  // not on its own
}

TEST(GroundLink, RetractReelsTheWholeLineIn) {
  Ready r;
  r.v.winch(2.3, 0, 0.1);
  r.link.command_retract(0.2);
  const auto c = FakeVehicle::commands(r.v.sent());
  ASSERT_EQ(c.size(), 1u);
  EXPECT_FLOAT_EQ(c[0].params[1], kWinchRelativeLengthControl);
  EXPECT_FLOAT_EQ(c[0].params[2], -2.3f);
}

TEST(GroundLink, MovesAreStreamedPositionTargets) {
  Ready r;
  r.link.command_offset(0.3, -0.2, 0.0);  // from N 1.0 E 2.0
  auto targets = [&](const std::vector<Frame>& frames) {
    std::vector<SetPositionTargetLocalNed> out;
    for (const Frame& f : frames)
      if (auto t = decode_set_position_target_local_ned(f)) out.push_back(*t);
    return out;
  };
  auto first = targets(r.v.sent());
  ASSERT_EQ(first.size(), 1u);
  EXPECT_EQ(first[0].coordinate_frame, kFrameLocalNed);
  EXPECT_EQ(first[0].type_mask, kTypeMaskPositionOnly);
  EXPECT_FLOAT_EQ(first[0].x_m, 1.3f);
  EXPECT_FLOAT_EQ(first[0].y_m, 1.8f);
  EXPECT_FLOAT_EQ(first[0].z_m, -2.5f);
  int repeated = 0;
  for (double t = 0.05; t < 2.2; t += 0.05) {
    r.v.heartbeat(t);
    repeated += int(targets(r.v.tick(t)).size());
  }
  EXPECT_EQ(repeated, 4);  // 2 Hz
  auto events = r.link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::Sent);
  EXPECT_EQ(events[0].command, VehicleCommand::Move);

  r.link.command_position(5.0, 6.0, 2.0);
  auto to = targets(r.v.sent());
  ASSERT_EQ(to.size(), 1u);
  EXPECT_FLOAT_EQ(to[0].x_m, 5.0f);
  EXPECT_FLOAT_EQ(to[0].y_m, 6.0f);

  // Out of GUIDED the stream stops (and stays stopped when it comes back).
  r.v.heartbeat(2.1, kCopterLoiter);
  r.v.heartbeat(2.2, kCopterGuided);
  for (double t = 2.2; t < 4; t += 0.05) {
    r.v.heartbeat(t);
    EXPECT_TRUE(targets(r.v.tick(t)).empty());
  }
  // A small centering correction is no event (the track samples record it).
  r.link.take_events();
  r.link.command_offset(0.01, 0.01, 4.0);
  EXPECT_TRUE(r.link.take_events().empty());
  EXPECT_EQ(targets(r.v.sent()).size(), 1u);
}

TEST(GroundLink, MeasuresRateAndLossFromSequenceGaps) {
  GroundLink link;
  FrameEncoder vehicle(1, 1);
  std::vector<std::uint8_t> d;
  Heartbeat h;
  h.type = kMavTypeQuadrotor;
  h.autopilot = kMavAutopilotArdupilotmega;
  h.custom_mode = kCopterGuided;
  h.base_mode = kModeFlagSafetyArmed;
  for (int seq = 0; seq < 10; ++seq) {
    d.clear();
    // Frames 3 and 4 never arrive.
    if (seq != 3 && seq != 4) append_frame(d, encode(h), std::uint8_t(seq), 1, 1);
    link.on_datagram(d.data(), d.size(), 0.1 * seq);
  }
  const LinkQuality q = link.state(1.0).link;
  EXPECT_EQ(q.received, 8u);
  EXPECT_EQ(q.lost, 2u);
  EXPECT_NEAR(q.loss_percent, 20.0, 1e-9);
  EXPECT_NEAR(q.message_rate_hz, 4.0, 1e-9);  // 8 frames in the last 2 s
  EXPECT_NEAR(q.heartbeat_age_s, 0.1, 1e-9);
  EXPECT_TRUE(q.guided);
  EXPECT_EQ(q.mode, "GUIDED");

  // A corrupted frame is dropped and counted.
  d.clear();
  append_frame(d, encode(h), 10, 1, 1);
  d[12] ^= 1;
  link.on_datagram(d.data(), d.size(), 1.1);
  EXPECT_EQ(link.state(1.1).link.dropped, 1u);
}

TEST(GroundLink, FollowsOnlyTheFirstAutopilot) {
  GroundLink link;
  FakeVehicle other_gcs(link, 200), vehicle(link, 1), intruder(link, 7);
  Heartbeat gcs;
  gcs.type = kMavTypeGcs;
  gcs.autopilot = kMavAutopilotInvalid;
  other_gcs.send(encode(gcs), 0);
  EXPECT_FALSE(link.state(0).link.heartbeat_seen);
  vehicle.heartbeat(0.1);
  vehicle.position(1, 1, 2.5, 0.1);
  intruder.position(9, 9, 9, 0.2);
  EXPECT_FLOAT_EQ(float(link.state(0.2).pose.north_m), 1.0f);
}

// Found by the MAVLink fuzzer: a STATUSTEXT whose bytes are not UTF-8 made the
// event's JSON writer throw, which ended the console.
TEST(GroundLink, AVehicleTextThatIsNotUtf8BecomesAPrintableEvent) {
  GroundLink link;
  FakeVehicle v(link);
  v.heartbeat(0);
  link.take_events();
  StatusText t{kSeverityWarning, std::string("Winch \xC0\x01 stop\n"), 0, 0};
  v.send(encode(t), 0.1);
  const auto events = link.take_events();
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, LinkEventKind::VehicleText);
  EXPECT_TRUE(events[0].warning);
  EXPECT_EQ(events[0].text, "Vehicle: Winch \\xc0\\x01 stop\\x0a");
  EXPECT_NE(events[0].data_json.find("\\\\xc0"), std::string::npos) << events[0].data_json;
}

}  // namespace
}  // namespace nadir::mavlink
