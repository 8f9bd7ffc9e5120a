// Frames of the simulated world: body/camera/world rotations and the image
// orientation of world lines (conventions in frames.h).
#include "engine/sim/frames.h"

#include <Eigen/Geometry>
#include <cmath>

namespace nadir::sim {
namespace {
constexpr double kDegToRad = M_PI / 180.0;
}

Eigen::Matrix3d world_from_body(const UavPose& pose) {
  // Aerospace rotation into NED, then NED -> ENU (swap x/y, flip z).
  const Eigen::Matrix3d ned_from_body =
      (Eigen::AngleAxisd(pose.yaw_deg * kDegToRad, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(pose.pitch_deg * kDegToRad, Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(pose.roll_deg * kDegToRad, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  Eigen::Matrix3d enu_from_ned;
  enu_from_ned << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return enu_from_ned * ned_from_body;
}

Eigen::Matrix3d body_from_nadir_camera() {
  // Columns: the camera axes expressed in the body frame.
  Eigen::Matrix3d m;
  m << 0, -1, 0,  //
      1, 0, 0,    //
      0, 0, 1;
  return m;
}

CameraPose nadir_camera_pose(const UavPose& pose, const Eigen::Vector3d& offset_body_m) {
  const Eigen::Matrix3d wb = world_from_body(pose);
  CameraPose camera;
  camera.world_from_camera = wb * body_from_nadir_camera();
  camera.position_m = pose.position_m + wb * offset_body_m;
  return camera;
}

CameraPose stereo_left_pose(const UavPose& pose, double baseline_m) {
  return nadir_camera_pose(pose, Eigen::Vector3d(0, -0.5 * baseline_m, 0));
}

CameraPose stereo_right_pose(const UavPose& pose, double baseline_m) {
  return nadir_camera_pose(pose, Eigen::Vector3d(0, 0.5 * baseline_m, 0));
}

Eigen::Vector3d world_to_camera(const CameraPose& camera, const Eigen::Vector3d& point_world) {
  return camera.world_from_camera.transpose() * (point_world - camera.position_m);
}

Eigen::Vector3d camera_to_world(const CameraPose& camera, const Eigen::Vector3d& point_camera) {
  return camera.world_from_camera * point_camera + camera.position_m;
}

double wrap_orientation_deg(double angle_deg) {
  double a = std::fmod(angle_deg, 180.0);
  if (a < 0) a += 180.0;
  if (a >= 180.0) a -= 180.0;  // fmod of -tiny + 180 can round to 180
  return a;
}

double image_orientation_deg(const CameraPose& camera, const Eigen::Vector3d& point_world,
                             const Eigen::Vector3d& direction_world) {
  // Differentiate the projection at the point: image velocity of a point
  // moving along the line (well defined even when the line leaves the view).
  const Eigen::Vector3d p = world_to_camera(camera, point_world);
  const Eigen::Vector3d d = camera.world_from_camera.transpose() * direction_world;
  const double du = (d.x() * p.z() - p.x() * d.z()) / (p.z() * p.z());
  const double dv = (d.y() * p.z() - p.y() * d.z()) / (p.z() * p.z());
  return wrap_orientation_deg(std::atan2(dv, du) / kDegToRad);
}

double orientation_of_bearing_deg(double bearing_deg, double yaw_deg) {
  return wrap_orientation_deg(bearing_deg - yaw_deg + 90.0);
}

double bearing_of_orientation_deg(double orientation_deg, double yaw_deg) {
  return wrap_orientation_deg(orientation_deg + yaw_deg - 90.0);
}

double expected_orientation_change_deg(double yaw_change_deg) {
  double d = wrap_orientation_deg(-yaw_change_deg);
  if (d > 90.0) d -= 180.0;
  return d;
}

Eigen::Vector3d bearing_direction(double bearing_deg) {
  return Eigen::Vector3d(std::sin(bearing_deg * kDegToRad), std::cos(bearing_deg * kDegToRad), 0);
}

}  // namespace nadir::sim
