// The ground robot: a box with an AprilTag on top, stowed, hanging on the
// tether below the UAV, or resting on the terrain (tilting and dropping with
// it) and driven over it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "engine/sim/frames.h"

namespace nadir::sim {

class Terrain;

struct RobotSpec {
  // Length (forward), width, height. The top is light grey around the tag so
  // the tag's white border is complete (0.305 m tag36h11: 0.381 m with it).
  Eigen::Vector3d size_m{0.50, 0.40, 0.20};
  std::string tag_family = "tag36h11";  // tag36h11, tag25h9, tag16h5, tagStandard41h12
  int tag_id = 0;
  // AprilTag's tagsize: the edge between the detection corners (the outer
  // edge of the black border), as apriltag_detection_pose expects.
  double tag_size_m = 0.305;
};

enum class RobotState { kStowed, kHanging, kOnGround };

struct RobotPose {
  Eigen::Vector3d base_center_m = Eigen::Vector3d::Zero();  // centre of the bottom face
  // Robot frame -> world: x forward, y left, z up (out of the top face).
  Eigen::Matrix3d world_from_robot = Eigen::Matrix3d::Identity();
  double heading_deg = 0;  // compass bearing of the forward axis
  double tilt_deg = 0;     // angle between the robot's up axis and world up
};

class Robot {
 public:
  // Fails on an unknown tag family or an id outside it.
  static Expected<Robot> create(const RobotSpec& spec);

  void stow() { state_ = RobotState::kStowed; }
  // Top centre hangs tether_m from the UAV position along a line swung
  // swing_deg (east, north components) off the vertical, the robot's up axis
  // along the line, facing the UAV's nose; level and plumb below it at zero.
  void hang(const UavPose& uav, double tether_m,
            const Eigen::Vector2d& swing_deg = Eigen::Vector2d::Zero());
  // Sets the robot down at (x, y, heading) on the terrain: its wheels (the
  // footprint's corners) follow the ground; it is lifted where the ground
  // under its belly would pierce it.
  void place(std::shared_ptr<const Terrain> terrain, double x_m, double y_m, double heading_deg);
  // Drives on the ground (no-op unless on the ground). turn_deg_s > 0 turns
  // clockwise seen from above (to the right), like the compass heading.
  void drive(double forward_m_s, double turn_deg_s, double dt_s);

  RobotState state() const { return state_; }
  const RobotPose& pose() const { return pose_; }
  const RobotSpec& spec() const { return spec_; }

  // World positions of the tag centre and its 4 detection corners, in
  // AprilTag's order for an upright tag image (bottom-left, bottom-right,
  // top-right, top-left in tag image coordinates).
  Eigen::Vector3d tag_center_world() const;
  std::vector<Eigen::Vector3d> tag_corners_world() const;

  // The 8 corners of its box (world), for bounding it; meaningless stowed.
  std::array<Eigen::Vector3d, 8> box_corners_world() const;

  // Ray / box: nearest hit with its world normal and albedo.
  bool intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, double t_max,
                 double* t_hit, Eigen::Vector3d* normal, Eigen::Vector3f* albedo) const;

 private:
  void settle();

  RobotSpec spec_;
  RobotState state_ = RobotState::kStowed;
  RobotPose pose_;
  std::shared_ptr<const Terrain> terrain_;
  double x_m_ = 0, y_m_ = 0;
  // The tag image (with its white border), row-major, 0 or 255.
  int tag_cells_ = 0;         // total width in cells
  int tag_border_cells_ = 0;  // width at the outer black border (= tagsize)
  std::vector<unsigned char> tag_bits_;
};

}  // namespace nadir::sim
