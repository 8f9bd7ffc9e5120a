// Reference frames of the simulated world and the maps between them: world,
// UAV body, nadir cameras, and how a world line appears in a nadir image.
#pragma once

#include <Eigen/Core>

namespace nadir::sim {

// Frame conventions (all lengths in metres, angles in degrees):
//
// World:  X east, Y north, Z up; Z = 0 is the ground datum.
// Bearing / yaw: measured from north, clockwise positive seen from above
//   (aviation), so bearing 90 = east. A UAV at yaw_deg points its nose along
//   (sin yaw, cos yaw, 0).
// UAV body: x forward (nose), y right, z down (FRD). world_from_body applies
//   roll about x, then pitch about y, then yaw about z (aerospace order);
//   pitch > 0 is nose up, roll > 0 is right side down.
// Nadir cameras (the stereo rig and the tracking camera): OpenCV camera frame
//   x right, y down, z forward (optical axis). They look straight down when
//   roll = pitch = 0, with image +x (columns) along the vehicle's right and
//   image -y (up in the image) along the vehicle's nose:
//   camera x = body y, camera y = -body x, camera z = body z.
// Stereo rig: centred on the UAV position; the left (reference) camera sits
//   at -baseline/2 along camera x, the right one at +baseline/2.
//
// Image orientation of a line: the angle of its projected direction from the
// +column axis towards the +row axis, in [0, 180); 0 = parallel to the image
// rows = parallel to the stereo baseline. For a level nadir camera a world
// line of bearing b seen from yaw y lies at
//     orientation = (b - y + 90) mod 180,
// so a north-south line is at 90 deg at yaw 0 and at 45 deg at yaw 45.
// A yaw change of +dyaw therefore moves every line by -dyaw in the image:
//     orientation_after = orientation_before - dyaw   (mod 180)
// (expected_orientation_change_deg below).

struct UavPose {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world, Z = altitude
  double yaw_deg = 0;
  double pitch_deg = 0;
  double roll_deg = 0;
};

// A camera's pose: camera frame -> world frame.
struct CameraPose {
  Eigen::Matrix3d world_from_camera = Eigen::Matrix3d::Identity();
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // optical centre, world
};

// Rotation mapping body (FRD) vectors to world (ENU) vectors.
Eigen::Matrix3d world_from_body(const UavPose& pose);

// Rotation mapping nadir camera vectors to body vectors (constant).
Eigen::Matrix3d body_from_nadir_camera();

// A nadir camera mounted at offset_body_m (body frame) from the UAV position.
CameraPose nadir_camera_pose(const UavPose& pose,
                             const Eigen::Vector3d& offset_body_m = Eigen::Vector3d::Zero());

// The rig's left / right cameras (at -/+ baseline/2 along camera x).
CameraPose stereo_left_pose(const UavPose& pose, double baseline_m);
CameraPose stereo_right_pose(const UavPose& pose, double baseline_m);

Eigen::Vector3d world_to_camera(const CameraPose& camera, const Eigen::Vector3d& point_world);
Eigen::Vector3d camera_to_world(const CameraPose& camera, const Eigen::Vector3d& point_camera);

// Wraps any angle into [0, 180).
double wrap_orientation_deg(double angle_deg);

// Orientation in the image of the world line through point_world along
// direction_world, as seen by a camera (exact projection, any roll/pitch).
// Uses normalised image coordinates, so it holds for any pinhole with square
// pixels. The point must be in front of the camera.
double image_orientation_deg(const CameraPose& camera, const Eigen::Vector3d& point_world,
                             const Eigen::Vector3d& direction_world);

// Level-camera shortcuts: orientation of a world bearing seen from a yaw, and
// back.
double orientation_of_bearing_deg(double bearing_deg, double yaw_deg);
double bearing_of_orientation_deg(double orientation_deg, double yaw_deg);

// How the image orientation of every line changes when the UAV yaws by
// yaw_change_deg (level cameras): -yaw_change_deg, wrapped to (-90, 90].
double expected_orientation_change_deg(double yaw_change_deg);

// Unit vector of a horizontal bearing in the world frame.
Eigen::Vector3d bearing_direction(double bearing_deg);

}  // namespace nadir::sim
