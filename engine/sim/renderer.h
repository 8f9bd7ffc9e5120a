// Ray-cast rendering of the simulated world: the stereo pair and the nadir
// tracking camera as 8-bit BGR images (Lambert shading, shadows, sensor noise,
// motion blur under vibration).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/world.h"

namespace nadir::sim {

enum class HitKind { kNone, kTerrain, kCable, kRobot };

struct RayHit {
  HitKind kind = HitKind::kNone;
  int index = -1;  // cable index for kCable
  double t = 0;    // distance along the (unit) ray
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3f albedo = Eigen::Vector3f::Zero();
};

// Nearest hit among terrain, cables and robot along origin + t * dir (dir unit).
RayHit cast_ray(const World& world, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir,
                double t_max = 1e4);

struct RenderOptions {
  int threads = 1;          // rows split across std::threads; output identical for any count
  std::uint32_t frame = 0;  // varies the sensor noise between frames
  bool noise = true;
};

Pinhole stereo_pinhole(const SceneSpec& spec);  // = make_ideal_stereo_rig's intrinsics
Pinhole nadir_pinhole(const SceneSpec& spec);

// One view, noise-free or with the scene's sensor noise (camera_id separates
// the noise of different cameras).
cv::Mat render_view(const World& world, const Pinhole& camera, const CameraPose& pose,
                    const RenderOptions& options, std::uint32_t camera_id);

struct StereoFrame {
  cv::Mat left, right;  // CV_8UC3 BGR
  CameraPose left_pose, right_pose;
  UavPose uav_pose;
  Pinhole camera;
};
// The stereo pair from the UAV's current pose.
StereoFrame render_stereo(const World& world, const RenderOptions& options = {});

struct NadirFrame {
  cv::Mat image;    // CV_8UC3 BGR
  CameraPose pose;  // at mid-exposure
  UavPose uav_pose;
  Pinhole camera;
};
// The tracking camera; with vibration on, the average of blur_samples
// sub-frame poses spread over the exposure.
NadirFrame render_nadir(const World& world, const RenderOptions& options = {});

}  // namespace nadir::sim
