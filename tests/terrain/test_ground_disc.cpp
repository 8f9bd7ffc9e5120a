// The plane under a robot's footprint: tilt and step of the points in a
// ground disc, and only the points in it.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/terrain/ground_disc.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

GroundDiscFit fit(const testing::SyntheticScene& scene, double x, double y, double r,
                  double bin_m = 0.05) {
  const PointCloud cloud = testing::make_synthetic_cloud(scene);
  const PlaneGrid grid = fit_plane_grid(cloud, TerrainParams{});
  return fit_ground_disc(cloud, grid, CellPointIndex(cloud, grid), x, y, r, bin_m);
}

TEST(GroundDisc, FlatAndTiltedGround) {
  testing::SyntheticScene scene;
  GroundDiscFit f = fit(scene, 0, 0, 0.3);
  ASSERT_TRUE(f.fitted);
  EXPECT_NEAR(f.tilt_deg, 0, 0.01);
  EXPECT_LT(f.step_m, 1e-4);
  scene.ground_height_m = testing::tilted_ground(8);
  f = fit(scene, 0.1, -0.1, 0.3);
  EXPECT_NEAR(f.tilt_deg, 8, 0.05);
  EXPECT_LT(f.step_m, 0.002);
}

// The disc holds the points within its radius: about pi r^2 / pixel area.
TEST(GroundDisc, CountsThePointsInsideTheDisc) {
  const testing::SyntheticScene scene;
  const double f_px = 0.5 * scene.width / std::tan(0.5 * scene.hfov_deg * M_PI / 180);
  const double pixel_m = scene.altitude_m / f_px;
  const GroundDiscFit f = fit(scene, 0.05, 0.02, 0.25);
  EXPECT_NEAR(f.points, M_PI * 0.25 * 0.25 / (pixel_m * pixel_m), 0.01 * f.points);
}

// A 6 cm step across the disc's middle: the plane runs between the two
// levels, so points stand about 3 cm off it on both sides.
TEST(GroundDisc, AStepUnderTheDiscShowsInTheResiduals) {
  testing::SyntheticScene scene;
  scene.ground_height_m = testing::platform(0.0, -5, 5, 5, 0.06);
  const GroundDiscFit f = fit(scene, 0, 0, 0.3);
  ASSERT_TRUE(f.fitted);
  EXPECT_GT(f.step_m, 0.025);
  EXPECT_LT(f.step_m, 0.05);
  const GroundDiscFit clear = fit(scene, -0.35, 0, 0.3);  // all on the lower side
  EXPECT_LT(clear.step_m, 0.002);
}

// Depth noise of the default rig at its altitude (sd 1.7 cm): 1 % of a
// flat disc's points stand 4.5 cm off, but each 5 cm bin's median within a
// few millimetres; a 6 cm step still shows.
TEST(GroundDisc, NoiseAveragesOutAStepDoesNot) {
  testing::SyntheticScene scene;
  scene.z_noise_m = 0.017;
  const GroundDiscFit flat = fit(scene, 0, 0, 0.3);
  ASSERT_TRUE(flat.fitted);
  EXPECT_LT(flat.step_m, 0.015);
  scene.ground_height_m = testing::platform(0.0, -5, 5, 5, 0.06);
  EXPECT_GT(fit(scene, 0, 0, 0.3).step_m, 0.025);
}

TEST(GroundDisc, NoPointsNoFit) {
  const PointCloud empty;
  const PlaneGrid grid = fit_plane_grid(empty, TerrainParams{});
  const GroundDiscFit f = fit_ground_disc(empty, grid, CellPointIndex(empty, grid), 0, 0, 1, 0.05);
  EXPECT_FALSE(f.fitted);
  EXPECT_EQ(f.points, 0);
}

}  // namespace
}  // namespace nadir
