// compute_layout: the panels' rectangles, and that they tile the window without gaps or overlap.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "ui/layout.h"

namespace nadir::ui {
namespace {

std::array<Rect, 7> panels(const Layout& l) {
  return {l.alarms, l.mission, l.vehicle, l.scene, l.tracking, l.replay, l.status};
}

bool contains(const Rect& r, float x, float y) {
  return x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

// Every sample point of the window lies in exactly one panel, every panel
// lies inside the window, and the areas add up to the window's.
void expect_tiles(float width, float height, float alarm_height, float replay_height = 0) {
  SCOPED_TRACE(std::to_string(int(width)) + "x" + std::to_string(int(height)) + " alarms " +
               std::to_string(int(alarm_height)) + " replay " + std::to_string(int(replay_height)));
  const Layout l = compute_layout(width, height, alarm_height, replay_height);
  double area = 0;
  for (const Rect& r : panels(l)) {
    EXPECT_GE(r.w, 0);
    EXPECT_GE(r.h, 0);
    EXPECT_GE(r.x, 0);
    EXPECT_GE(r.y, 0);
    EXPECT_LE(r.x + r.w, width + 1e-3f);
    EXPECT_LE(r.y + r.h, height + 1e-3f);
    area += double(r.w) * double(r.h);
  }
  EXPECT_NEAR(area, double(width) * double(height), 1.0);
  int bad = 0;
  for (float y = 0.5f; y < height && bad < 5; y += 3)
    for (float x = 0.5f; x < width && bad < 5; x += 3) {
      int n = 0;
      for (const Rect& r : panels(l)) n += contains(r, x, y) ? 1 : 0;
      if (n != 1) {
        ADD_FAILURE() << "point (" << x << ", " << y << ") is in " << n << " panels";
        ++bad;
      }
    }
}

TEST(Layout, PanelsOf1600x900) {
  const Layout l = compute_layout(1600, 900, 40);
  // Left column 22 % (352), right 24 % (384), the scene the rest (864);
  // status 26 high; mission 62 % of the 834 px body.
  EXPECT_FLOAT_EQ(l.alarms.x, 0);
  EXPECT_FLOAT_EQ(l.alarms.y, 0);
  EXPECT_FLOAT_EQ(l.alarms.w, 1600);
  EXPECT_FLOAT_EQ(l.alarms.h, 40);
  EXPECT_FLOAT_EQ(l.mission.x, 0);
  EXPECT_FLOAT_EQ(l.mission.y, 40);
  EXPECT_FLOAT_EQ(l.mission.w, 352);
  EXPECT_NEAR(l.mission.h, 517.08f, 1e-3f);
  EXPECT_NEAR(l.vehicle.y, 557.08f, 1e-3f);
  EXPECT_NEAR(l.vehicle.h, 316.92f, 1e-3f);
  EXPECT_FLOAT_EQ(l.scene.x, 352);
  EXPECT_FLOAT_EQ(l.scene.y, 40);
  EXPECT_FLOAT_EQ(l.scene.w, 864);
  EXPECT_FLOAT_EQ(l.scene.h, 834);
  EXPECT_FLOAT_EQ(l.tracking.x, 1216);
  EXPECT_FLOAT_EQ(l.tracking.w, 384);
  EXPECT_FLOAT_EQ(l.tracking.h, 834);
  EXPECT_FLOAT_EQ(l.status.x, 0);
  EXPECT_FLOAT_EQ(l.status.y, 874);
  EXPECT_FLOAT_EQ(l.status.w, 1600);
  EXPECT_FLOAT_EQ(l.status.h, 26);
  EXPECT_FLOAT_EQ(l.replay.w * l.replay.h, 0);  // no replay bar in a live mission
}

TEST(Layout, ReplayBarAboveTheStatusBar) {
  const Layout l = compute_layout(1600, 900, 40, 60);
  EXPECT_FLOAT_EQ(l.replay.x, 0);
  EXPECT_FLOAT_EQ(l.replay.y, 814);
  EXPECT_FLOAT_EQ(l.replay.w, 1600);
  EXPECT_FLOAT_EQ(l.replay.h, 60);
  EXPECT_FLOAT_EQ(l.scene.h, 900 - 40 - 60 - 26);
  EXPECT_FLOAT_EQ(l.tracking.h, 774);
  EXPECT_NEAR(l.vehicle.y + l.vehicle.h, 814, 1e-3f);
  EXPECT_FLOAT_EQ(l.status.y, 874);
  // At most 30 % of the window.
  EXPECT_FLOAT_EQ(compute_layout(1600, 900, 40, 1000).replay.h, 270);
}

TEST(Layout, SideColumnsAreClamped) {
  const Layout wide = compute_layout(3840, 2160, 0);
  EXPECT_FLOAT_EQ(wide.mission.w, 380);
  EXPECT_FLOAT_EQ(wide.tracking.w, 420);
  EXPECT_FLOAT_EQ(wide.scene.w, 3840 - 380 - 420);
  const Layout narrow = compute_layout(800, 600, 0);
  EXPECT_FLOAT_EQ(narrow.mission.w, 260);
  EXPECT_FLOAT_EQ(narrow.tracking.w, 280);
  EXPECT_FLOAT_EQ(narrow.scene.w, 260);
}

TEST(Layout, AlarmStripTakesAtMostFortyPercent) {
  const Layout l = compute_layout(1600, 900, 2000);
  EXPECT_FLOAT_EQ(l.alarms.h, 360);
  EXPECT_FLOAT_EQ(l.scene.y, 360);
  EXPECT_FLOAT_EQ(l.scene.h, 900 - 360 - 26);
  const Layout none = compute_layout(1600, 900, 0);
  EXPECT_FLOAT_EQ(none.alarms.h, 0);
  EXPECT_FLOAT_EQ(none.mission.y, 0);
}

TEST(Layout, PanelsTileTheWindow) {
  expect_tiles(1600, 900, 40);
  expect_tiles(1600, 900, 0);
  expect_tiles(1920, 1080, 120);
  expect_tiles(1280, 720, 64);
  expect_tiles(1024, 768, 500);  // strip capped at 40 %
  expect_tiles(800, 600, 30);
  expect_tiles(3840, 2160, 40);
  expect_tiles(541, 400, 20);  // narrowest width whose side columns still fit
  expect_tiles(1600, 900, 40, 60);
  expect_tiles(1280, 720, 400, 400);  // both capped: 40 % + 30 %
  expect_tiles(800, 600, 0, 90);
}

// Bug: below 540 px the two side columns (at least 260 + 280 px) no longer
// fit, and the tracking panel reaches past the window's right edge (the
// command line accepts --width 320). Enable once compute_layout shrinks them.
TEST(Layout, PanelsTileNarrowWindows) {
  expect_tiles(320, 240, 20);
  expect_tiles(480, 360, 20);
}

}  // namespace
}  // namespace nadir::ui
