// PointCloud basics and the synthetic cloud builder the other tests rely on.
#include <gtest/gtest.h>

#include "engine/cloud/point_cloud.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

TEST(PointCloud, CompactInMemory) { EXPECT_LE(sizeof(CloudPoint), 24u); }

// The points live in huge-page blocks from 256 KiB on: growing across that
// size (heap to mapping) and between mappings keeps every value.
TEST(PointCloud, PointsKeepTheirValuesAsTheyGrowIntoHugePages) {
  CloudPoints points;
  for (int k = 0; k < 300000; ++k) {  // 7.2 MB: several reallocations, both kinds
    CloudPoint p;
    p.x_m = float(k);
    p.col = std::uint16_t(k % 640);
    points.push_back(p);
  }
  for (int k = 0; k < 300000; k += 997) {
    ASSERT_EQ(points[std::size_t(k)].x_m, float(k));
    ASSERT_EQ(points[std::size_t(k)].col, k % 640);
  }
  CloudPoints copy = points;
  points.clear();
  points.shrink_to_fit();
  EXPECT_EQ(copy.size(), 300000u);
  EXPECT_EQ(copy.back().x_m, 299999.0f);
}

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
