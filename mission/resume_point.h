// ResumePoint: where a recorded mission last saw its vehicle and robot, so a
// resume can put restarted (simulated) devices back there. A real UAV and
// robot are still where the mission left them; a restarted simulator is
// not: its UAV is back at the scene's start and its robot stowed, so after a
// resume in Track the camera would never see the robot again.
#pragma once

#include "mission/devices.h"
#include "mission/recorded_mission.h"

namespace nadir {

enum class RobotPlace { Stowed, Hanging, OnGround };

struct ResumePoint {
  bool has_vehicle = false;  // a telemetry sample was archived
  VehicleState vehicle;      // the last one
  RobotPlace robot = RobotPlace::Stowed;
  // Where the robot is on the ground (world frame): the last detection
  // (the UAV's archived position plus the tracker's offset), else where it
  // touched down.
  bool robot_position_known = false;
  double robot_east_m = 0, robot_north_m = 0;
  // Its heading is not archived: the UAV's yaw at touch-down (a hanging
  // robot faces the UAV's nose, and keeps that heading when it sits down).
  double robot_heading_deg = 0;
};

ResumePoint resume_point(const RecordedMission& mission);

}  // namespace nadir
