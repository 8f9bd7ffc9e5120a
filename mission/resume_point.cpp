// The devices' last archived state, from a mission's events (resume_point.h).
#include "mission/resume_point.h"

#include <variant>

namespace nadir {

ResumePoint resume_point(const RecordedMission& mission) {
  ResumePoint p;
  for (const MissionEvent& e : mission.events) {
    if (const auto* t = std::get_if<ev::Telemetry>(&e.what)) {
      p.has_vehicle = true;
      p.vehicle = t->vehicle;
      if (t->vehicle.robot_on_ground && p.robot != RobotPlace::OnGround) {
        p.robot = RobotPlace::OnGround;
        p.robot_heading_deg = t->vehicle.pose.yaw_deg;
        p.robot_position_known = true;  // it sat down right below the UAV
        p.robot_east_m = t->vehicle.pose.east_m;
        p.robot_north_m = t->vehicle.pose.north_m;
      }
    } else if (const auto* l = std::get_if<ev::LowerProgress>(&e.what)) {
      if (l->phase == ev::LowerPhase::PayingOut && p.robot == RobotPlace::Stowed)
        p.robot = RobotPlace::Hanging;
    } else if (const auto* s = std::get_if<ev::TrackSample>(&e.what)) {
      // The tracker's offset is level and north-aligned, from the UAV.
      if (s->sample.detected && p.has_vehicle) {
        p.robot = RobotPlace::OnGround;
        p.robot_position_known = true;
        p.robot_east_m = p.vehicle.pose.east_m + s->sample.east_m;
        p.robot_north_m = p.vehicle.pose.north_m + s->sample.north_m;
      }
    }
  }
  return p;
}

}  // namespace nadir
