// The simulated devices: one World shared by the vehicle (stepped on the
// frame loop) and the cameras (rendering on worker threads from a copy taken
// under the lock, so neither waits for the other).
#include "mission/sim/sim_devices.h"

#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <vector>

#include "engine/common/stopwatch.h"
#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"
#include "engine/stereo/stereo_calibration.h"
#include "engine/stereo/stereo_pipeline.h"
#include "engine/tracking/centering.h"
#include "engine/tracking/geo_rectify.h"
#include "engine/tracking/robot_tracker.h"
#include "engine/tracking/tag_area_range.h"
#include "engine/tracking/tag_detector.h"
#include "engine/tracking/tag_pose.h"

namespace nadir {
namespace {

VehiclePoseRecord pose_record(const sim::World& world) {
  const sim::UavPose p = world.uav.pose();
  VehiclePoseRecord r;
  r.x_m = p.position_m.x();
  r.y_m = p.position_m.y();
  r.altitude_m = p.position_m.z();
  r.yaw_deg = p.yaw_deg;
  r.roll_deg = p.roll_deg;
  r.pitch_deg = p.pitch_deg;
  r.tether_m = world.uav.tether_m();
  return r;
}

// The world and the lock that guards it.
struct SharedWorld {
  mutable std::mutex mutex;
  sim::World world;
  sim::World copy() const {
    std::lock_guard lock(mutex);
    return world;
  }
};

class SimVehicle : public Vehicle {
 public:
  explicit SimVehicle(SharedWorld& shared) : shared_(shared) {}

  VehicleState state() const override {
    std::lock_guard lock(shared_.mutex);
    VehicleState s;
    s.pose = pose_record(shared_.world);
    s.commanded_yaw_deg = shared_.world.uav.yaw_target_deg();
    s.robot_on_ground = shared_.world.robot.state() == sim::RobotState::kOnGround;
    return s;
  }
  void command_yaw(double yaw_deg) override {
    std::lock_guard lock(shared_.mutex);
    shared_.world.uav.command_yaw(yaw_deg);
  }
  void command_lower(bool lower) override {
    std::lock_guard lock(shared_.mutex);
    sim::World& w = shared_.world;
    lowering_ = lower && w.robot.state() != sim::RobotState::kOnGround;
    if (lowering_ && w.robot.state() == sim::RobotState::kStowed) w.robot.hang(w.uav.pose(), 0.0);
    w.uav.command_tether(lowering_ ? w.uav.pose().position_m.z() + 1.0 : w.uav.tether_m());
  }
  void command_centering(double north_m, double east_m) override {
    std::lock_guard lock(shared_.mutex);
    const sim::UavPose p = shared_.world.uav.pose();
    shared_.world.uav.command_position(p.position_m.x() + east_m, p.position_m.y() + north_m);
  }
  void step(double dt_s) override {
    std::lock_guard lock(shared_.mutex);
    sim::World& w = shared_.world;
    w.step(dt_s);
    if (lowering_) touch_down_if_landed(w);
    if (w.robot.state() == sim::RobotState::kOnGround)
      w.robot.drive(forward_m_s_, turn_deg_s_, dt_s);
  }
  void drive(double forward_m_s, double turn_deg_s) {
    std::lock_guard lock(shared_.mutex);
    forward_m_s_ = forward_m_s;
    turn_deg_s_ = turn_deg_s;
  }

 private:
  // The hanging robot's base reached the ground: it sits down where it is.
  void touch_down_if_landed(sim::World& w) {
    const Eigen::Vector3d base = w.robot.pose().base_center_m;
    if (base.z() > w.terrain->height_m(base.x(), base.y()) + 0.005) return;
    w.robot.place(w.terrain, base.x(), base.y(), w.uav.pose().yaw_deg);
    w.uav.command_tether(w.uav.tether_m());
    lowering_ = false;
  }

  SharedWorld& shared_;
  bool lowering_ = false;
  double forward_m_s_ = 0, turn_deg_s_ = 0;
};

class SimStereoSource : public StereoSource {
 public:
  SimStereoSource(const SharedWorld& shared, const sim::SceneSpec& spec)
      : shared_(shared),
        calibration_(make_ideal_stereo_rig(spec.stereo.width_px, spec.stereo.height_px,
                                           spec.stereo.hfov_deg, spec.stereo.baseline_m)),
        // From just under the highest cable to just past the ground below the hover.
        pipeline_(calibration_, stereo_params_for_depth_range(calibration_, 0.8,
                                                               spec.uav.altitude_m + 0.7)),
        baseline_m_(spec.stereo.baseline_m) {}

  Expected<StereoCapture> capture(const VehicleState&) override {
    const sim::World world = shared_.copy();
    sim::RenderOptions options;
    options.threads = 2;
    options.frame = frame_++;
    const sim::StereoFrame frame = sim::render_stereo(world, options);
    StereoTimings timings;
    auto cloud = pipeline_.compute(frame.left, frame.right, &timings);
    if (!cloud) return cloud.error();
    StereoCapture c;
    c.left_bgr = frame.left;
    c.right_bgr = frame.right;
    c.cloud = std::move(cloud).value();
    c.pose = pose_record(world);
    c.reference_camera_right_m = -0.5 * baseline_m_;
    c.stereo_ms = timings.total_ms;
    return c;
  }

