// UAV: yaw follows commands at the yaw rate limit, sway and vibration switch
// off cleanly, the winch pays out at its speed.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/sim/uav.h"

namespace nadir::sim {
namespace {

UavSpec still() {
  UavSpec s;
  s.sway_enabled = false;
  s.vibration_enabled = false;
  return s;
}

TEST(Uav, YawConvergesAtYawRate) {
  Uav uav(still(), 1);
  uav.command_yaw(45);
  double peak_rate = 0, t_at_40 = -1;
  for (int k = 0; k < 600; ++k) {  // 6 s at 100 Hz
    uav.step(0.01);
    peak_rate = std::max(peak_rate, std::abs(uav.yaw_rate_deg_s()));
    if (t_at_40 < 0 && uav.yaw_deg() >= 40) t_at_40 = uav.time_s();
  }
  EXPECT_NEAR(uav.yaw_deg(), 45.0, 1e-6);
  EXPECT_NEAR(uav.yaw_rate_deg_s(), 0.0, 1e-9);
  EXPECT_LE(peak_rate, 20.0 + 1e-9);
  EXPECT_GT(peak_rate, 19.0);
  // 45 deg at 20 deg/s with 40 deg/s^2 ramps takes ~2.75 s; not instantly.
  EXPECT_GT(t_at_40, 1.8);
  EXPECT_LT(t_at_40, 3.0);
}

TEST(Uav, YawTakesShortWayAndNeverOvershoots) {
  UavSpec s = still();
  s.yaw_deg = 350;
  Uav uav(s, 1);
  uav.command_yaw(20);  // +30 through north
  double max_err = 0;
  for (int k = 0; k < 500; ++k) {
    uav.step(0.01);
    const double err = Uav::wrap180(uav.yaw_deg() - 20);
    max_err = std::max(max_err, err);  // > 0 would be overshoot
  }
  EXPECT_NEAR(uav.yaw_deg(), 20.0, 1e-6);
  EXPECT_LE(max_err, 1e-9);
}

TEST(Uav, SwayOffIsLevelAndOnIsBounded) {
  Uav off(still(), 3);
  for (int k = 0; k < 100; ++k) {
    off.step(0.05);
    EXPECT_EQ(off.pose().roll_deg, 0.0);
    EXPECT_EQ(off.pose().pitch_deg, 0.0);
  }
  UavSpec s = still();
  s.sway_enabled = true;
  s.sway_amplitude_deg = 1.0;
  Uav on(s, 3);
  double max_roll = 0;
  for (int k = 0; k < 400; ++k) {
    on.step(0.05);
    max_roll = std::max(max_roll, std::abs(on.pose().roll_deg));
  }
  EXPECT_GT(max_roll, 0.3);
  EXPECT_LE(max_roll, 1.0 + 1e-9);
}

TEST(Uav, VibrationIsFastAndSeeded) {
  UavSpec s = still();
  s.vibration_enabled = true;
  Uav a(s, 5), b(s, 5);
  a.step(0.37);
  b.step(0.37);
  EXPECT_EQ(a.pose().roll_deg, b.pose().roll_deg);
  EXPECT_NE(a.pose_at_offset(0.004).roll_deg, a.pose().roll_deg);
}

TEST(Uav, WinchPaysOutAtSpeed) {
  Uav uav(still(), 1);
  uav.command_tether(1.0);
  uav.step(2.0);
  EXPECT_NEAR(uav.tether_m(), 0.5, 1e-9);  // 0.25 m/s
  uav.step(4.0);
  EXPECT_NEAR(uav.tether_m(), 1.0, 1e-12);
}

}  // namespace
}  // namespace nadir::sim
