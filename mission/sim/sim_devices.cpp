// The simulated devices: one World shared by the vehicle (stepped on the
// frame loop) and the cameras (rendering on worker threads from a copy taken
// under the lock, so neither waits for the other); or the cameras alone over
// a local copy of the scene, posed from a vehicle link.
#include "mission/sim/sim_devices.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/sim/scene.h"
#include "mission/sim/sim_cameras.h"
#include "mission/sim/sim_vehicle.h"

namespace nadir {
namespace {

// The simulated UAV flown (before the mission resumes: no camera renders,
// the robot stays stowed) to the archived position, yaw and tether.
void fly_to(sim::World& w, const VehiclePoseRecord& p) {
  w.uav.set_yaw(p.yaw_deg);
  w.uav.command_position(p.east_m, p.north_m);
  w.uav.command_tether(p.tether_m);
  w.robot.stow();
  for (double t = 0; t < 600; t += 0.1) {
    const sim::UavPose now = w.uav.pose();
    if (std::hypot(now.position_m.x() - p.east_m, now.position_m.y() - p.north_m) < 1e-3 &&
        std::abs(w.uav.tether_m() - p.tether_m) < 1e-3)
      break;
    w.uav.step(0.1);
  }
  w.uav.set_yaw(p.yaw_deg);
}

class InProcessDevices : public SimDevices {
 public:
  explicit InProcessDevices(sim::World world) {
    shared_.world = std::move(world);
    vehicle_ = std::make_unique<SimVehicle>(shared_);
  }
  Status make_cameras() {
    const SharedWorld* shared = &shared_;
    CameraViewSource view = [shared]() -> Expected<CameraView> {
      CameraView v;
      v.world = shared->copy();
      v.uav = v.world.uav.pose();
      v.pose = pose_record(v.world);
      v.time_s = v.world.uav.time_s();
      v.blur = v.world.uav.spec().vibration_enabled;
      return v;
    };
    const sim::SceneSpec& spec = shared_.world.spec;
    stereo_ = make_sim_stereo_source(view, spec);
    auto tracker = make_sim_track_source(view, spec);
    if (!tracker) return tracker.error();
    tracker_ = std::move(tracker).value();
    return Ok{};
  }
  MissionDevices devices() override { return {vehicle_.get(), stereo_.get(), tracker_.get()}; }
  void drive_robot(double forward_m_s, double turn_deg_s) override {
    vehicle_->drive(forward_m_s, turn_deg_s);
  }
  void restore(const ResumePoint& point) override {
    if (!point.has_vehicle) return;  // nothing moved yet
    std::lock_guard lock(shared_.mutex);
    sim::World& w = shared_.world;
    const VehiclePoseRecord& p = point.vehicle.pose;
    fly_to(w, p);
    w.uav.command_yaw(point.vehicle.commanded_yaw_deg);
    if (point.robot == RobotPlace::OnGround) {
      const double east = point.robot_position_known ? point.robot_east_m : p.east_m;
      const double north = point.robot_position_known ? point.robot_north_m : p.north_m;
      w.robot.place(w.terrain, east, north, point.robot_heading_deg);
    } else if (point.robot == RobotPlace::Hanging) {
      w.hang_robot(p.tether_m);
    } else {
      w.robot.stow();
    }
  }
  std::optional<sim::RobotPose> touchdown_truth() const override { return vehicle_->touchdown(); }
  std::string scene_json() const override {
    std::lock_guard lock(shared_.mutex);
    return sim::scene_to_json(shared_.world.spec).dump();
  }

