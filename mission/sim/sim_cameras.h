// The simulated stereo rig and nadir tracking camera: they render the world
// from a CameraView — in process, the shared world with its own UAV; behind
// a MAVLink link, a local copy of the scene with the UAV pose (and the
// simulated robot) that came over the link.
#pragma once

#include <functional>
#include <memory>

#include "engine/common/expected.h"
#include "engine/sim/world.h"
#include "mission/devices.h"

namespace nadir {

struct CameraView {
  sim::World world;        // terrain, cables and the robot where it is now
  sim::UavPose uav;        // the camera carrier's pose
  VehiclePoseRecord pose;  // what a capture is recorded with
  double time_s = 0;       // the vehicle's clock (the tracker's time base)
  // Motion blur from the sub-frame poses of world.uav (in process with
  // vibration on; a link carries no sub-frame poses).
  bool blur = false;
};
using CameraViewSource = std::function<Expected<CameraView>()>;

std::unique_ptr<StereoSource> make_sim_stereo_source(CameraViewSource view,
                                                     const sim::SceneSpec& spec);
// Fails on a tag family or id the detector does not know.
Expected<std::unique_ptr<TrackSource>> make_sim_track_source(CameraViewSource view,
                                                             const sim::SceneSpec& spec);

}  // namespace nadir
