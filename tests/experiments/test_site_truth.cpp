// The site truth rule (engine/experiments/site_truth.h) on small worlds built
// in code: flat ground, elevated and ground cables at known distances, ramps
// and blocks of known slope and height.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/experiments/site_truth.h"

namespace nadir {
namespace {

sim::SceneSpec flat_scene() {
  sim::SceneSpec s;
  s.terrain.size_m = {3, 3};
  s.terrain.noise_amplitude_m = 0;
  s.terrain.texel_m = 0.01;
  return s;
}

sim::World build(const sim::SceneSpec& spec) {
  Expected<sim::World> w = sim::World::build(spec);
  if (!w) throw std::runtime_error(w.error().message);
  return std::move(w).value();
}

sim::CableSpec cable(Eigen::Vector2d center_m, double bearing_deg, double height_m) {
  sim::CableSpec c;
  c.center_m = center_m;
  c.bearing_deg = bearing_deg;
  c.height_m = height_m;
  c.sag_m = 0.05;
  return c;
}

TEST(SiteTruth, RuleDiscIsHalfTheFootprintDiagonal) {
  EXPECT_NEAR(site_truth_rule_for_robot(0.50, 0.40).disc_radius_m, 0.3202, 1e-4);
  const sim::World w = build(flat_scene());
  EXPECT_NEAR(site_truth_rule_for_robot(w).disc_radius_m,
              0.5 * std::hypot(w.robot.spec().size_m.x(), w.robot.spec().size_m.y()), 1e-12);
}

TEST(SiteTruth, FlatGroundWithoutCablesIsSafe) {
  const sim::World w = build(flat_scene());
  const SiteTruth t = site_truth(w, 0.2, -0.1, SiteTruthRule{});
  EXPECT_LT(t.slope_deg, 0.01);
  EXPECT_LT(t.step_m, 1e-6);
  EXPECT_TRUE(std::isinf(t.cable_distance_m));
  EXPECT_TRUE(t.safe);
}

TEST(SiteTruth, ElevatedCableDistanceIsToItsVerticalProjection) {
  sim::SceneSpec s = flat_scene();
  s.cables.push_back(cable({0.30, 0.0}, 0, 1.0));  // runs north along x = 0.30
  const sim::World w = build(s);
  const SiteTruth under = site_truth(w, 0.0, 0.0, SiteTruthRule{});
  EXPECT_NEAR(under.cable_distance_m, 0.30, 0.01);
  EXPECT_FALSE(under.safe) << "0.30 m from the cable: inside the 0.45 m clearance";
  EXPECT_LT(under.step_m, 1e-6) << "the cable is no ground";
  const SiteTruth clear = site_truth(w, -0.20, 0.4, SiteTruthRule{});
  EXPECT_NEAR(clear.cable_distance_m, 0.50, 0.01);
  EXPECT_TRUE(clear.safe);
}

TEST(SiteTruth, DiagonalCableAndGroundCable) {
  sim::SceneSpec s = flat_scene();
  s.cables.push_back(cable({0.0, 0.0}, 45, 0.8));  // along x = y
  s.cables.push_back(cable({0.5, 0.0}, 90, 0.0));  // on the ground: not in the rule
  const sim::World w = build(s);
  const SiteTruth t = site_truth(w, 0.5, 0.0, SiteTruthRule{});
  EXPECT_NEAR(t.cable_distance_m, 0.5 * std::sqrt(0.5), 0.01);
  EXPECT_FALSE(t.safe);
  EXPECT_NEAR(horizontal_cable_distance_m(w, 1.0, 0.0), std::sqrt(0.5), 0.01);
}

TEST(SiteTruth, RampSlopeIsMeasured) {
  sim::SceneSpec steep = flat_scene(), gentle = flat_scene();
  steep.terrain.slopes.push_back({{0.0, 0.0}, {2.0, 2.0}, 90, 15});
  gentle.terrain.slopes.push_back({{0.0, 0.0}, {2.0, 2.0}, 0, 6});
  const SiteTruth s = site_truth(build(steep), 0.0, 0.0, SiteTruthRule{});
  EXPECT_NEAR(s.slope_deg, 15, 0.3);
  EXPECT_LT(s.step_m, 0.005) << "a plane is no step";
  EXPECT_FALSE(s.safe);
  const SiteTruth g = site_truth(build(gentle), 0.1, 0.2, SiteTruthRule{});
  EXPECT_NEAR(g.slope_deg, 6, 0.3);
  EXPECT_TRUE(g.safe);
}

TEST(SiteTruth, SmallBlockUnderTheFootprintIsAStep) {
  sim::SceneSpec s = flat_scene();
  s.terrain.blocks.push_back({{0.0, 0.0}, {0.10, 0.10, 0.05}, 0});
  const sim::World w = build(s);
  const SiteTruth t = site_truth(w, 0.0, 0.0, SiteTruthRule{});
  EXPECT_LT(t.slope_deg, 0.5) << "centred: no tilt";
  EXPECT_NEAR(t.step_m, 0.048, 0.004) << "the block stands ~5 cm over the fitted plane";
  EXPECT_FALSE(t.safe);
  EXPECT_TRUE(site_truth(w, 0.6, 0.0, SiteTruthRule{}).safe) << "the disc clear of the block";
}

TEST(SiteTruth, DiscHalfOnAPlatformIsStepAndSlope) {
  sim::SceneSpec s = flat_scene();
  s.terrain.blocks.push_back({{1.0, 0.0}, {2.0, 2.0, 0.10}, 0});  // west edge at x = 0
  const sim::World w = build(s);
  const SiteTruth t = site_truth(w, 0.0, 0.0, SiteTruthRule{});
  // A half disc 0.1 m up: the plane through it rises 8 h / (3 pi r) per
  // metre (14.9 deg) and passes h / 2 from the edge's top and foot.
  EXPECT_NEAR(t.slope_deg, 14.9, 1.5);
  EXPECT_NEAR(t.step_m, 0.05, 0.01);
  EXPECT_FALSE(t.safe);
}

TEST(SiteTruth, TerrainTruthIgnoresCables) {
  sim::SceneSpec s = flat_scene();
  s.cables.push_back(cable({0.0, 0.0}, 0, 1.0));
  const sim::World w = build(s);
  EXPECT_FALSE(site_truth(w, 0.0, 0.0, SiteTruthRule{}).safe);
  const SiteTruth t = terrain_truth(w, 0.0, 0.0, SiteTruthRule{});
  EXPECT_TRUE(std::isinf(t.cable_distance_m));
  EXPECT_TRUE(t.safe);
}

}  // namespace
}  // namespace nadir
