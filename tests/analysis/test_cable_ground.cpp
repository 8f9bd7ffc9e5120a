// Where a cable is over the ground: its own stereo points' vertical
// projection, not the shadow of its pixels on the ground (which lies out
// from the camera by the ratio of the depths).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/analysis/cable_ground.h"
#include "engine/analysis/cable_points.h"
#include "engine/analysis/site_analysis.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

struct Seen {
  PointCloud cloud;
  SiteAnalysis analysis;
};

Seen see(const testing::SyntheticCable& cable) {
  testing::SyntheticScene scene;  // camera 1.5 m above flat ground
  scene.cables.push_back(cable);
  Seen s;
  s.cloud = testing::make_synthetic_cloud(scene);
  s.analysis = analyze_cloud(s.cloud, AnalysisParams{});
  return s;
}

// A cable along the image columns over ground x = 0.30 m, 0.6 m up: its
// shadow on the ground lies at x = 0.30 x 1.5 / 0.9 = 0.50 m.
TEST(CableGround, IsTheVerticalProjectionOfTheCablesOwnPoints) {
  const Seen s = see({0.30, 0, 90, 0.6, 0.016, false});
  ASSERT_FALSE(s.analysis.cables.cables.empty());
  ASSERT_EQ(s.analysis.cable_grounds.size(), s.analysis.cables.cables.size());
  const CableGround& g = s.analysis.cable_grounds[0];
  ASSERT_GT(g.elevated_points, 50);
  EXPECT_NEAR(g.height_m, 0.6, 0.03);
  std::vector<double> x;
  for (const GroundPoint& p : g.below_m) x.push_back(p.x_m);
  std::sort(x.begin(), x.end());
  EXPECT_NEAR(x[x.size() / 2], 0.30, 0.01) << "median under the cable";
  EXPECT_NEAR(x[x.size() / 20], 0.30, 0.03) << "5th percentile";
  EXPECT_NEAR(x[x.size() * 19 / 20], 0.30, 0.03) << "95th percentile";
  ASSERT_TRUE(g.line.fitted);
  EXPECT_NEAR(g.line.min_height_m(), 0.6, 0.03);
  EXPECT_NEAR(std::abs(g.line.dir_y), 1.0, 1e-3) << "along the image columns";
  EXPECT_LT(std::abs(g.line.sag_m), 0.02) << "a straight synthetic cable";
  // The line is carried across the analysed ground and kCableLineReachM
  // beyond it: the cable does not end where its points do.
  double y_min = 1e9, y_max = -1e9, ground_y_min = 1e9, ground_y_max = -1e9;
  for (const GroundPoint& p : g.below_m)
    y_min = std::min(y_min, p.y_m), y_max = std::max(y_max, p.y_m);
  for (const CellPlane& c : s.analysis.grid.cells)
    if (c.points > 0)
      ground_y_min = std::min(ground_y_min, c.y_min_m),
      ground_y_max = std::max(ground_y_max, c.y_max_m);
  EXPECT_NEAR(y_min, ground_y_min - kCableLineReachM, kCableLineSpacingM);
  EXPECT_NEAR(y_max, ground_y_max + kCableLineReachM, kCableLineSpacingM);
}

// Invisible to stereo (holes where it is): nothing stands out, so its edge
// pixels' ground shadows stand in; a cable is never dropped.
TEST(CableGround, FallsBackToTheShadowWhereNoPointStandsOut) {
  const Seen s = see({0.30, 0, 90, 0.6, 0.016, false});
  ASSERT_FALSE(s.analysis.cables.cables.empty());
  PointCloud flat = testing::make_synthetic_cloud(testing::SyntheticScene{});
  const PlaneGrid grid = fit_plane_grid(flat, TerrainParams{});
  const std::vector<CableGround> g = locate_cables(flat, grid, {s.analysis.cables.cables[0]});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].elevated_points, 0);
  EXPECT_FALSE(g[0].below_m.empty());
  EXPECT_EQ(cable_hazards(g).size(), g[0].below_m.size());
}

