// The simulated cameras. Each capture takes a CameraView (a copy of the
// world and the UAV pose, made without holding anyone up) and renders on the
// caller's thread, so the frame loop never waits for a render.
#include "mission/sim/sim_cameras.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "engine/common/stopwatch.h"
#include "engine/sim/frames.h"
#include "engine/sim/pinhole.h"
#include "engine/sim/renderer.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"
#include "engine/tracking/centering.h"
#include "engine/tracking/robot_tracker.h"
#include "engine/tracking/tag_detector.h"
#include "mission/camera/track_observation.h"

namespace nadir {
namespace {

class SimStereoSource : public StereoSource {
 public:
  SimStereoSource(CameraViewSource view, const sim::SceneSpec& spec)
      : view_(std::move(view)),
        calibration_(make_ideal_stereo_rig(spec.stereo.width_px, spec.stereo.height_px,
                                           spec.stereo.hfov_deg, spec.stereo.baseline_m)),
        // From just under the highest cable to just past the ground below the hover.
        pipeline_(calibration_,
                  stereo_params_for_depth_range(calibration_, 0.8, spec.uav.altitude_m + 0.7)),
        baseline_m_(spec.stereo.baseline_m) {}

  Expected<StereoCapture> capture(const VehicleState&) override {
    auto view = view_();
    if (!view) return view.error();
    sim::RenderOptions options;
    options.threads = 2;
    options.frame = frame_++;
    // As sim::render_stereo draws the pair, from the view's UAV pose.
    const sim::Pinhole camera = sim::stereo_pinhole(view->world.spec);
    const cv::Mat left = sim::render_view(
        view->world, camera, sim::stereo_left_pose(view->uav, baseline_m_), options, 1);
    const cv::Mat right = sim::render_view(
        view->world, camera, sim::stereo_right_pose(view->uav, baseline_m_), options, 2);
    StereoTimings timings;
    auto cloud = pipeline_.compute(left, right, &timings);
    if (!cloud) return cloud.error();
    StereoCapture c;
    c.left_bgr = left;
    c.right_bgr = right;
    c.cloud = std::move(cloud).value();
    c.pose = view->pose;
    c.reference_camera_right_m = -0.5 * baseline_m_;
    c.stereo_ms = timings.total_ms;
    return c;
  }

 private:
  CameraViewSource view_;
  StereoCalibration calibration_;
  StereoPipeline pipeline_;
  double baseline_m_;
  std::uint32_t frame_ = 0;
};

// The nadir camera's view of `region` alone, full resolution: the same rays
// as those pixels of the whole frame (ray casting costs per pixel, so this
// is what lets tracking in the simulator keep up with the camera: a 1280x720
// frame takes ~0.2 s, the region around a tracked robot a fraction of it).
// With blur, the average over the exposure's sub-frame poses, as
// render_nadir does.
cv::Mat render_nadir_region(const CameraView& view, const sim::Pinhole& camera,
                            const cv::Rect& region, std::uint32_t frame_index) {
  const sim::World& world = view.world;
  sim::RenderOptions options;
  options.threads = 2;
  options.frame = frame_index;
  sim::Pinhole crop = camera;
  crop.width_px = region.width;
  crop.height_px = region.height;
  crop.cx_px = camera.cx_px - region.x;
  crop.cy_px = camera.cy_px - region.y;
  const sim::NadirCameraSpec& n = world.spec.nadir;
  if (!view.blur || n.blur_samples <= 1 || n.exposure_ms <= 0)
    return sim::render_view(world, crop, sim::nadir_camera_pose(view.uav), options, 3);
  options.noise = false;
  cv::Mat sum = cv::Mat::zeros(region.size(), CV_32FC3), sub, out;
  for (int k = 0; k < n.blur_samples; ++k) {
    const double dt = (double(k) / (n.blur_samples - 1) - 0.5) * n.exposure_ms * 1e-3;
    const sim::CameraPose pose = sim::nadir_camera_pose(world.uav.pose_at_offset(dt));
    sim::render_view(world, crop, pose, options, 3).convertTo(sub, CV_32FC3);
    sum += sub;
  }
  sum *= 1.0 / n.blur_samples;
  cv::Mat noise(sum.size(), CV_32FC3);
  cv::RNG rng(world.spec.seed * 2654435761u + frame_index);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, world.spec.lighting.noise_sigma_dn);
  sum += noise;
  sum.convertTo(out, CV_8UC3);
  return out;
}

// The whole frame at full resolution.
cv::Mat render_nadir_full(const CameraView& view, const sim::Pinhole& camera,
                          std::uint32_t frame_index) {
  sim::RenderOptions options;
  options.threads = 2;
  options.frame = frame_index;
  if (view.blur) return sim::render_nadir(view.world, options).image;  // from world.uav
  return sim::render_view(view.world, camera, sim::nadir_camera_pose(view.uav), options, 3);
}

// The whole view at a quarter of the resolution, scaled up: what the console
// shows around the full-resolution region the tracker reads.
cv::Mat render_nadir_background(const CameraView& view, const sim::Pinhole& camera) {
  constexpr int kScale = 4;
  sim::RenderOptions options;
  options.threads = 2;
  options.noise = false;
  const sim::Pinhole low = sim::pinhole_from_hfov(std::max(1, camera.width_px / kScale),
                                                  std::max(1, camera.height_px / kScale),
                                                  view.world.spec.nadir.hfov_deg);
  cv::Mat out;
  cv::resize(sim::render_view(view.world, low, sim::nadir_camera_pose(view.uav), options, 3), out,
             cv::Size(camera.width_px, camera.height_px), 0, 0, cv::INTER_LINEAR);
  return out;
}

// The nadir camera: renders the frame, follows the robot's tag with the
// temporal tracker (decoded, or kept by its appearance beyond decoding
// range) and turns its offset into a calm centering command.
class SimTrackSource : public TrackSource {
 public:
  SimTrackSource(CameraViewSource view, const sim::SceneSpec& spec, RobotTracker tracker)
      : view_(std::move(view)), spec_(spec), tracker_(std::move(tracker)) {}

