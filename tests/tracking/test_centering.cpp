// The centering controller on hand-computed sequences: deadband, hysteresis,
// spike rejection, low-pass, rate limit, magnitude limit and wind-down.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/tracking/centering.h"

namespace nadir {
namespace {

constexpr double kDt = 0.1;  // the mission's control period

// Defaults: deadband 0.15 m (release at 0.075 m), tau 0.8 s, 0.3 m/s, 2 m.
TEST(Centering, InsideTheDeadbandNothingIsCommanded) {
  CenteringController c;
  // 0.12 m off centre with +-0.02 m of jitter: never outside 0.15 m.
  for (int k = 0; k < 100; ++k) {
    const double jitter = (k % 2 ? 0.02 : -0.02);
    const CenteringCommand cmd = c.update(0.12 + jitter, 0.0, k * kDt);
    EXPECT_EQ(cmd.north_m, 0.0) << k;
    EXPECT_EQ(cmd.east_m, 0.0) << k;
    EXPECT_FALSE(cmd.correcting) << k;
  }
}

TEST(Centering, ConstantOffsetIsFollowedAtTheRateLimit) {
  // Robot 1 m north. By hand (a = dt / (tau + dt) = 1/9):
  //   t=0.0: first sample counts as 0 -> filtered 0, command 0
  //   t=0.1: the sample nearer 0 of (1, 1) = 1 -> filtered 1/9 = 0.111 < 0.15
  //   t=0.2: median 1 -> filtered 1 - (8/9)^2 = 0.210 > 0.15: correcting,
  //          the command moves 0.3 m/s * 0.1 s = 0.03 m
  //   and then 0.03 m per step while the filter stays ahead of it.
  CenteringController c;
  CenteringCommand cmd = c.update(1.0, 0.0, 0.0);
  EXPECT_EQ(cmd.north_m, 0.0);
  EXPECT_EQ(cmd.filtered_north_m, 0.0);
  cmd = c.update(1.0, 0.0, 0.1);
  EXPECT_NEAR(cmd.filtered_north_m, 1.0 / 9.0, 1e-12);
  EXPECT_FALSE(cmd.correcting);
  EXPECT_EQ(cmd.north_m, 0.0);
  cmd = c.update(1.0, 0.0, 0.2);
  EXPECT_NEAR(cmd.filtered_north_m, 1.0 - std::pow(8.0 / 9.0, 2), 1e-12);
  EXPECT_TRUE(cmd.correcting);
  EXPECT_NEAR(cmd.north_m, 0.03, 1e-12);
  for (int k = 3; k <= 25; ++k) {
    const double before = cmd.north_m;
    cmd = c.update(1.0, 0.0, k * kDt);
    EXPECT_NEAR(cmd.filtered_north_m, 1.0 - std::pow(8.0 / 9.0, k), 1e-9) << k;
    EXPECT_NEAR(cmd.north_m - before, 0.03, 1e-9) << "rate-limited at step " << k;
    EXPECT_LE(cmd.north_m, cmd.filtered_north_m + 1e-12);
    EXPECT_EQ(cmd.east_m, 0.0);
  }
  for (int k = 26; k <= 80; ++k) cmd = c.update(1.0, 0.0, k * kDt);
  EXPECT_NEAR(cmd.north_m, 1.0, 0.002);
}

TEST(Centering, RateLimitHoldsInAnyDirection) {
  // 3-4-5 offset: the step is limited along the diagonal, not per axis.
  CenteringController c;
  CenteringCommand prev;
  for (int k = 0; k < 60; ++k) {
    const CenteringCommand cmd = c.update(-0.6, 0.8, k * kDt);
    const double step = std::hypot(cmd.north_m - prev.north_m, cmd.east_m - prev.east_m);
    EXPECT_LE(step, 0.3 * kDt + 1e-12) << k;
    if (std::hypot(cmd.north_m, cmd.east_m) > 1e-9) {
      EXPECT_NEAR(cmd.north_m / cmd.east_m, -0.75, 1e-9) << "heads straight for the robot";
    }
    prev = cmd;
  }
}

TEST(Centering, HysteresisKeepsCorrectingUntilWellInside) {
  CenteringParams p;
  p.filter_time_constant_s = 1e-6;  // no low-pass: the median is the offset
  CenteringController c(p);
  double t = 0;
  for (int k = 0; k < 5; ++k, t += kDt) c.update(0.3, 0, t);
  EXPECT_TRUE(c.last().correcting);
  // 0.10 m is inside the deadband (0.15) but outside the release (0.075).
  for (int k = 0; k < 5; ++k, t += kDt) c.update(0.10, 0, t);
  EXPECT_TRUE(c.last().correcting);
  for (int k = 0; k < 5; ++k, t += kDt) c.update(0.05, 0, t);
  EXPECT_FALSE(c.last().correcting);
  // Back at 0.10 m from inside: no new correction.
  for (int k = 0; k < 5; ++k, t += kDt) c.update(0.10, 0, t);
  EXPECT_FALSE(c.last().correcting);
}

TEST(Centering, ASingleSpikeIsIgnoredEntirely) {
  CenteringController c;
  for (int k = 0; k < 10; ++k) c.update(0.0, 0.0, k * kDt);
  CenteringCommand cmd = c.update(5.0, -5.0, 1.0);  // one wild detection
  EXPECT_EQ(cmd.filtered_north_m, 0.0);
  for (int k = 11; k < 30; ++k) {
    cmd = c.update(0.0, 0.0, k * kDt);
    EXPECT_EQ(cmd.north_m, 0.0);
    EXPECT_EQ(cmd.east_m, 0.0);
  }
  // A first sample cannot start a correction either.
  CenteringController fresh;
  EXPECT_EQ(fresh.update(5.0, 5.0, 0.0).filtered_north_m, 0.0);
}

TEST(Centering, CommandIsCappedAndWindsDownWhenTheRobotIsLost) {
  CenteringParams p;
  p.max_rate_m_s = 10.0;  // reach the cap quickly
  CenteringController c(p);
  CenteringCommand cmd;
  for (int k = 0; k < 200; ++k) cmd = c.update(5.0, 0.0, k * kDt);
  EXPECT_NEAR(cmd.north_m, p.max_command_m, 1e-9);
  // Lost: back to zero at the rate limit (1 m per 0.1 s here), no jump.
  double t = 200 * kDt;
  cmd = c.update_lost(t);
  EXPECT_NEAR(cmd.north_m, 1.0, 1e-9);
  EXPECT_FALSE(cmd.correcting);
  cmd = c.update_lost(t + kDt);
  EXPECT_NEAR(cmd.north_m, 0.0, 1e-9);
  // A non-finite offset counts as lost.
  CenteringController d;
  for (int k = 0; k < 40; ++k) d.update(1.0, 0.0, k * kDt);
  const double before = d.last().north_m;
  cmd = d.update(std::nan(""), 0.0, 40 * kDt);
  EXPECT_NEAR(cmd.north_m, before - 0.03, 1e-9);
}

}  // namespace
}  // namespace nadir
