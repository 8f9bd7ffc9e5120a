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
  const CableGround g = locate_cable(s.cloud, s.analysis.grid, s.analysis.cables.cables[0]);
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
  const CableGround g = locate_cable(flat, grid, s.analysis.cables.cables[0]);
  EXPECT_EQ(g.elevated_points, 0);
  EXPECT_FALSE(g.below_m.empty());
  EXPECT_EQ(cable_hazards(flat, grid, s.analysis.cables.cables).size(), g.below_m.size());
}

}  // namespace
}  // namespace nadir
