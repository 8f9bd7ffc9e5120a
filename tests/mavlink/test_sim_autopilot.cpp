// The simulated autopilot and the ground station's protocol talking in
// memory (no socket, a hand-stepped clock): the vehicle shows up in GUIDED,
// yaws on CONDITION_YAW, lowers in leases to a touch-down the tension
// reports, retracts, denies commands outside GUIDED, and reports the
// simulated robot.
#include <gtest/gtest.h>

#include <cmath>

#include "mission/mavlink/ground_link.h"
#include "mission/mavlink/mavlink_enums.h"
#include "mission/sim/sim_autopilot.h"
#include "mission/sim/sim_devices.h"
#include "tests/mavlink/fake_vehicle.h"

namespace nadir {
namespace {

using mavlink::GroundLink;
using mavlink::testing::count_events;

struct Pair {
  SimAutopilot vehicle;
  GroundLink ground;
  double t = 0;
  std::vector<VehicleLinkEvent> events;

  explicit Pair(const std::string& mode = "GUIDED")
      : vehicle(std::move(build_sim_world({"mission_default", 1, false})).value(),
                SimAutopilotOptions{1, 1, mode}) {}

  // Runs both sides for `seconds` in 50 ms steps.
  void run(double seconds) {
    for (const double end = t + seconds; t < end; t += 0.05) {
      vehicle.step(0.05);
      vehicle.tick(t);
      for (const auto& d : vehicle.take_outgoing()) ground.on_datagram(d.data(), d.size(), t);
      ground.tick(t);
      for (const auto& d : ground.take_outgoing()) vehicle.on_datagram(d.data(), d.size(), t);
      for (auto& e : ground.take_events()) events.push_back(std::move(e));
    }
  }
  template <typename Done>
  bool run_until(Done done, double max_s) {
    for (double waited = 0; waited < max_s; waited += 0.5) {
      if (done()) return true;
      run(0.5);
    }
    return done();
  }
  VehicleState state() const { return ground.state(t); }
};

TEST(SimAutopilot, ShowsUpAsAnArduPilotCopterInGuided) {
  Pair p;
  p.run(1.2);
  const VehicleState s = p.state();
  EXPECT_TRUE(s.link_ok);
  EXPECT_TRUE(link_usable(s));
  EXPECT_EQ(s.link.mode, "GUIDED");
  EXPECT_NEAR(s.pose.altitude_m, 2.5, 1e-3);
  EXPECT_GE(s.link.message_rate_hz, 10.0);  // ATTITUDE and LOCAL_POSITION_NED at 20 Hz each
  EXPECT_EQ(s.link.lost, 0u);
  ASSERT_TRUE(p.ground.sim_robot());
  EXPECT_EQ(p.ground.sim_robot()->state, 0);  // stowed
  ASSERT_TRUE(p.ground.global_position());
  EXPECT_NEAR(p.ground.global_position()->lat_e7 * 1e-7, -35.363261, 1e-5);
  EXPECT_TRUE(p.vehicle.gcs_seen());
}

TEST(SimAutopilot, YawsLowersToTouchDownAndRetracts) {
  Pair p;
  p.run(1.2);
  p.ground.command_yaw(45, p.t);
  ASSERT_TRUE(p.run_until([&] { return std::abs(p.state().pose.yaw_deg - 45) < 0.5; }, 10));
  EXPECT_EQ(count_events(p.events, LinkEventKind::Accepted), 1);

  p.ground.command_lower(true, p.t);
  ASSERT_TRUE(p.run_until([&] { return p.state().robot_on_ground; }, 30));
  p.ground.command_lower(false, p.t);
  p.run(0.5);
  const VehicleState down = p.state();
  // Where the in-process vehicle touches down from the same hover.
  auto in_process = SimDevices::create({"mission_default", 1, false});
  ASSERT_TRUE(in_process);
  VehicleLink& local = *(*in_process)->devices().vehicle;
  local.command_yaw(45);
  for (int i = 0; i < 100; ++i) local.step(0.1);
  local.command_lower(true);
  for (int i = 0; i < 400 && !local.state().robot_on_ground; ++i) local.step(0.1);
  ASSERT_TRUE(local.state().robot_on_ground);
  // The two start lowering at different times, so the tether's swing puts
  // them down up to 2 x 4 cm apart over this scene's uneven ground (0.038 m
  // of line apart with the swing; 0.02 when both landed plumb).
  EXPECT_NEAR(down.pose.tether_m, local.state().pose.tether_m, 0.05);
  ASSERT_TRUE(p.ground.sim_robot());
  EXPECT_EQ(p.ground.sim_robot()->state, 2);
  // Several leases, each acknowledged; the ground contact announced.
  EXPECT_GE(count_events(p.events, LinkEventKind::Accepted), 5);
  EXPECT_EQ(count_events(p.events, LinkEventKind::TimedOut), 0);
  bool contact = false;
  for (const auto& e : p.events)
    contact |=
        e.kind == LinkEventKind::VehicleText && e.text.find("ground contact") != std::string::npos;
  EXPECT_TRUE(contact);
  // It stays where the winch stopped.
  p.run(2);
  EXPECT_NEAR(p.state().pose.tether_m, down.pose.tether_m, 1e-3);

  p.ground.command_retract(p.t);
  ASSERT_TRUE(p.run_until([&] { return p.ground.sim_robot()->state == 0; }, 30));
  EXPECT_LT(p.state().pose.tether_m, 0.01);
  EXPECT_FALSE(p.state().robot_on_ground);
}

TEST(SimAutopilot, MovesToAPositionTarget) {
  Pair p;
  p.run(1.2);
  p.ground.command_position(0.4, -0.3, p.t);
  ASSERT_TRUE(p.run_until(
      [&] {
        const auto s = p.state().pose;
        return std::hypot(s.north_m - 0.4, s.east_m + 0.3) < 0.01;
      },
      10));
  EXPECT_NEAR(p.state().pose.altitude_m, 2.5, 1e-3);  // altitude held
}

TEST(SimAutopilot, DeniesCommandsOutsideGuided) {
  Pair p("LOITER");
  p.run(1.2);
  EXPECT_FALSE(link_usable(p.state()));
  // Straight to the vehicle, past the ground station's own refusal.
  mavlink::CommandLong c;
  c.target_system = 1;
  c.command = mavlink::kCmdConditionYaw;
  c.params[0] = 90;
  std::vector<std::uint8_t> d;
  mavlink::append_frame(d, mavlink::encode(c), 0, 255, 190);
  p.vehicle.on_datagram(d.data(), d.size(), p.t);
  bool denied = false;
  for (const auto& out : p.vehicle.take_outgoing()) {
    mavlink::Parser parser;
    std::vector<mavlink::Frame> frames;
    parser.feed(out.data(), out.size(), frames);
    for (const auto& f : frames)
      if (auto a = mavlink::decode_command_ack(f)) denied |= a->result == mavlink::kResultDenied;
  }
  EXPECT_TRUE(denied);
  p.run(3);
  EXPECT_NEAR(p.state().pose.yaw_deg, 0, 1e-6);  // did not turn
}

TEST(SimAutopilot, LockstepAdvancesOnlyWhenAsked) {
  SimAutopilotOptions o;
  o.lockstep = true;
  SimAutopilot vehicle(std::move(build_sim_world({"mission_default", 1, false})).value(), o);
  GroundLink ground;
  vehicle.tick(0);  // the heartbeat: the ground station knows its vehicle
  for (const auto& out : vehicle.take_outgoing()) ground.on_datagram(out.data(), out.size(), 0);
  vehicle.step(1.0);  // ignored in lockstep
  EXPECT_DOUBLE_EQ(vehicle.sim_time_s(), 0);
  std::vector<std::uint8_t> d;
  mavlink::append_frame(d, mavlink::encode(mavlink::encode_sim_step(0.3)), 0, 255, 190);
  vehicle.on_datagram(d.data(), d.size(), 0);
  EXPECT_NEAR(vehicle.sim_time_s(), 0.3, 1e-9);
  // ... and reports that instant straight away.
  for (const auto& out : vehicle.take_outgoing()) ground.on_datagram(out.data(), out.size(), 0);
  EXPECT_NEAR(ground.state(0).time_s, 0.3, 1e-9);
  ASSERT_TRUE(ground.sim_robot());
  EXPECT_TRUE(ground.sim_robot()->lockstep);
}

}  // namespace
}  // namespace nadir
