// The SIM_ROBOT convention: data[0] state, [1] east, [2] north, [3] heading.
#include "mission/mavlink/sim_robot_report.h"

#include <algorithm>
#include <cmath>

namespace nadir::mavlink {

DebugFloatArray encode_sim_robot(const SimRobotReport& r) {
  DebugFloatArray m;
  m.time_usec = std::uint64_t(std::max(0.0, r.time_s) * 1e6);
  m.name = kSimRobotName;
  m.array_id = kSimRobotArrayId;
  m.data[0] = float(r.state);
  m.data[1] = float(r.east_m);
  m.data[2] = float(r.north_m);
  m.data[3] = float(r.heading_deg);
  m.data[4] = r.lockstep ? 1.0f : 0.0f;
  return m;
}

std::optional<SimRobotReport> decode_sim_robot(const DebugFloatArray& m) {
  if (m.name != kSimRobotName || m.array_id != kSimRobotArrayId) return std::nullopt;
  const int state = int(std::lround(m.data[0]));
  if (state < 0 || state > 2 || !std::isfinite(m.data[1]) || !std::isfinite(m.data[2]) ||
      !std::isfinite(m.data[3]))
    return std::nullopt;
  SimRobotReport r;
  r.time_s = double(m.time_usec) * 1e-6;
  r.state = state;
  r.east_m = m.data[1];
  r.north_m = m.data[2];
  r.heading_deg = m.data[3];
  r.lockstep = m.data[4] != 0;
  return r;
}

ManualControl encode_sim_robot_drive(const SimRobotDrive& d) {
  auto scale = [](double v, double full) {
    return std::int16_t(std::lround(std::clamp(v / full, -1.0, 1.0) * 1000));
  };
  ManualControl m;
  m.target = kSimRobotSystemId;
  m.x = scale(d.forward_m_s, kSimRobotFullSpeedMS);
  m.r = scale(d.turn_deg_s, kSimRobotFullTurnDegS);
  return m;
}

SimRobotDrive decode_sim_robot_drive(const ManualControl& m) {
  return {m.x / 1000.0 * kSimRobotFullSpeedMS, m.r / 1000.0 * kSimRobotFullTurnDegS};
}

NamedValueFloat encode_sim_step(double vehicle_time_s) {
  NamedValueFloat m;
  m.time_boot_ms = std::uint32_t(std::llround(std::clamp(vehicle_time_s, 0.0, 4.0e6) * 1000));
  m.name = kSimStepName;
  return m;
}

std::optional<double> decode_sim_step(const NamedValueFloat& m) {
  if (m.name != kSimStepName) return std::nullopt;
  return m.time_boot_ms * 1e-3;
}

}  // namespace nadir::mavlink
