// SimDevices: the simulated world behind the mission's device interfaces —
// the UAV and winch (VehicleLink), the stereo rig (StereoSource, through the
// real stereo pipeline) and the nadir camera with the tag tracker
// (TrackSource). The embedded default: a whole mission runs with no
// hardware. Or the cameras alone, rendering from the pose a vehicle link
// reports (the simulated vehicle runs as its own process: sim-vehicle).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "engine/common/expected.h"
#include "engine/sim/world.h"
#include "mission/mavlink/sim_robot_report.h"
#include "mission/mission.h"
#include "mission/resume_point.h"

namespace nadir {

struct SimDevicesOptions {
  std::string scene = "mission_default";  // name in assets/scenes or a JSON file
  std::uint64_t seed = 1;
  bool vibration = false;
};

// A vehicle in another process: its link, where it reports the simulated
// robot, and how to drive that robot.
struct RemoteSimVehicle {
  VehicleLink* link = nullptr;
  std::function<std::optional<mavlink::SimRobotReport>()> robot;
  std::function<void(double forward_m_s, double turn_deg_s)> drive;
};

class SimDevices {
 public:
  // Everything in process.
  static Expected<std::unique_ptr<SimDevices>> create(const SimDevicesOptions& options);
  // The cameras only, over the same scene (and seed) as the remote vehicle's:
  // every capture renders from the pose and robot the link last reported.
  static Expected<std::unique_ptr<SimDevices>> create_cameras(const SimDevicesOptions& options,
                                                              RemoteSimVehicle vehicle);
  virtual ~SimDevices() = default;

  virtual MissionDevices devices() = 0;
  // The operator's arrow keys (or a script): drive the robot once it is on
  // the ground. Speeds in m/s and deg/s (positive turns right).
  virtual void drive_robot(double forward_m_s, double turn_deg_s) = 0;
  // Puts the simulated world back where a resumed mission last saw it (the
  // UAV's position, yaw and tether; the robot stowed, hanging or on the
  // ground where it was last detected). Cameras behind a remote vehicle
  // have nothing to restore: the vehicle process kept its state.
  virtual void restore(const ResumePoint& point) = 0;
  // The scene as JSON, for the mission's record.
  virtual std::string scene_json() const = 0;
  // The simulator's truth of the robot's last touch-down (experiments and
  // summaries only); nothing when the vehicle runs in another process.
  virtual std::optional<sim::RobotPose> touchdown_truth() const = 0;
};

// The scene's world, as both the in-process devices and sim-vehicle build it.
Expected<sim::World> build_sim_world(const SimDevicesOptions& options);

}  // namespace nadir
