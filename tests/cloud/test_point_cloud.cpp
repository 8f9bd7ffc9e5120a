// PointCloud basics and the synthetic cloud builder the other tests rely on.
#include <gtest/gtest.h>

#include "engine/cloud/point_cloud.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

TEST(PointCloud, CompactInMemory) { EXPECT_LE(sizeof(CloudPoint), 24u); }

TEST(SyntheticCloud, FlatGroundIsAtAltitude) {
  testing::SyntheticScene s;
  s.altitude_m = 2.0;
  const PointCloud c = testing::make_synthetic_cloud(s);
  ASSERT_EQ(c.points.size(), 640u * 480u);
  for (const CloudPoint& p : c.points) ASSERT_NEAR(p.z_m, 2.0, 1e-5);
  EXPECT_DOUBLE_EQ(c.density(), 1.0);
}

TEST(SyntheticCloud, HolesRemoveTheRequestedFraction) {
  testing::SyntheticScene s;
  s.hole_fraction = 0.2;
  const PointCloud c = testing::make_synthetic_cloud(s);
  EXPECT_NEAR(c.density(), 0.8, 0.01);
}

TEST(SyntheticCloud, ElevatedCableIsCloserToTheCamera) {
  testing::SyntheticScene s;
  s.cables.push_back({.orientation_deg = 90, .height_m = 0.4});
  const PointCloud c = testing::make_synthetic_cloud(s);
  int on_cable = 0;
  for (const CloudPoint& p : c.points)
    if (p.z_m < s.altitude_m - 0.3) ++on_cable;
  EXPECT_GT(on_cable, 480 * 3);  // a few pixels wide along every row
}

}  // namespace
}  // namespace nadir
