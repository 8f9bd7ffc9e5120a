// The plane under a robot's footprint: tilt and step of the points in a
// ground disc, and only the points in it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/terrain/ground_disc.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/brute_force_site.h"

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

// The disc's cells found a grid row at a time are the ones testing every
// cell's box finds, in the same order: the same fit to the bit; and the
// count alone is its count. Discs anywhere, partly or wholly off the image.
TEST(GroundDisc, SameFitAsTestingEveryCell) {
  testing::SyntheticScene scene;
  scene.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
  scene.z_noise_m = 0.002;
  const PointCloud cloud = testing::make_synthetic_cloud(scene);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.7, 0.7), r(0.0, 0.5);
  for (int cells : {30, 240}) {
    TerrainParams p;
    p.grid_rows = p.grid_cols = cells;
    const PlaneGrid grid = fit_plane_grid(cloud, p);
    const CellPointIndex index(cloud, grid);
    for (int k = 0; k < 25; ++k) {
      const double cx = x(rng), cy = y(rng), radius = k == 0 ? 0.0 : r(rng);
      const GroundDiscFit f = fit_ground_disc(cloud, grid, index, cx, cy, radius, 0.05);
      const GroundDiscFit b = brute_force::fit_ground_disc(cloud, grid, cx, cy, radius, 0.05);
      ASSERT_EQ(f.points, b.points) << cells << " cells, disc " << k;
      EXPECT_EQ(f.fitted, b.fitted);
      EXPECT_EQ(f.tilt_deg, b.tilt_deg);
      EXPECT_EQ(f.step_m, b.step_m);
      EXPECT_EQ(count_ground_disc_points(cloud, grid, index, cx, cy, radius), b.points);
    }
  }
}

}  // namespace
}  // namespace nadir
