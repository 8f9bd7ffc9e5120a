// The enumeration values of the common message set this console uses, and
// ArduPilot Copter's and PX4's flight-mode numbers (their custom_mode).
#pragma once

#include <cstdint>

namespace nadir::mavlink {

// MAV_TYPE, MAV_AUTOPILOT, MAV_STATE (HEARTBEAT).
inline constexpr std::uint8_t kMavTypeQuadrotor = 2;
inline constexpr std::uint8_t kMavTypeGcs = 6;
inline constexpr std::uint8_t kMavAutopilotArdupilotmega = 3;
inline constexpr std::uint8_t kMavAutopilotInvalid = 8;
inline constexpr std::uint8_t kMavAutopilotPx4 = 12;
inline constexpr std::uint8_t kMavStateStandby = 3;
inline constexpr std::uint8_t kMavStateActive = 4;

// MAV_MODE_FLAG (HEARTBEAT.base_mode).
inline constexpr std::uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr std::uint8_t kModeFlagGuidedEnabled = 8;
inline constexpr std::uint8_t kModeFlagStabilizeEnabled = 16;
inline constexpr std::uint8_t kModeFlagSafetyArmed = 128;

// MAV_COMPONENT.
inline constexpr std::uint8_t kCompAutopilot = 1;
inline constexpr std::uint8_t kCompMissionPlanner = 190;  // ground stations (QGC uses it too)

// MAV_CMD.
inline constexpr std::uint16_t kCmdConditionYaw = 115;
inline constexpr std::uint16_t kCmdDoWinch = 42600;

// WINCH_ACTIONS (MAV_CMD_DO_WINCH param2). ArduPilot implements these three.
inline constexpr int kWinchRelaxed = 0;
inline constexpr int kWinchRelativeLengthControl = 1;  // param3: line to release (m), < 0 retracts
inline constexpr int kWinchRateControl = 2;            // param4: rate (m/s), > 0 releases

// MAV_WINCH_STATUS_FLAG (WINCH_STATUS.status).
inline constexpr std::uint32_t kWinchStatusHealthy = 1;
inline constexpr std::uint32_t kWinchStatusFullyRetracted = 2;
inline constexpr std::uint32_t kWinchStatusMoving = 4;

// MAV_RESULT (COMMAND_ACK.result).
inline constexpr std::uint8_t kResultAccepted = 0;
inline constexpr std::uint8_t kResultTemporarilyRejected = 1;
inline constexpr std::uint8_t kResultDenied = 2;
inline constexpr std::uint8_t kResultUnsupported = 3;
inline constexpr std::uint8_t kResultFailed = 4;
inline constexpr std::uint8_t kResultInProgress = 5;
inline constexpr std::uint8_t kResultCancelled = 6;
const char* mav_result_name(int result);

// MAV_FRAME and POSITION_TARGET_TYPEMASK (SET_POSITION_TARGET_LOCAL_NED).
inline constexpr std::uint8_t kFrameLocalNed = 1;
// Position only: velocity, acceleration, yaw and yaw rate ignored.
inline constexpr std::uint16_t kTypeMaskPositionOnly = 0x0DF8;

// MAV_SEVERITY (STATUSTEXT).
inline constexpr std::uint8_t kSeverityWarning = 4;
inline constexpr std::uint8_t kSeverityNotice = 5;
inline constexpr std::uint8_t kSeverityInfo = 6;

// ArduPilot Copter flight modes (custom_mode with MAV_AUTOPILOT_ARDUPILOTMEGA).
inline constexpr std::uint32_t kCopterStabilize = 0;
inline constexpr std::uint32_t kCopterAltHold = 2;
inline constexpr std::uint32_t kCopterAuto = 3;
inline constexpr std::uint32_t kCopterGuided = 4;
inline constexpr std::uint32_t kCopterLoiter = 5;
inline constexpr std::uint32_t kCopterRtl = 6;
inline constexpr std::uint32_t kCopterLand = 9;
inline constexpr std::uint32_t kCopterPosHold = 16;
inline constexpr std::uint32_t kCopterBrake = 17;
// PX4: custom_mode bits 16-23 hold the main mode; 6 is OFFBOARD.
inline constexpr std::uint32_t kPx4MainModeOffboard = 6;

}  // namespace nadir::mavlink
