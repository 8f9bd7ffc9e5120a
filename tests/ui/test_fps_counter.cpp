// FpsCounter: frames per second over half-second windows, the first frame only starting the clock.
#include <gtest/gtest.h>

#include "ui/fps_counter.h"

namespace nadir::ui {
namespace {

TEST(FpsCounter, NothingBeforeHalfASecond) {
  FpsCounter c;
  EXPECT_EQ(c.fps(), 0);
  EXPECT_EQ(c.frames(), 0);
  c.frame(100.0);
  c.frame(100.2);
  c.frame(100.4);
  EXPECT_EQ(c.fps(), 0);
  EXPECT_EQ(c.frames(), 3);
}

TEST(FpsCounter, TenFramesPerSecond) {
  FpsCounter c;
  for (int k = 0; k <= 5; ++k) c.frame(k / 10.0);  // 0.0 .. 0.5: five intervals
  EXPECT_DOUBLE_EQ(c.fps(), 10.0);
  for (int k = 6; k <= 9; ++k) c.frame(k / 10.0);
  EXPECT_DOUBLE_EQ(c.fps(), 10.0);  // kept until the next window closes
  c.frame(1.0);
  EXPECT_DOUBLE_EQ(c.fps(), 10.0);
  EXPECT_EQ(c.frames(), 11);
}

TEST(FpsCounter, SixtyFramesPerSecond) {
  FpsCounter c;
  for (int k = 0; k <= 120; ++k) c.frame(5.0 + k / 60.0);
  EXPECT_NEAR(c.fps(), 60.0, 1e-6);
  EXPECT_EQ(c.frames(), 121);
}

TEST(FpsCounter, FollowsASlowdown) {
  FpsCounter c;
  for (int k = 0; k <= 30; ++k) c.frame(k / 60.0);  // half a second at 60
  EXPECT_NEAR(c.fps(), 60.0, 1e-6);
  c.frame(0.5 + 2.0);  // one frame after a two-second stall
  EXPECT_NEAR(c.fps(), 0.5, 1e-9);
  for (int k = 1; k <= 10; ++k) c.frame(2.5 + k / 20.0);  // 20 FPS
  EXPECT_NEAR(c.fps(), 20.0, 1e-6);
}

}  // namespace
}  // namespace nadir::ui
