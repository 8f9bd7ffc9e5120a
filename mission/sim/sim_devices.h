// SimDevices: the simulated world behind the mission's device interfaces —
// the UAV and winch (Vehicle), the stereo rig (StereoSource, through the real
// stereo pipeline) and the nadir camera with the tag tracker (TrackSource).
// The embedded default: a whole mission runs with no hardware.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "engine/common/expected.h"
#include "mission/mission.h"

namespace nadir {

struct SimDevicesOptions {
  std::string scene = "mission_default";  // name in assets/scenes or a JSON file
  std::uint64_t seed = 1;
  bool vibration = false;
};

class SimDevices {
 public:
  static Expected<std::unique_ptr<SimDevices>> create(const SimDevicesOptions& options);
  virtual ~SimDevices() = default;

  virtual MissionDevices devices() = 0;
  // The operator's arrow keys (or a script): drive the robot once it is on
  // the ground. Speeds in m/s and deg/s (positive turns right).
  virtual void drive_robot(double forward_m_s, double turn_deg_s) = 0;
  // The scene as JSON, for the mission's record.
  virtual std::string scene_json() const = 0;
};

}  // namespace nadir