 private:
  const SharedWorld& shared_;
  StereoCalibration calibration_;
  StereoPipeline pipeline_;
  double baseline_m_;
  std::uint32_t frame_ = 0;
};

// The nadir camera: renders the frame, follows the robot's tag with the
// temporal tracker (decoded, or kept by its appearance beyond decoding
// range) and turns its offset into a calm centering command.
class SimTrackSource : public TrackSource {
 public:
  SimTrackSource(const SharedWorld& shared, const sim::SceneSpec& spec, TagDetector detector)
      : shared_(shared), spec_(spec) {
    auto tracker = RobotTracker::create(std::move(detector), RobotTrackerParams{});
    if (tracker)
      tracker_.emplace(std::move(tracker).value());
    else
      tracker_error_ = tracker.error();
  }

  Expected<TrackObservation> observe(const VehicleState&) override {
    const Stopwatch watch;
    if (!tracker_) return tracker_error_;
    const sim::World world = shared_.copy();
    sim::RenderOptions options;
    options.threads = 2;
    options.frame = frame_++;
    const sim::NadirFrame frame = sim::render_nadir(world, options);
    const double time_s = world.uav.time_s();
    auto result = tracker_->track(frame.image, time_s);
    if (!result) return result.error();
    TrackObservation obs;
    const sim::Pinhole& cam = frame.camera;
    const CameraIntrinsics intrinsics{cam.f_px,        cam.f_px,     cam.cx_px + 0.5,
                                      cam.cy_px + 0.5, cam.width_px, cam.height_px};
    if (result->seen()) {
      bool ranged = false;
      cv::Vec3d position;
      // The pose method needs corners; tracked corners come from the dark
      // square or the scaled appearance, decoded ones from the detector.
      if (auto pose = estimate_tag_pose(result->corners_px, intrinsics, spec_.robot.tag_size_m)) {
        position = pose->position_m;
        obs.range_m = pose->range_m;
        ranged = true;
      } else if (auto area = estimate_range_from_area(
                     result->area_px, result->center_px, cam.width_px, cam.height_px,
                     intrinsics.hfov_deg(), spec_.robot.tag_size_m)) {
        position = cv::Vec3d(area->offset_x_m, area->offset_y_m, area->center_range_m);
        obs.range_m = area->range_m;
        ranged = true;
      }
      if (ranged) {
        const LevelOffset level = rectify_to_level(
            position, {frame.uav_pose.roll_deg, frame.uav_pose.pitch_deg, frame.uav_pose.yaw_deg});
        obs.detected = true;
        obs.offset_x_m = position[0];
        obs.offset_y_m = position[1];
        obs.north_m = level.north_m;
        obs.east_m = level.east_m;
      }
    }
    const CenteringCommand cmd = obs.detected ? centering_.update(obs.north_m, obs.east_m, time_s)
                                              : centering_.update_lost(time_s);
    obs.command_north_m = cmd.north_m;
    obs.command_east_m = cmd.east_m;
    obs.frame_bgr = frame.image.clone();
    if (result->seen()) {
      std::vector<cv::Point> outline;
      for (const cv::Point2d& p : result->corners_px)
        outline.emplace_back(int(std::lround(p.x - 0.5)), int(std::lround(p.y - 0.5)));
      const cv::Scalar colour =
          result->state == TrackState::kDecoded ? cv::Scalar(0, 255, 0) : cv::Scalar(0, 255, 255);
      cv::polylines(obs.frame_bgr, outline, true, colour, 2, cv::LINE_AA);
    }
    obs.latency_ms = watch.elapsed_ms();
    return obs;
  }

 private:
  const SharedWorld& shared_;
  std::optional<RobotTracker> tracker_;
  Error tracker_error_;
  CenteringController centering_;
  sim::SceneSpec spec_;
  std::uint32_t frame_ = 0;
};

class SimDevicesImpl : public SimDevices {
 public:
  SimDevicesImpl(sim::World world, TagDetector detector) {
    shared_.world = std::move(world);
    const sim::SceneSpec& spec = shared_.world.spec;
    vehicle_ = std::make_unique<SimVehicle>(shared_);
    stereo_ = std::make_unique<SimStereoSource>(shared_, spec);
    tracker_ = std::make_unique<SimTrackSource>(shared_, spec, std::move(detector));
  }
  MissionDevices devices() override { return {vehicle_.get(), stereo_.get(), tracker_.get()}; }
  void drive_robot(double forward_m_s, double turn_deg_s) override {
    vehicle_->drive(forward_m_s, turn_deg_s);
  }
  std::string scene_json() const override {
    std::lock_guard lock(shared_.mutex);
    return sim::scene_to_json(shared_.world.spec).dump();
  }

 private:
  SharedWorld shared_;
  std::unique_ptr<SimVehicle> vehicle_;
  std::unique_ptr<SimStereoSource> stereo_;
  std::unique_ptr<SimTrackSource> tracker_;
};

}  // namespace

Expected<std::unique_ptr<SimDevices>> SimDevices::create(const SimDevicesOptions& options) {
  auto spec = sim::load_scene(options.scene);
  if (!spec) return spec.error();
  spec->seed = std::uint32_t(options.seed);
  spec->uav.vibration_enabled = options.vibration;
  auto world = sim::World::build(*spec);
  if (!world) return world.error();
  TagDetectorParams params;
  params.family = spec->robot.tag_family;
  params.tag_id = spec->robot.tag_id;
  auto detector = TagDetector::create(params);
  if (!detector) return detector.error();
  return std::unique_ptr<SimDevices>(
      std::make_unique<SimDevicesImpl>(std::move(world).value(), std::move(detector).value()));
}

}  // namespace nadir