  Expected<TrackObservation> observe(const VehicleState& vehicle) override {
    const Stopwatch watch;
    auto view = view_();
    if (!view) return view.error();
    const sim::Pinhole cam = sim::nadir_pinhole(view->world.spec);
    const cv::Size size(cam.width_px, cam.height_px);
    const double time_s = view->time_s;
    const std::uint32_t frame_index = frame_++;

    // Where the tag should appear, from what the vehicle reports (altitude,
    // tether): sizes the tracker's search under a cable when it has no track.
    const double robot_height_m = spec_.robot.size_m.z();
    const double range_m = vehicle.robot_on_ground ? vehicle.pose.altitude_m - robot_height_m
                                                   : std::max(0.3, vehicle.pose.tether_m);
    tracker_.set_expected_edge_px(cam.f_px * spec_.robot.tag_size_m / std::max(0.3, range_m));

    // Only what the tracker will look at is rendered at full resolution
    // (the rest, for the console, coarser and less often).
    cv::Rect region = tracker_.next_search_px(time_s, size);
    cv::Mat image;
    if (region.area() == 0 || region.area() > size.area() / 2) {
      image = render_nadir_full(*view, cam, frame_index);
      region = cv::Rect(cv::Point(0, 0), size);
      background_ = image;
      background_time_s_ = time_s;
    } else {
      if (background_.empty() || background_.size() != size ||
          std::abs(time_s - background_time_s_) >= kBackgroundRefreshS) {
        background_ = render_nadir_background(*view, cam);
        background_time_s_ = time_s;
      }
      image = background_.clone();
      render_nadir_region(*view, cam, region, frame_index).copyTo(image(region));
    }

    auto result = tracker_.track(image, time_s);
    if (!result) return result.error();
    const CameraIntrinsics intrinsics{cam.f_px,        cam.f_px,     cam.cx_px + 0.5,
                                      cam.cy_px + 0.5, cam.width_px, cam.height_px};
    const sim::UavPose& uav = view->uav;
    TrackObservation obs = observation_from_track(*result, intrinsics, spec_.robot.tag_size_m,
                                                  {uav.roll_deg, uav.pitch_deg, uav.yaw_deg},
                                                  centering_, time_s, std::move(image));
    obs.latency_ms = watch.elapsed_ms();
    return obs;
  }

 private:
  CameraViewSource view_;
  sim::SceneSpec spec_;
  RobotTracker tracker_;
  CenteringController centering_;
  std::uint32_t frame_ = 0;
  // The console's view outside the tracked region: refreshed this often.
  static constexpr double kBackgroundRefreshS = 1.0;
  cv::Mat background_;
  double background_time_s_ = -1e9;
};

}  // namespace

std::unique_ptr<StereoSource> make_sim_stereo_source(CameraViewSource view,
                                                     const sim::SceneSpec& spec) {
  return std::make_unique<SimStereoSource>(std::move(view), spec);
}

Expected<std::unique_ptr<TrackSource>> make_sim_track_source(CameraViewSource view,
                                                             const sim::SceneSpec& spec) {
  TagDetectorParams params;
  params.family = spec.robot.tag_family;
  params.tag_id = spec.robot.tag_id;
  auto detector = TagDetector::create(params);
  if (!detector) return detector.error();
  RobotTrackerParams tracker_params;
  // The tag and its ring (1.25 edges) and a little more: the tracker adds
  // the motion it could not predict (3 sigma of its misses). Every pixel
  // searched is ray-traced here.
  tracker_params.roi_scale = 1.6;
  auto tracker = RobotTracker::create(std::move(detector).value(), tracker_params);
  if (!tracker) return tracker.error();
  return std::unique_ptr<TrackSource>(
      std::make_unique<SimTrackSource>(std::move(view), spec, std::move(tracker).value()));
}

}  // namespace nadir
