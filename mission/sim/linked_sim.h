// The simulator's cameras flown by a vehicle over MAVLink: opens the link
// (udp://HOST:PORT), waits for the vehicle to show itself, and builds the
// local simulated cameras that render from the pose (and the simulated
// robot) the link reports. For `nadir-cli mission --sim --vehicle` and the
// console's --vehicle against `nadir-cli sim-vehicle`.
#pragma once

#include <memory>
#include <string>

#include "engine/common/expected.h"
#include "mission/mavlink/mavlink_vehicle_link.h"
#include "mission/sim/sim_devices.h"

namespace nadir {

struct LinkedSim {
  std::unique_ptr<mavlink::MavlinkVehicleLink> link;
  std::unique_ptr<SimDevices> devices;  // devices().vehicle is the link
};

// Opens the link and the cameras. With wait_s > 0, waits that long for the
// vehicle's heartbeat and its first SIM_ROBOT report, and fails (saying
// what is missing) without them or when the vehicle is not in GUIDED.
Expected<LinkedSim> open_linked_sim(const std::string& url, const SimDevicesOptions& scene,
                                    mavlink::MavlinkLinkOptions options, double wait_s);

// The clock of a mission whose vehicle is behind a link: it moves with the
// vehicle's own clock (its reports' time), so a simulated vehicle slower or
// faster than real time (sim-vehicle --speed) and one paused or cut off
// hold the mission's timers with it. Against a simulator in lockstep each
// tick asks it to advance one tick and waits for it (at most wait_s);
// otherwise each tick waits for the wall clock.
class LinkedMissionClock {
 public:
  explicit LinkedMissionClock(mavlink::MavlinkVehicleLink& link, double wait_s = 1.0);
  double next_dt_s(double tick_s);

 private:
  mavlink::MavlinkVehicleLink& link_;
  double wait_s_;
  bool started_ = false;
  double last_vehicle_s_ = 0, target_s_ = 0, next_wall_s_ = 0;
};

// One line for a terminal: "[link  12.3 s] accepted  Yaw to 45.0 deg: accepted".
std::string link_event_line(const VehicleLinkEvent& event, double since_s);

}  // namespace nadir
