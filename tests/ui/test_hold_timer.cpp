// Hold-to-confirm: fires once after a full second held, never on a tap,
// and needs a release before it fires again.
#include <gtest/gtest.h>

#include "ui/hold_button.h"

namespace nadir::ui {
namespace {

TEST(HoldTimer, FiresOnceAfterTheFullHold) {
  HoldTimer t;
  EXPECT_FALSE(t.update(true, 10.0));
  EXPECT_FALSE(t.update(true, 10.5));
  EXPECT_NEAR(t.progress(10.5), 0.5, 1e-6);
  EXPECT_FALSE(t.update(true, 10.99));
  EXPECT_TRUE(t.update(true, 11.0));
  EXPECT_FALSE(t.update(true, 11.5));  // still held: not again
  EXPECT_FALSE(t.update(true, 13.0));
}

TEST(HoldTimer, ReleaseStartsOver) {
  HoldTimer t;
  EXPECT_FALSE(t.update(true, 0.0));
  EXPECT_FALSE(t.update(true, 0.9));
  EXPECT_FALSE(t.update(false, 0.95));  // let go just before the end
  EXPECT_FLOAT_EQ(t.progress(0.95), 0);
  EXPECT_FALSE(t.update(true, 1.0));
  EXPECT_FALSE(t.update(true, 1.9));
  EXPECT_TRUE(t.update(true, 2.0));
  EXPECT_FALSE(t.update(false, 2.1));
  EXPECT_FALSE(t.update(true, 2.2));  // a new hold after the release
  EXPECT_TRUE(t.update(true, 3.2));
}

TEST(HoldTimer, ATapNeverFires) {
  HoldTimer t;
  for (int i = 0; i < 50; ++i) {
    EXPECT_FALSE(t.update(true, i * 1.0));  // one frame held
    EXPECT_FALSE(t.update(false, i * 1.0 + 0.02));
  }
}

}  // namespace
}  // namespace nadir::ui