// The cable's own points leave the planes: the cells it crosses are fitted
// to the ground under it, so they and their neighbours stay acceptable.
TEST(CablePoints, TheCellsUnderACableAreFittedToTheGround) {
  const Seen s = see({0.30, 0, 90, 0.6, 0.016, false});
  ASSERT_FALSE(s.analysis.cables.cables.empty());
  EXPECT_GT(s.analysis.cable_points, 1000);
  double steepest = 0;
  for (const CellPlane& c : s.analysis.grid.cells)
    if (c.valid) steepest = std::max(steepest, c.slope_deg);
  EXPECT_LT(steepest, 1.0);
  const int accepted = int(std::count(s.analysis.traversability.acceptable.begin(),
                                      s.analysis.traversability.acceptable.end(), true));
  EXPECT_EQ(accepted, 900) << "flat ground: every cell, the cable's too";
  // Without the removal the cable's cells tilt tens of degrees.
  const PlaneGrid raw = fit_plane_grid(s.cloud, TerrainParams{});
  double raw_steepest = 0;
  for (const CellPlane& c : raw.cells)
    if (c.valid) raw_steepest = std::max(raw_steepest, c.slope_deg);
  EXPECT_GT(raw_steepest, 20.0);
}

// Skipping the flagged points in place fits the planes a copy of the cloud
// without them gets (the camera model, sampled once a run of points, may
// differ in its last digits).
TEST(CablePoints, SkippingThemFitsAsACopyWithoutThem) {
  const Seen s = see({0.30, 0, 90, 0.6, 0.016, false});
  const std::vector<std::uint8_t> flags =
      cable_point_flags(s.cloud, fit_plane_grid(s.cloud, TerrainParams{}), s.analysis.cables.cables,
                        CableParams{}.max_cable_width_m);
  ASSERT_GT(std::count(flags.begin(), flags.end(), std::uint8_t(1)), 1000);
  PointCloud copy = s.cloud;
  copy.points.clear();
  for (std::size_t k = 0; k < s.cloud.points.size(); ++k)
    if (!flags[k]) copy.points.push_back(s.cloud.points[k]);
  PlaneGridScratch scratch;
  const PlaneGrid skipped = fit_plane_grid(s.cloud, TerrainParams{}, scratch, &flags);
  const PlaneGrid copied = fit_plane_grid(copy, TerrainParams{});
  ASSERT_EQ(skipped.cells.size(), copied.cells.size());
  for (std::size_t i = 0; i < copied.cells.size(); ++i) {
    const CellPlane &a = skipped.cells[i], &b = copied.cells[i];
    ASSERT_EQ(a.points, b.points) << "cell " << i;
    ASSERT_EQ(a.valid, b.valid) << "cell " << i;
    EXPECT_NEAR(a.slope_deg, b.slope_deg, 1e-9) << "cell " << i;
    EXPECT_NEAR(a.c, b.c, 1e-9) << "cell " << i;
    EXPECT_NEAR(a.area_m2, b.area_m2, 1e-6 * b.area_m2) << "cell " << i;
  }
  // A mask of the wrong size is ignored rather than read past its end.
  const std::vector<std::uint8_t> short_mask(10, 1);
  const PlaneGrid all = fit_plane_grid(s.cloud, TerrainParams{}, scratch, &short_mask);
  EXPECT_EQ(all.cells[0].points, fit_plane_grid(s.cloud, TerrainParams{}).cells[0].points);
}

// The cable's points are found by pixel the same way whatever order the
// cloud's points come in (a file need not list them row by row).
TEST(CableGround, ThePointsOrderDoesNotMatter) {
  const Seen s = see({0.30, 0, 60, 0.6, 0.016, false});
  ASSERT_FALSE(s.analysis.cables.cables.empty());
  PointCloud shuffled = s.cloud;
  std::reverse(shuffled.points.begin(), shuffled.points.end());
  const auto in_order = locate_cables(s.cloud, s.analysis.grid, s.analysis.cables.cables);
  const auto reversed = locate_cables(shuffled, s.analysis.grid, s.analysis.cables.cables);
  ASSERT_EQ(in_order.size(), reversed.size());
  for (std::size_t i = 0; i < in_order.size(); ++i) {
    EXPECT_EQ(in_order[i].elevated_points, reversed[i].elevated_points);
    EXPECT_DOUBLE_EQ(in_order[i].height_m, reversed[i].height_m);
    ASSERT_EQ(in_order[i].below_m.size(), reversed[i].below_m.size());
    for (std::size_t k = 0; k < in_order[i].below_m.size(); ++k) {
      EXPECT_FLOAT_EQ(float(in_order[i].below_m[k].x_m), float(reversed[i].below_m[k].x_m));
      EXPECT_FLOAT_EQ(float(in_order[i].below_m[k].y_m), float(reversed[i].below_m[k].y_m));
    }
  }
}

}  // namespace
}  // namespace nadir
