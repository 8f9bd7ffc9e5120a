// The link's thread: receive (up to poll_ms), tick, send, hand events over.
#include "mission/mavlink/mavlink_vehicle_link.h"

#include <chrono>

namespace nadir::mavlink {

double MavlinkVehicleLink::now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

Expected<std::unique_ptr<MavlinkVehicleLink>> MavlinkVehicleLink::open(const std::string& url,
                                                                       MavlinkLinkOptions options) {
  auto endpoint = parse_udp_url(url, UdpMode::Listen);
  if (!endpoint) return endpoint.error();
  auto socket = UdpSocket::open(*endpoint);
  if (!socket) return socket.error();
  return std::unique_ptr<MavlinkVehicleLink>(
      new MavlinkVehicleLink(std::move(socket).value(), std::move(options), url));
}

MavlinkVehicleLink::MavlinkVehicleLink(UdpSocket socket, MavlinkLinkOptions options,
                                       std::string url)
    : socket_(std::move(socket)), options_(std::move(options)), link_(options_.protocol) {
  local_port_ = socket_.local_port();
  link_.set_endpoint_text(url);
  thread_ = std::thread([this] { run(); });
}

MavlinkVehicleLink::~MavlinkVehicleLink() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

// Sends what the protocol queued and moves its events out (caller holds the lock).
void MavlinkVehicleLink::flush_locked() {
  for (const auto& datagram : link_.take_outgoing()) socket_.send(datagram.data(), datagram.size());
  for (VehicleLinkEvent& e : link_.take_events()) {
    if (options_.on_event) options_.on_event(e);
    events_.push_back(std::move(e));
  }
  // Nobody collecting them (a mission that does not record link events):
  // keep the newest, do not grow without bound.
  if (events_.size() > kMaxKeptEvents)
    events_.erase(events_.begin(), events_.end() - long(kMaxKeptEvents));
}

void MavlinkVehicleLink::run() {
  std::vector<std::uint8_t> datagram;
  while (!stop_) {
    socket_.wait_readable(options_.poll_ms);  // without the lock: commands go out meanwhile
    std::lock_guard lock(mutex_);
    const double now = now_s();
    for (int n = 0; n < 64 && socket_.receive(datagram, 0); ++n)
      link_.on_datagram(datagram.data(), datagram.size(), now);
    link_.tick(now);
    flush_locked();
  }
}

VehicleState MavlinkVehicleLink::state() const {
  std::lock_guard lock(mutex_);
  return link_.state(now_s());
}

void MavlinkVehicleLink::command_yaw(double yaw_deg) {
  std::lock_guard lock(mutex_);
  link_.command_yaw(yaw_deg, now_s());
  flush_locked();
}

void MavlinkVehicleLink::command_lower(bool lower) {
  std::lock_guard lock(mutex_);
  link_.command_lower(lower, now_s());
  flush_locked();
}

void MavlinkVehicleLink::command_retract() {
  std::lock_guard lock(mutex_);
  link_.command_retract(now_s());
  flush_locked();
}

void MavlinkVehicleLink::command_centering(double north_m, double east_m) {
  std::lock_guard lock(mutex_);
  link_.command_offset(north_m, east_m, now_s());
  flush_locked();
}

void MavlinkVehicleLink::command_move_to(double north_m, double east_m) {
  std::lock_guard lock(mutex_);
  link_.command_position(north_m, east_m, now_s());
  flush_locked();
}

std::vector<VehicleLinkEvent> MavlinkVehicleLink::take_link_events() {
  std::lock_guard lock(mutex_);
  return std::exchange(events_, {});
}

bool MavlinkVehicleLink::wait_for_vehicle(double timeout_s) const {
  const double until = now_s() + timeout_s;
  while (now_s() < until) {
    if (state().link.heartbeat_seen) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return state().link.heartbeat_seen;
}

std::optional<SimRobotReport> MavlinkVehicleLink::sim_robot() const {
  std::lock_guard lock(mutex_);
  return link_.sim_robot();
}

void MavlinkVehicleLink::drive_sim_robot(double forward_m_s, double turn_deg_s) {
  std::lock_guard lock(mutex_);
  link_.drive_sim_robot(forward_m_s, turn_deg_s);
  flush_locked();
}

void MavlinkVehicleLink::request_sim_step(double vehicle_time_s) {
  std::lock_guard lock(mutex_);
  link_.request_sim_step(vehicle_time_s);
  flush_locked();
}

ParserStats MavlinkVehicleLink::parser_stats() const {
  std::lock_guard lock(mutex_);
  return link_.parser_stats();
}

}  // namespace nadir::mavlink
