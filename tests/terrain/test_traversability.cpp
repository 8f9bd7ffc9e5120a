// Traversability: adaptive acceptability, drop-offs along shared borders,
// safe moves and union-find regions, on synthetic terrains.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "engine/terrain/traversability.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/terrain_fixtures.h"

namespace nadir {
namespace {

using terrain_test::focal_px;
using terrain_test::footprint_m2;
using terrain_test::platform_on_cells;

struct Analysed {
  PlaneGrid grid;
  Traversability trav;
};

Analysed analyse(const testing::SyntheticScene& s, const TerrainParams& params = {}) {
  Analysed a;
  a.grid = fit_plane_grid(testing::make_synthetic_cloud(s), params);
  a.trav = analyze_traversability(a.grid, params);
  return a;
}

int idx(int r, int c) { return r * 30 + c; }

TEST(Traversability, FlatGroundIsOneRegionCoveringTheFootprint) {
  const testing::SyntheticScene s;
  const Analysed a = analyse(s);
  const Traversability& t = a.trav;
  EXPECT_NEAR(t.slope_limit_deg, 2100.0 / (640.0 * 480.0 / 900.0), 1e-9);  // 6.15 degrees
  EXPECT_EQ(std::count(t.acceptable.begin(), t.acceptable.end(), true), 900);
  ASSERT_EQ(t.regions.size(), 1u);
  EXPECT_EQ(t.largest_region, 0);
  EXPECT_EQ(t.regions[0].cells.size(), 900u);
  EXPECT_NEAR(t.regions[0].area_m2, footprint_m2(s, 1.5), 0.01 * footprint_m2(s, 1.5));
  EXPECT_NEAR(t.regions[0].area_m2, 1.4678, 0.002);  // 1.399 m x 1.049 m
  EXPECT_TRUE(t.dropoffs.empty());
  const SafeMoves corner = t.safe[std::size_t(idx(0, 0))];
  EXPECT_TRUE(corner.right && corner.down);
  EXPECT_FALSE(corner.left || corner.up);  // beyond the image
  const SafeMoves last = t.safe[std::size_t(idx(29, 29))];
  EXPECT_TRUE(last.left && last.up);
  EXPECT_FALSE(last.right || last.down);
  const SafeMoves mid = t.safe[std::size_t(idx(15, 15))];
  EXPECT_TRUE(mid.right && mid.down && mid.left && mid.up);
}

// The thesis' own clouds: about 80 % of pixels matched, holes in blobs. The
// limit comes out at the 7.7 degrees DESIGN.md quotes, and hole pixels still
// count towards the ground area (cell areas come from pixel-corner rays).
TEST(Traversability, FlatGroundWithHolesKeepsItsArea) {
  testing::SyntheticScene s;
  s.hole_fraction = 0.2;
  s.z_noise_m = 0.002;
  const Analysed a = analyse(s);
  EXPECT_NEAR(a.trav.slope_limit_deg, 7.7, 0.3);
  EXPECT_GT(std::count(a.trav.acceptable.begin(), a.trav.acceptable.end(), true), 880);
  ASSERT_GE(a.trav.regions.size(), 1u);
  EXPECT_GT(a.trav.regions[0].cells.size(), 880u);
  EXPECT_NEAR(a.trav.regions[0].area_m2, footprint_m2(s, 1.5), 0.03 * footprint_m2(s, 1.5));
  EXPECT_TRUE(a.trav.dropoffs.empty());
}

TEST(Traversability, RobotCapRejectsSteepGround) {
  TerrainParams params;
  params.density_limit_base = 1e9;  // leave only the robot's own limit
  params.robot_slope_limit_deg = 25;
  testing::SyntheticScene s;
  s.ground_height_m = testing::tilted_ground(10);
  Analysed a = analyse(s, params);
  EXPECT_DOUBLE_EQ(a.trav.slope_limit_deg, 25.0);
  EXPECT_EQ(std::count(a.trav.acceptable.begin(), a.trav.acceptable.end(), true), 900);
  ASSERT_EQ(a.trav.regions.size(), 1u);

  s.ground_height_m = testing::tilted_ground(30);
  a = analyse(s, params);
  EXPECT_EQ(std::count(a.trav.acceptable.begin(), a.trav.acceptable.end(), true), 0);
  EXPECT_TRUE(a.trav.regions.empty());
  EXPECT_EQ(a.trav.largest_region, -1);

  // With the dense cloud's adaptive limit (6.2 degrees) 10 degrees is too steep.
  s.ground_height_m = testing::tilted_ground(10);
  a = analyse(s);
  EXPECT_EQ(std::count(a.trav.acceptable.begin(), a.trav.acceptable.end(), true), 0);
}

TEST(Traversability, LimitAdaptsToPointDensity) {
  TerrainParams uncapped;
  uncapped.robot_slope_limit_deg = 90;
  const Analysed dense = analyse(testing::SyntheticScene{}, uncapped);
  EXPECT_NEAR(dense.trav.slope_limit_deg, 6.152, 0.001);

  testing::SyntheticScene sparse_scene;
  sparse_scene.hole_fraction = 0.8;
  sparse_scene.hole_blob_px = 2;
  const Analysed sparse = analyse(sparse_scene, uncapped);
  const double mean = sparse.grid.mean_points_per_cell;
  EXPECT_NEAR(mean, 0.2 * 640 * 480 / 900, 0.1 * 0.2 * 640 * 480 / 900);
  EXPECT_NEAR(sparse.trav.slope_limit_deg, 2100.0 / mean, 1e-9);
  EXPECT_GT(sparse.trav.slope_limit_deg, 25.0);  // about 31 degrees
  // The default robot cap (20 degrees) bounds it.
  const Analysed capped = analyse(sparse_scene);
  EXPECT_DOUBLE_EQ(capped.trav.slope_limit_deg, TerrainParams{}.robot_slope_limit_deg);
}

// The thesis' pallet: a 0.1 m platform whose edges fall on cell borders.
TEST(Traversability, PlatformIsSeparatedByDropOffs) {
  const testing::SyntheticScene s = platform_on_cells(10, 20, 10, 20, 0.1);
  const Analysed a = analyse(s);
  const Traversability& t = a.trav;
  EXPECT_EQ(std::count(t.acceptable.begin(), t.acceptable.end(), true), 900);
  ASSERT_EQ(t.regions.size(), 2u);
  const Region& ground = t.regions[0];
  const Region& top = t.regions[1];
  EXPECT_EQ(ground.cells.size(), 800u);
  EXPECT_EQ(top.cells.size(), 100u);
  EXPECT_EQ(t.region_of_cell[std::size_t(idx(15, 15))], 1);
  EXPECT_EQ(t.region_of_cell[std::size_t(idx(15, 9))], 0);
  EXPECT_EQ(t.region_of_cell[std::size_t(idx(0, 0))], 0);
  // Areas from the camera model: the 213 x 160 pixel block at 1.4 m and the
  // rest of the image at 1.5 m.
  const double f = focal_px(s);
  const double block_px = (426.0 - 213.0) * (320.0 - 160.0);
  EXPECT_NEAR(top.area_m2, block_px * (1.4 / f) * (1.4 / f), 0.002);
  EXPECT_NEAR(ground.area_m2, footprint_m2(s, 1.5) - block_px * (1.5 / f) * (1.5 / f), 0.005);
  // 40 border segments around the 10 x 10 block, each a 0.1 m step.
  ASSERT_EQ(t.dropoffs.size(), 40u);
  for (const DropOff& d : t.dropoffs) {
    EXPECT_LT(d.cell_a, d.cell_b);
    EXPECT_NEAR(d.step_m, 0.1, 0.002);
    EXPECT_NE(t.region_of_cell[std::size_t(d.cell_a)], t.region_of_cell[std::size_t(d.cell_b)]);
  }
  EXPECT_FALSE(t.safe[std::size_t(idx(12, 9))].right);
  EXPECT_FALSE(t.safe[std::size_t(idx(12, 10))].left);
  EXPECT_FALSE(t.safe[std::size_t(idx(9, 12))].down);
  EXPECT_FALSE(t.safe[std::size_t(idx(10, 12))].up);
  EXPECT_FALSE(t.safe[std::size_t(idx(19, 19))].right);
  EXPECT_FALSE(t.safe[std::size_t(idx(19, 19))].down);
  EXPECT_TRUE(t.safe[std::size_t(idx(12, 10))].right);
  EXPECT_TRUE(t.safe[std::size_t(idx(12, 9))].left);
}

TEST(Traversability, DropOffThresholdIsFourCentimetres) {
  {
    const Analysed a = analyse(platform_on_cells(10, 20, 10, 20, 0.03));
    EXPECT_TRUE(a.trav.dropoffs.empty());
    ASSERT_EQ(a.trav.regions.size(), 1u);
    EXPECT_EQ(a.trav.regions[0].cells.size(), 900u);
    EXPECT_TRUE(a.trav.safe[std::size_t(idx(12, 9))].right);
  }
  {
    const Analysed a = analyse(platform_on_cells(10, 20, 10, 20, 0.05));
    EXPECT_EQ(a.trav.dropoffs.size(), 40u);
    for (const DropOff& d : a.trav.dropoffs) EXPECT_NEAR(d.step_m, 0.05, 0.002);
    EXPECT_EQ(a.trav.regions.size(), 2u);
    EXPECT_FALSE(a.trav.safe[std::size_t(idx(12, 9))].right);
  }
}

// The thesis' component loop stopped before the last row and column.
TEST(Traversability, RegionsInTheLastColumnAndRowCount) {
  {
    const Analysed a = analyse(platform_on_cells(0, 30, 29, 30, 0.1));
    ASSERT_EQ(a.trav.regions.size(), 2u);
    const Region& strip = a.trav.regions[1];
    ASSERT_EQ(strip.cells.size(), 30u);
    for (int cell : strip.cells) EXPECT_EQ(cell % 30, 29);
    const double f = focal_px(testing::SyntheticScene{});
    EXPECT_NEAR(strip.area_m2, (640.0 - 618.0) * 480.0 * (1.4 / f) * (1.4 / f), 0.001);
    EXPECT_EQ(a.trav.dropoffs.size(), 30u);
  }
  {
    const Analysed a = analyse(platform_on_cells(29, 30, 0, 30, 0.1));
    ASSERT_EQ(a.trav.regions.size(), 2u);
    ASSERT_EQ(a.trav.regions[1].cells.size(), 30u);
    for (int cell : a.trav.regions[1].cells) EXPECT_EQ(cell / 30, 29);
  }
  {
    // A lone corner cell on a platform is a region of its own.
    const Analysed a = analyse(platform_on_cells(29, 30, 29, 30, 0.1));
    ASSERT_EQ(a.trav.regions.size(), 2u);
    ASSERT_EQ(a.trav.regions[1].cells, std::vector<int>{899});
    EXPECT_EQ(a.trav.dropoffs.size(), 2u);
  }
}

// A ditch across the view splits the ground into the two banks.
TEST(Traversability, TrenchSplitsTheGround) {
  testing::SyntheticScene s;
  s.ground_height_m = testing::trench(0.15, 0.3, 0.2);
  const Analysed a = analyse(s);
  const Traversability& t = a.trav;
  ASSERT_GE(t.regions.size(), 2u);
  const Region& left = t.regions[0];
  EXPECT_GT(left.cells.size(), 500u);
  std::set<int> cols_in_largest;
  for (int cell : left.cells) {
    EXPECT_LT(a.grid.cells[std::size_t(cell)].centroid_x_m, 0.15);
    cols_in_largest.insert(cell % 30);
  }
  EXPECT_EQ(*cols_in_largest.begin(), 0);
  // The right bank is a region of its own, not joined through the trench.
  const int right_region = t.region_of_cell[std::size_t(idx(15, 29))];
  ASSERT_GE(right_region, 1);
  for (int cell : t.regions[std::size_t(right_region)].cells)
    EXPECT_GT(a.grid.cells[std::size_t(cell)].centroid_x_m, 0.3);
  // Cells over the trench are not part of the largest bank.
  for (std::size_t i = 0; i < 900; ++i) {
    const double x = a.grid.cells[i].centroid_x_m;
    if (x > 0.15 && x < 0.3) {
      EXPECT_NE(t.region_of_cell[i], 0);
    }
  }
}

TEST(Traversability, EmptyCloudsHaveNoRegion) {
  const PlaneGrid empty = fit_plane_grid(PointCloud{}, TerrainParams{});
  const Traversability t = analyze_traversability(empty, TerrainParams{});
  EXPECT_TRUE(t.regions.empty());
  EXPECT_EQ(t.largest_region, -1);
  EXPECT_EQ(t.acceptable.size(), 900u);
  EXPECT_DOUBLE_EQ(t.slope_limit_deg, TerrainParams{}.robot_slope_limit_deg);
  EXPECT_TRUE(
      std::all_of(t.region_of_cell.begin(), t.region_of_cell.end(), [](int r) { return r == -1; }));
  // A malformed grid (cells missing) is reported as nothing traversable.
  PlaneGrid broken = empty;
  broken.cells.resize(10);
  EXPECT_TRUE(analyze_traversability(broken, TerrainParams{}).regions.empty());
}

}  // namespace
}  // namespace nadir
