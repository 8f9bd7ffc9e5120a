// Rendering of the simulated world: the stereo pair and the nadir tracking
// camera as 8-bit BGR images (Lambert shading, shadows, sensor noise, motion
// blur under vibration). Two renderers give the same images: the projected-
// cell renderer (raster_view.h, the default) and the reference ray caster
// (ray_cast.h, also home of cast_ray for single rays).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/ray_cast.h"
#include "engine/sim/world.h"

namespace nadir::sim {

enum class RenderPath {
  kRaster,   // projected cells and bounding boxes (fast)
  kRayCast,  // one ray per pixel through everything (the reference)
};

struct RenderOptions {
  int threads = 1;          // row bands split across std::threads; output identical for any count
  std::uint32_t frame = 0;  // varies the sensor noise between frames
  bool noise = true;
  RenderPath path = RenderPath::kRaster;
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
