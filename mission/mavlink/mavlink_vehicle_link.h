// MavlinkVehicleLink: the VehicleLink to a MAVLink 2 autopilot over UDP.
// A thread of its own polls the socket and runs the GroundLink protocol
// (heartbeats, retries, link loss), so neither the console's frame loop nor
// a headless mission ever waits on the network: commands are queued, state()
// is a snapshot.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/common/expected.h"
#include "mission/mavlink/ground_link.h"
#include "mission/mavlink/udp_socket.h"

namespace nadir::mavlink {

struct MavlinkLinkOptions {
  GroundLinkOptions protocol;
  int poll_ms = 10;  // the thread's longest wait for a datagram
  // Called on the link's thread for every event (e.g. to print it); the
  // events are kept for take_link_events() as well.
  std::function<void(const VehicleLinkEvent&)> on_event;
};

class MavlinkVehicleLink : public VehicleLink {
 public:
  // `url`: udp://HOST:PORT (listen there), udpin://, udpout:// (udp_socket.h).
  static Expected<std::unique_ptr<MavlinkVehicleLink>> open(const std::string& url,
                                                            MavlinkLinkOptions options = {});
  ~MavlinkVehicleLink() override;

  VehicleState state() const override;
  void command_yaw(double yaw_deg) override;
  void command_lower(bool lower) override;
  void command_retract() override;
  void command_centering(double north_m, double east_m) override;
  void command_move_to(double north_m, double east_m) override;
  void step(double) override {}  // the vehicle moves by itself
  std::vector<VehicleLinkEvent> take_link_events() override;

  // Waits (blocking; for start-up only) until the vehicle's first heartbeat,
  // at most timeout_s. False if none came.
  bool wait_for_vehicle(double timeout_s) const;
  // Simulator only (sim-vehicle): where the simulated robot is, and its drive.
  std::optional<SimRobotReport> sim_robot() const;
  void drive_sim_robot(double forward_m_s, double turn_deg_s);
  void request_sim_step(double vehicle_time_s);
  ParserStats parser_stats() const;
  int local_port() const { return local_port_; }
  static double now_s();  // the link's clock: steady, seconds

 private:
  MavlinkVehicleLink(UdpSocket socket, MavlinkLinkOptions options, std::string url);
  void run();
  void flush_locked();

  static constexpr std::size_t kMaxKeptEvents = 10000;
  UdpSocket socket_;
  MavlinkLinkOptions options_;
  int local_port_ = 0;
  mutable std::mutex mutex_;
  GroundLink link_;
  std::vector<VehicleLinkEvent> events_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace nadir::mavlink
