// The ground lattice and the disc judged on it: the same points as the cell
// search (counts to the point), the same plane and step to the last bits,
// the early-stopping step test agreeing with the whole one.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/terrain/ground_disc.h"
#include "engine/terrain/ground_lattice.h"
#include "engine/terrain/lattice_disc.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

PointCloud platform_cloud(double z_noise_m = 0.002, double holes = 0.0) {
  testing::SyntheticScene scene;
  scene.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
  scene.z_noise_m = z_noise_m;
  scene.hole_fraction = holes;
  return testing::make_synthetic_cloud(scene);
}

// Discs anywhere, partly or wholly off the image, of any radius up to 0.5 m.
struct Disc {
  double x, y, r;
};
std::vector<Disc> random_discs(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.7, 0.7), r(0.0, 0.5);
  std::vector<Disc> d;
  for (int k = 0; k < n; ++k) d.push_back({x(rng), y(rng), k == 0 ? 0.0 : r(rng)});
  return d;
}

TEST(GroundLattice, CountsAsTheCellSearchAndBoundsTheCount) {
  const PointCloud cloud = platform_cloud(0.002, 0.1);
  for (int cells : {30, 240}) {
    TerrainParams p;
    p.grid_rows = p.grid_cols = cells;
    const PlaneGrid grid = fit_plane_grid(cloud, p);
    const CellPointIndex index(cloud, grid);
    GroundLattice lattice;
    lattice.build(cloud, grid, nullptr);
    ASSERT_TRUE(lattice.exact());
    for (const Disc& d : random_discs(40, 7)) {
      const int n = count_ground_disc_points(cloud, grid, index, d.x, d.y, d.r);
      EXPECT_EQ(lattice.count(d.x, d.y, d.r), n) << cells << " cells";
      const auto [least, most] = lattice.count_bounds(d.x, d.y, d.r);
      EXPECT_LE(least, n);
      EXPECT_GE(most, n);
      EXPECT_EQ(lattice.moments(d.x, d.y, d.r).n, n);
    }
  }
}

// Skipped points (a cable's own) are left out as the cell search leaves
// them out.
TEST(GroundLattice, LeavesOutSkippedPoints) {
  const PointCloud cloud = platform_cloud();
  std::vector<std::uint8_t> skip(cloud.points.size(), 0);
  for (std::size_t k = 0; k < skip.size(); k += 3) skip[k] = 1;
  PlaneGridScratch planes;
  const PlaneGrid grid = fit_plane_grid(cloud, TerrainParams{}, planes, &skip);
  const CellPointIndex index(cloud, grid, &skip);
  GroundLattice lattice;
  lattice.build(cloud, grid, &skip);
  ASSERT_TRUE(lattice.exact());
  for (const Disc& d : random_discs(10, 3))
    EXPECT_EQ(lattice.count(d.x, d.y, d.r),
              count_ground_disc_points(cloud, grid, index, d.x, d.y, d.r));
}

// Points outside their cell's box (a grid fitted to other points, or a
// cell too sparse for a plane, whose box stays at the origin) are found only
// when the box meets the disc, as the cell search finds them; a point
// without a depth makes the lattice say it is not exact.
TEST(GroundLattice, PointsOutsideTheirCellsBoxAsTheCellSearch) {
  PointCloud cloud = platform_cloud(0.002, 0.3);
  TerrainParams p;
  p.grid_rows = p.grid_cols = 240;
  const PlaneGrid grid = fit_plane_grid(cloud, p);
  for (std::size_t k = 1000; k < cloud.points.size(); k += 5000) cloud.points[k].x_m += 0.05f;
  const CellPointIndex index(cloud, grid);
  GroundLattice lattice;
  lattice.build(cloud, grid, nullptr);
  ASSERT_TRUE(lattice.exact());
  std::vector<Disc> discs = random_discs(30, 13);
  discs.push_back({0.1, 0.05, 0.3});  // over the origin: the sparse cells' box
  for (const Disc& d : discs) {
    const int n = count_ground_disc_points(cloud, grid, index, d.x, d.y, d.r);
    EXPECT_EQ(lattice.count(d.x, d.y, d.r), n);
    EXPECT_EQ(lattice.moments(d.x, d.y, d.r).n, n);
    const auto [least, most] = lattice.count_bounds(d.x, d.y, d.r);
    EXPECT_LE(least, n);
    EXPECT_GE(most, n);
  }
  cloud.points[2000].z_m = NAN;
  lattice.build(cloud, grid, nullptr);
  EXPECT_FALSE(lattice.exact());
}