 private:
  SharedWorld shared_;
  std::unique_ptr<SimVehicle> vehicle_;
  std::unique_ptr<StereoSource> stereo_;
  std::unique_ptr<TrackSource> tracker_;
};

// The swing of a hanging robot the simulated vehicle reports at (east, north):
// its offset from under the UAV over the line and robot (east, north; deg).
Eigen::Vector2d reported_swing_deg(const CameraView& v, const mavlink::SimRobotReport& robot,
                                   double tether_m) {
  const Eigen::Vector2d offset_m(robot.east_m - v.uav.position_m.x(),
                                 robot.north_m - v.uav.position_m.y());
  const double hanging_m = tether_m + v.world.robot.spec().size_m.z();
  if (!(hanging_m > 0) || offset_m.norm() < 1e-9) return Eigen::Vector2d::Zero();
  const double swing_deg = std::asin(std::min(1.0, offset_m.norm() / hanging_m)) * 180 / M_PI;
  return offset_m.normalized() * swing_deg;
}

// The scene as the link says it is now: the UAV where the vehicle reports
// itself, the robot where the simulated vehicle reports it.
Expected<CameraView> view_from_link(const sim::World& scene, const RemoteSimVehicle& remote) {
  const VehicleState s = remote.link->state();
  if (!s.link_ok)
    return Error{"vehicle link: " + link_unusable_reason(s) + "; no pose to render from"};
  const std::optional<mavlink::SimRobotReport> robot = remote.robot ? remote.robot() : std::nullopt;
  if (!robot)
    return Error{
        "vehicle link: no SIM_ROBOT report yet (the simulated cameras need "
        "nadir-cli sim-vehicle on the other end)"};
  CameraView v;
  v.world = scene;
  v.pose = s.pose;
  v.uav.position_m = Eigen::Vector3d(s.pose.east_m, s.pose.north_m, s.pose.altitude_m);
  v.uav.yaw_deg = s.pose.yaw_deg;
  v.uav.roll_deg = s.pose.roll_deg;
  v.uav.pitch_deg = s.pose.pitch_deg;
  v.time_s = robot->time_s;
  if (robot->state == 0) {
    v.world.robot.stow();
  } else if (robot->state == 1) {
    sim::UavPose level = v.uav;
    level.roll_deg = level.pitch_deg = 0;  // the line hangs from a gimbal-free winch
    v.world.robot.hang(level, s.pose.tether_m, reported_swing_deg(v, *robot, s.pose.tether_m));
  } else {
    v.world.robot.place(v.world.terrain, robot->east_m, robot->north_m, robot->heading_deg);
  }
  return v;
}

class LinkedCameras : public SimDevices {
 public:
  LinkedCameras(sim::World scene, RemoteSimVehicle remote)
      : scene_(std::move(scene)), remote_(std::move(remote)) {}
  Status make_cameras() {
    const sim::World* scene = &scene_;
    const RemoteSimVehicle* remote = &remote_;
    CameraViewSource view = [scene, remote] { return view_from_link(*scene, *remote); };
    stereo_ = make_sim_stereo_source(view, scene_.spec);
    auto tracker = make_sim_track_source(view, scene_.spec);
    if (!tracker) return tracker.error();
    tracker_ = std::move(tracker).value();
    return Ok{};
  }
  MissionDevices devices() override { return {remote_.link, stereo_.get(), tracker_.get()}; }
  void drive_robot(double forward_m_s, double turn_deg_s) override {
    if (remote_.drive) remote_.drive(forward_m_s, turn_deg_s);
  }
  void restore(const ResumePoint&) override {}
  std::string scene_json() const override { return sim::scene_to_json(scene_.spec).dump(); }
  std::optional<sim::RobotPose> touchdown_truth() const override { return std::nullopt; }

 private:
  const sim::World scene_;  // never stepped: each view copies it
  RemoteSimVehicle remote_;
  std::unique_ptr<StereoSource> stereo_;
  std::unique_ptr<TrackSource> tracker_;
};

}  // namespace

Expected<sim::World> build_sim_world(const SimDevicesOptions& options) {
  auto spec = sim::load_scene(options.scene);
  if (!spec) return spec.error();
  spec->seed = std::uint32_t(options.seed);
  spec->uav.vibration_enabled = options.vibration;
  return sim::World::build(*spec);
}

Expected<std::unique_ptr<SimDevices>> SimDevices::create(const SimDevicesOptions& options) {
  auto world = build_sim_world(options);
  if (!world) return world.error();
  auto devices = std::make_unique<InProcessDevices>(std::move(world).value());
  if (Status s = devices->make_cameras(); !s) return s.error();
  return std::unique_ptr<SimDevices>(std::move(devices));
}

Expected<std::unique_ptr<SimDevices>> SimDevices::create_cameras(const SimDevicesOptions& options,
                                                                 RemoteSimVehicle vehicle) {
  if (!vehicle.link) return Error{"simulated cameras: no vehicle link"};
  auto world = build_sim_world(options);
  if (!world) return world.error();
  auto devices = std::make_unique<LinkedCameras>(std::move(world).value(), std::move(vehicle));
  if (Status s = devices->make_cameras(); !s) return s.error();
  return std::unique_ptr<SimDevices>(std::move(devices));
}

}  // namespace nadir
