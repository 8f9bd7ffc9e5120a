// Where a cable is over the ground: its own stereo points' vertical
// projection, not the shadow of its pixels on the ground (which lies out
// from the camera by the ratio of the depths).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "engine/analysis/cable_ground.h"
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

}  // namespace
}  // namespace nadir