// The plane from the lattice's moments is fit_ground_disc's: the same
// points, the tilt to 1e-9 deg (the sums are added in another order and
// about another depth, so the last bits differ), and the step to 1e-6 m
// (the residuals are floats: a last-bit change of the plane moves one by an
// ulp, 4 nm at 5 cm, and may swap two nearly equal ones at a median).
TEST(LatticeDisc, SamePlaneAndStepAsTheCellSearch) {
  const PointCloud cloud = platform_cloud();
  for (int cells : {30, 240}) {
    TerrainParams p;
    p.grid_rows = p.grid_cols = cells;
    const PlaneGrid grid = fit_plane_grid(cloud, p);
    const CellPointIndex index(cloud, grid);
    GroundLattice lattice;
    lattice.build(cloud, grid, nullptr);
    DiscStepScratch scratch;
    int fitted = 0;
    for (const Disc& d : random_discs(25, 5)) {
      const GroundDiscFit f = fit_ground_disc(cloud, grid, index, d.x, d.y, d.r, 0.05);
      const LatticeDiscPlane plane = fit_disc_plane(lattice, d.x, d.y, d.r);
      ASSERT_EQ(plane.fit.points, f.points);
      ASSERT_EQ(plane.fit.fitted, f.fitted);
      if (!f.fitted) continue;
      ++fitted;
      EXPECT_NEAR(plane.fit.tilt_deg, f.tilt_deg, 1e-9);
      EXPECT_NEAR(disc_step_m(lattice, plane, d.x, d.y, d.r, 0.05, scratch), f.step_m, 1e-6);
    }
    EXPECT_GT(fitted, 15);
  }
}

// Stopping at the first bin over the limit tells the same as the whole
// test; when none is over, it measured every bin.
TEST(LatticeDisc, EarlyStepTestAgreesWithTheWholeOne) {
  const PointCloud cloud = platform_cloud(0.01);
  const PlaneGrid grid = fit_plane_grid(cloud, TerrainParams{});
  GroundLattice lattice;
  lattice.build(cloud, grid, nullptr);
  DiscStepScratch scratch;
  int over = 0, under = 0;
  for (const Disc& d : random_discs(30, 11)) {
    const LatticeDiscPlane plane = fit_disc_plane(lattice, d.x, d.y, d.r);
    if (!plane.fit.fitted) continue;
    const double whole = disc_step_m(lattice, plane, d.x, d.y, d.r, 0.05, scratch);
    for (double limit : {0.01, 0.02, 0.04}) {
      double step = -1;
      const bool exceeds =
          disc_step_exceeds(lattice, plane, d.x, d.y, d.r, 0.05, limit, scratch, &step);
      EXPECT_EQ(exceeds, whole > limit) << d.x << ", " << d.y << ", " << d.r;
      if (exceeds) {
        EXPECT_GT(step, limit);
        EXPECT_LE(step, whole);
        ++over;
      } else {
        EXPECT_EQ(step, whole);
        ++under;
      }
    }
  }
  EXPECT_GT(over, 5);
  EXPECT_GT(under, 5);
}

// A lattice built again on another cloud answers as a fresh one.
TEST(GroundLattice, RebuiltAnswersAsFresh) {
  const PointCloud a = platform_cloud(0.002), b = platform_cloud(0.02, 0.2);
  const PlaneGrid ga = fit_plane_grid(a, TerrainParams{}), gb = fit_plane_grid(b, TerrainParams{});
  GroundLattice reused, fresh;
  reused.build(a, ga, nullptr);
  reused.build(b, gb, nullptr);
  fresh.build(b, gb, nullptr);
  for (const Disc& d : random_discs(10, 9)) {
    EXPECT_EQ(reused.count(d.x, d.y, d.r), fresh.count(d.x, d.y, d.r));
    EXPECT_EQ(fit_disc_plane(reused, d.x, d.y, d.r).fit.tilt_deg,
              fit_disc_plane(fresh, d.x, d.y, d.r).fit.tilt_deg);
  }
}

}  // namespace
}  // namespace nadir
