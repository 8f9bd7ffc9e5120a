// Opening the link, then the cameras over the same scene.
#include "mission/sim/linked_sim.h"

#include <algorithm>
#include <chrono>
#include <thread>

namespace nadir {

Expected<LinkedSim> open_linked_sim(const std::string& url, const SimDevicesOptions& scene,
                                    mavlink::MavlinkLinkOptions options, double wait_s) {
  auto link = mavlink::MavlinkVehicleLink::open(url, std::move(options));
  if (!link) return link.error();
  mavlink::MavlinkVehicleLink* l = link->get();
  if (wait_s > 0) {
    if (!l->wait_for_vehicle(wait_s))
      return Error{"vehicle link " + url + ": no heartbeat from a vehicle within " +
                   std::to_string(int(wait_s)) + " s (is nadir-cli sim-vehicle sending there?)"};
    const double until = l->now_s() + wait_s;
    while (!l->sim_robot() && l->now_s() < until)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!l->sim_robot())
      return Error{"vehicle link " + url +
                   ": the vehicle sends no SIM_ROBOT report; the simulated cameras need "
                   "nadir-cli sim-vehicle (use real cameras with a real vehicle)"};
    const VehicleState s = l->state();
    if (!link_usable(s)) return Error{"vehicle link " + url + ": " + link_unusable_reason(s)};
  }
  RemoteSimVehicle remote;
  remote.link = l;
  remote.robot = [l] { return l->sim_robot(); };
  remote.drive = [l](double forward_m_s, double turn_deg_s) {
    l->drive_sim_robot(forward_m_s, turn_deg_s);
  };
  auto devices = SimDevices::create_cameras(scene, remote);
  if (!devices) return devices.error();
  return LinkedSim{std::move(link).value(), std::move(devices).value()};
}

LinkedMissionClock::LinkedMissionClock(mavlink::MavlinkVehicleLink& link, double wait_s)
    : link_(link), wait_s_(wait_s) {}

double LinkedMissionClock::next_dt_s(double tick_s) {
  using mavlink::MavlinkVehicleLink;
  if (!started_) {
    started_ = true;
    last_vehicle_s_ = target_s_ = link_.state().time_s;
    next_wall_s_ = MavlinkVehicleLink::now_s();
  }
  const auto robot = link_.sim_robot();
  if (robot && robot->lockstep) {
    target_s_ += tick_s;
    link_.request_sim_step(target_s_);
    const double until = MavlinkVehicleLink::now_s() + wait_s_;
    while (link_.state().time_s < target_s_ - 5e-4 && MavlinkVehicleLink::now_s() < until)
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    // Not there (the link is down): the next tick asks again from where it is.
    if (link_.state().time_s < target_s_ - 5e-4) target_s_ = link_.state().time_s;
  } else {
    next_wall_s_ += tick_s;
    const double wait = next_wall_s_ - MavlinkVehicleLink::now_s();
    if (wait > 0)
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
    else
      next_wall_s_ = MavlinkVehicleLink::now_s();  // late: do not catch up
  }
  const double now = link_.state().time_s;
  const double dt = std::max(0.0, now - last_vehicle_s_);  // a rebooted vehicle restarts at 0
  last_vehicle_s_ = now;
  return dt;
}

std::string link_event_line(const VehicleLinkEvent& e, double since_s) {
  char line[320];
  std::snprintf(line, sizeof line, "[link %7.1f s] %-13s %s", e.t_s - since_s,
                link_event_kind_name(e.kind), e.text.c_str());
  return line;
}

}  // namespace nadir
