// SimVehicle: the simulated UAV, winch and robot behind the VehicleLink
// interface — in process (the embedded default), or driven by the simulated
// autopilot that speaks MAVLink for `nadir-cli sim-vehicle`. One World
// shared with the simulated cameras, guarded by a lock.
#pragma once

#include <mutex>
#include <optional>
#include <vector>

#include "engine/sim/world.h"
#include "mission/vehicle_link.h"

namespace nadir {

// The world and the lock that guards it.
struct SharedWorld {
  mutable std::mutex mutex;
  sim::World world;
  sim::World copy() const {
    std::lock_guard lock(mutex);
    return world;
  }
};

// The world's vehicle pose as the mission records it.
VehiclePoseRecord pose_record(const sim::World& world);

class SimVehicle : public VehicleLink {
 public:
  explicit SimVehicle(SharedWorld& shared) : shared_(shared) {}

  VehicleState state() const override;
  void command_yaw(double yaw_deg) override;
  // In process: pays out until the robot touches down, then stops.
  void command_lower(bool lower) override;
  void command_retract() override;
  void command_centering(double north_m, double east_m) override;
  void command_move_to(double north_m, double east_m) override;
  void step(double dt_s) override;
  std::vector<VehicleLinkEvent> take_link_events() override;

  // The robot's drive (the operator's arrow keys once it is on the ground).
  void drive(double forward_m_s, double turn_deg_s);

  // The winch as an autopilot's MAV_CMD_DO_WINCH drives it: release this much
  // more line (negative reels in), or run at a rate (> 0 pays out; 0 holds).
  // Either way the winch stops when the robot touches down (ground sense)
  // and the robot is lifted off when the line comes taut again.
  void winch_release(double length_m);
  void winch_rate(double rate_m_s);
  // Tension on the line, kilograms: the robot's weight while it hangs.
  double tether_tension_kg() const;
  static constexpr double kRobotMassKg = 6.0;
  // Where and how tilted the robot came to rest at its last touch-down
  // (the simulator's truth, for experiments; never for the mission).
  std::optional<sim::RobotPose> touchdown() const;

 private:
  enum class Winch { Hold, UntilTouchDown, Length, Rate, Retract };
  void record(VehicleCommand command, const std::string& text);
  void step_winch(sim::World& w, double dt_s);
  void touch_down_if_landed(sim::World& w);
  void lift_if_taut(sim::World& w);

  SharedWorld& shared_;
  Winch winch_ = Winch::Hold;
  double winch_rate_m_s_ = 0;
  double forward_m_s_ = 0, turn_deg_s_ = 0;
  std::optional<sim::RobotPose> touchdown_;
  std::vector<VehicleLinkEvent> events_;
};

}  // namespace nadir
