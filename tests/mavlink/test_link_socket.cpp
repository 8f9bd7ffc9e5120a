// MavlinkVehicleLink on a real loopback socket against a fake autopilot:
// the link comes up on its heartbeat, a command is retried until the third
// transmission is acknowledged, an unanswered one times out, and the link
// is lost without heartbeats and regained with them. Outcomes only: no
// assertion on how long anything took.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "mission/mavlink/mavlink_enums.h"
#include "mission/mavlink/mavlink_vehicle_link.h"
#include "tests/mavlink/fake_vehicle.h"

namespace nadir::mavlink {
namespace {

using testing::count_events;

class FakeAutopilot {
 public:
  explicit FakeAutopilot(int port)
      : socket_(std::move(UdpSocket::open(*parse_udp_url(
                              "udpout://127.0.0.1:" + std::to_string(port), UdpMode::Connect)))
                    .value()) {}
  void send(const Payload& p) {
    std::vector<std::uint8_t> d;
    encoder_.append(d, p);
    socket_.send(d.data(), d.size());
  }
  void heartbeat() {
    Heartbeat h;
    h.type = kMavTypeQuadrotor;
    h.autopilot = kMavAutopilotArdupilotmega;
    h.base_mode = kModeFlagCustomModeEnabled | kModeFlagSafetyArmed;
    h.custom_mode = kCopterGuided;
    send(encode(h));
  }
  std::vector<CommandLong> commands(int timeout_ms) {
    std::vector<CommandLong> out;
    std::vector<std::uint8_t> d;
    while (socket_.receive(d, timeout_ms)) {
      std::vector<Frame> frames;
      parser_.feed(d.data(), d.size(), frames);
      parser_.end_of_datagram(frames);
      for (const Frame& f : frames)
        if (auto c = decode_command_long(f)) out.push_back(*c);
      timeout_ms = 0;
    }
    return out;
  }

 private:
  UdpSocket socket_;
  FrameEncoder encoder_{1, 1};
  Parser parser_;
};

MavlinkLinkOptions quick_options() {
  MavlinkLinkOptions o;
  o.protocol.command_timeout_s = 0.2;
  o.protocol.command_retries = 3;
  o.protocol.link_timeout_s = 0.6;
  return o;
}

std::unique_ptr<MavlinkVehicleLink> open_link(const MavlinkLinkOptions& o) {
  auto link = MavlinkVehicleLink::open("udp://127.0.0.1:0", o);
  EXPECT_TRUE(link) << (link ? "" : link.error().message);
  return link ? std::move(link).value() : nullptr;
}

// Runs `step` every 50 ms until it returns true or 10 s pass.
template <typename Step>
bool keep_going(Step step) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < until) {
    if (step()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

std::vector<VehicleLinkEvent> collect(MavlinkVehicleLink& link,
                                      std::vector<VehicleLinkEvent>& all) {
  for (auto& e : link.take_link_events()) all.push_back(std::move(e));
  return all;
}

TEST(LinkSocket, RetriesACommandUntilTheThirdIsAcknowledged) {
  auto link = open_link(quick_options());
  ASSERT_TRUE(link);
  FakeAutopilot vehicle(link->local_port());
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    return link_usable(link->state());
  }));
  link->command_yaw(45);
  std::vector<CommandLong> received;
  std::vector<VehicleLinkEvent> events;
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    for (const auto& c : vehicle.commands(10)) {
      received.push_back(c);
      if (received.size() == 3) {  // ignore the first two, answer the third
        CommandAck a;
        a.command = c.command;
        a.result = kResultAccepted;
        vehicle.send(encode(a));
      }
    }
    return count_events(collect(*link, events), LinkEventKind::Accepted) == 1;
  }));
  ASSERT_EQ(received.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(received[i].confirmation, i);
  EXPECT_EQ(events.back().attempts, 3);
  EXPECT_EQ(count_events(events, LinkEventKind::Sent), 1);
}

TEST(LinkSocket, AnUnansweredCommandTimesOut) {
  auto link = open_link(quick_options());
  ASSERT_TRUE(link);
  FakeAutopilot vehicle(link->local_port());
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    return link_usable(link->state());
  }));
  link->command_lower(false);  // winch stop
  int received = 0;
  std::vector<VehicleLinkEvent> events;
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    received += int(vehicle.commands(10).size());
    return count_events(collect(*link, events), LinkEventKind::TimedOut) == 1;
  }));
  EXPECT_EQ(events.back().attempts, 4);
  EXPECT_EQ(events.back().command, VehicleCommand::WinchStop);
  received += int(vehicle.commands(300).size());
  EXPECT_EQ(received, 4);
}

TEST(LinkSocket, IsLostWithoutHeartbeatsAndRegainedWithThem) {
  auto link = open_link(quick_options());
  ASSERT_TRUE(link);
  FakeAutopilot vehicle(link->local_port());
  std::vector<VehicleLinkEvent> events;
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    return link->state().link_ok;
  }));
  ASSERT_TRUE(keep_going([&] {  // silence
    return count_events(collect(*link, events), LinkEventKind::LinkLost) == 1;
  }));
  EXPECT_FALSE(link->state().link_ok);
  link->command_yaw(10);  // refused, not sent
  ASSERT_TRUE(keep_going([&] {
    vehicle.heartbeat();
    return count_events(collect(*link, events), LinkEventKind::LinkRegained) == 2;
  }));
  EXPECT_TRUE(link->state().link_ok);
  EXPECT_EQ(count_events(events, LinkEventKind::Refused), 1);
  EXPECT_TRUE(vehicle.commands(50).empty());
}

TEST(LinkSocket, RejectsABadEndpointWithAClearMessage) {
  for (const char* url :
       {"tcp://1.2.3.4:5", "udp://localhost", "udp://host:99999", "udpout://:14550", "14550"}) {
    auto link = MavlinkVehicleLink::open(url);
    ASSERT_FALSE(link) << url;
    EXPECT_NE(link.error().message.find(url), std::string::npos) << link.error().message;
  }
}

}  // namespace
}  // namespace nadir::mavlink
