// The projected-cell renderer against the reference ray caster: the stereo
// pair and the nadir frame (still, and blurred by vibration) of every scene in
// assets/scenes, over several seeds and robot states, must be the same image.
//
// Tolerance: the two renderers find each hit by different arithmetic (a slab
// test per cell instead of a grid walk), so distances agree only to rounding
// (~1e-16 relative); a pixel can change only where a value falls within that
// of an 8-bit rounding step or a ray grazes a shadow edge. We allow at most
// 1 pixel in 20 000 to differ at all, by at most 2 DN, and the mean absolute
// difference over the image to stay below 0.001 DN. (Measured: no pixel
// differs in any of these cases.)
#include <gtest/gtest.h>

#include <string>

#include "engine/sim/renderer.h"
#include "engine/sim/scene.h"
#include "engine/sim/world.h"

namespace nadir::sim {
namespace {

struct Difference {
  double max_dn = 0;
  double differing_share = 0;  // of pixels with any channel different
  double mean_dn = 0;
};

Difference compare(const cv::Mat& a, const cv::Mat& b) {
  Difference d;
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(a.type(), b.type());
  if (a.size() != b.size() || a.type() != b.type()) return {255, 1, 255};
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::minMaxLoc(diff.reshape(1), nullptr, &d.max_dn);
  cv::Mat any;
  cv::transform(diff, any, cv::Matx13f(1, 1, 1));
  d.differing_share = double(cv::countNonZero(any)) / double(a.total());
  d.mean_dn = cv::mean(diff.reshape(1))[0];
  return d;
}

void expect_same(const cv::Mat& fast, const cv::Mat& reference, const std::string& what) {
  const Difference d = compare(fast, reference);
  EXPECT_LE(d.max_dn, 2.0) << what;
  EXPECT_LE(d.differing_share, 1.0 / 20000) << what;
  EXPECT_LT(d.mean_dn, 1e-3) << what;
  if (d.max_dn > 0)
    std::printf("%s: %.4f%% of pixels differ, by up to %.0f DN\n", what.c_str(),
                100 * d.differing_share, d.max_dn);
}

struct Case {
  const char* scene;
  std::uint32_t seed;
  RobotState robot;
  bool vibration;
  double yaw_deg = 0;  // the mission's second view is at 45
};

World build(const Case& c) {
  Expected<SceneSpec> s = load_scene(c.scene);
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().message);
  SceneSpec spec = s ? *s : SceneSpec{};
  spec.seed = c.seed;
  spec.terrain.size_m = {3.5, 3.5};  // world generation dominates otherwise
  // Half resolution keeps the reference's share of the test time down; the
  // full-size images are compared in MissionSceneFullSize.
  spec.stereo.width_px /= 2;
  spec.stereo.height_px /= 2;
  spec.nadir.width_px /= 2;
  spec.nadir.height_px /= 2;
  spec.uav.vibration_enabled = c.vibration;
  spec.uav.yaw_deg = c.yaw_deg;
  spec.robot_placement.state = c.robot;
  if (c.robot == RobotState::kOnGround) spec.robot_placement.position_m = {0.25, -0.15};
  if (c.robot == RobotState::kHanging) spec.uav.tether_m = 1.2;
  Expected<World> w = World::build(spec);
  EXPECT_TRUE(w.ok()) << (w ? "" : w.error().message);
  return std::move(*w);
}

std::string name(const Case& c) {
  return std::string(c.scene) + " seed " + std::to_string(c.seed) +
         (c.robot == RobotState::kOnGround  ? " robot on ground"
          : c.robot == RobotState::kHanging ? " robot hanging"
                                            : "") +
         (c.vibration ? " vibrating" : "") + " yaw " + std::to_string(int(c.yaw_deg));
}

void expect_same_images(const World& w, const std::string& what, int threads) {
  RenderOptions fast, reference;
  fast.threads = threads;
  fast.frame = reference.frame = 7;
  reference.path = RenderPath::kRayCast;
  const StereoFrame fs = render_stereo(w, fast), rs = render_stereo(w, reference);
  expect_same(fs.left, rs.left, what + ": left");
  expect_same(fs.right, rs.right, what + ": right");
  expect_same(render_nadir(w, fast).image, render_nadir(w, reference).image, what + ": nadir");
}

TEST(RenderEquivalence, EveryScene) {
  const Case cases[] = {
      {"mission_default", 1, RobotState::kOnGround, false},
      {"mission_default", 2, RobotState::kHanging, true, 45},
      {"mission_default", 3, RobotState::kStowed, false},
      {"pallet_site", 4, RobotState::kOnGround, true},
      {"crossing_cables", 5, RobotState::kStowed, false, 30},
      {"cable_parallel", 6, RobotState::kOnGround, false},
      {"ground_cable", 7, RobotState::kHanging, false},
      {"flat_no_cables", 8, RobotState::kOnGround, true},
  };
  for (const Case& c : cases) expect_same_images(build(c), name(c), 1 + int(c.seed % 2));
}

// The full-size images of the mission's own scene and site size.
TEST(RenderEquivalence, MissionSceneFullSize) {
  Expected<SceneSpec> s = load_scene("mission_default");
  ASSERT_TRUE(s.ok());
  s->robot_placement.state = RobotState::kOnGround;
  s->robot_placement.position_m = {0.3, 0.0};
  s->uav.yaw_deg = 45;
  Expected<World> w = World::build(*s);
  ASSERT_TRUE(w.ok());
  expect_same_images(*w, "mission_default full size, yaw 45", 2);
}

// A tilted, high camera sees the grid's border and the plane beyond it; a
// camera below the terrain's top cannot be done by projection and falls
// back to ray marching, with the same result.
TEST(RenderEquivalence, GridBorderAndLowCamera) {
  Case c{"pallet_site", 9, RobotState::kOnGround, false};
  World w = build(c);
  RenderOptions fast, reference;
  reference.path = RenderPath::kRayCast;
  const Pinhole cam = pinhole_from_hfov(200, 150, 70);
  UavPose high = w.uav.pose();
  high.position_m = {1.0, -0.5, 6.0};
  high.pitch_deg = 25;
  high.roll_deg = -10;
  UavPose low = w.uav.pose();
  low.position_m = {-0.75, 0.45, 0.1};  // under the pallet's top
  low.pitch_deg = 80;                   // looking almost at the horizon
  for (const UavPose& pose : {high, low}) {
    const CameraPose p = nadir_camera_pose(pose);
    expect_same(render_view(w, cam, p, fast, 3), render_view(w, cam, p, reference, 3),
                "pose at z " + std::to_string(pose.position_m.z()));
  }
}

}  // namespace
}  // namespace nadir::sim
