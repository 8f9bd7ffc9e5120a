// A scripted vehicle for the GroundLink tests: frames what an autopilot
// would send, and reads back what the ground station sent it.
#pragma once

#include <vector>

#include "mission/mavlink/ground_link.h"
#include "mission/mavlink/mavlink_enums.h"
#include "mission/mavlink/messages.h"

namespace nadir::mavlink::testing {

class FakeVehicle {
 public:
  explicit FakeVehicle(GroundLink& link, std::uint8_t sysid = 1)
      : link_(link), encoder_(sysid, 1) {}

  void send(const Payload& p, double now_s) {
    std::vector<std::uint8_t> d;
    encoder_.append(d, p);
    link_.on_datagram(d.data(), d.size(), now_s);
  }
  void heartbeat(double now_s, std::uint32_t mode = kCopterGuided, bool armed = true) {
    Heartbeat h;
    h.type = kMavTypeQuadrotor;
    h.autopilot = kMavAutopilotArdupilotmega;
    h.base_mode = kModeFlagCustomModeEnabled | (armed ? kModeFlagSafetyArmed : 0);
    h.custom_mode = mode;
    h.system_status = kMavStateActive;
    send(encode(h), now_s);
  }
  void position(double north_m, double east_m, double altitude_m, double now_s) {
    LocalPositionNed p;
    p.x_m = float(north_m);
    p.y_m = float(east_m);
    p.z_m = float(-altitude_m);
    send(encode(p), now_s);
  }
  void winch(double line_m, double tension_kg, double now_s) {
    WinchStatus w;
    w.line_length_m = float(line_m);
    w.tension_kg = float(tension_kg);
    send(encode(w), now_s);
  }
  void ack(std::uint16_t command, std::uint8_t result, double now_s) {
    CommandAck a;
    a.command = command;
    a.result = result;
    a.target_system = 255;
    a.target_component = 190;
    send(encode(a), now_s);
  }

  // Ticks the link and parses what it sent.
  std::vector<Frame> tick(double now_s) {
    link_.tick(now_s);
    return sent();
  }
  std::vector<Frame> sent() {
    std::vector<Frame> frames;
    for (const auto& d : link_.take_outgoing()) {
      parser_.feed(d.data(), d.size(), frames);
      parser_.end_of_datagram(frames);
    }
    return frames;
  }
  static std::vector<CommandLong> commands(const std::vector<Frame>& frames) {
    std::vector<CommandLong> out;
    for (const Frame& f : frames)
      if (auto c = decode_command_long(f)) out.push_back(*c);
    return out;
  }

 private:
  GroundLink& link_;
  FrameEncoder encoder_;
  Parser parser_;
};

inline int count_events(const std::vector<VehicleLinkEvent>& events, LinkEventKind kind) {
  int n = 0;
  for (const auto& e : events) n += e.kind == kind;
  return n;
}

}  // namespace nadir::mavlink::testing
