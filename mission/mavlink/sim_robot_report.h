// Simulator-only messages between the console and `nadir-cli sim-vehicle`:
// the simulated robot's state and pose, so the console's local simulated
// cameras can draw it (DEBUG_FLOAT_ARRAY named "SIM_ROBOT"), and the
// operator's drive commands for it (MANUAL_CONTROL addressed to the robot's
// own system id). A real vehicle sends neither; a real robot is only seen
// through the nadir camera.
#pragma once

#include <optional>

#include "mission/mavlink/messages.h"

namespace nadir::mavlink {

inline constexpr const char* kSimRobotName = "SIM_ROBOT";
inline constexpr std::uint16_t kSimRobotArrayId = 1;
inline constexpr std::uint8_t kSimRobotSystemId = 2;
// MANUAL_CONTROL full scale (1000) for the robot's drive.
inline constexpr double kSimRobotFullSpeedMS = 0.5;
inline constexpr double kSimRobotFullTurnDegS = 100;

struct SimRobotReport {
  double time_s = 0;  // the simulator's clock
  int state = 0;      // 0 stowed on the UAV, 1 hanging on the tether, 2 on the ground
  double east_m = 0, north_m = 0, heading_deg = 0;  // base centre (world frame)
  bool lockstep = false;  // the simulator advances only when asked (SIM_STEP)
};

DebugFloatArray encode_sim_robot(const SimRobotReport& report);
std::optional<SimRobotReport> decode_sim_robot(const DebugFloatArray& message);

struct SimRobotDrive {
  double forward_m_s = 0;
  double turn_deg_s = 0;  // > 0 turns right
};
ManualControl encode_sim_robot_drive(const SimRobotDrive& drive);
SimRobotDrive decode_sim_robot_drive(const ManualControl& message);

// Lockstep (tests): "advance the simulated world to this time of its clock"
// as a NAMED_VALUE_FLOAT "SIM_STEP" whose time_boot_ms is the target.
inline constexpr const char* kSimStepName = "SIM_STEP";
NamedValueFloat encode_sim_step(double vehicle_time_s);
std::optional<double> decode_sim_step(const NamedValueFloat& message);

}  // namespace nadir::mavlink
