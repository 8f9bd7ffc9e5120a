// The site chosen after the rotation keeps clear of a cable that only the
// first view saw: the case the whole two-view mission exists for.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "mission/cross_view_site.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

CaptureOutcome capture_of(const testing::SyntheticScene& scene, double yaw_deg, int index) {
  CaptureOutcome c;
  c.capture_index = index;
  c.capture.cloud = testing::make_synthetic_cloud(scene);
  c.capture.pose.yaw_deg = yaw_deg;
  c.analysis = analyze_cloud(c.capture.cloud, AnalysisParams{});
  return c;
}

// Distance (m) from a cell's centroid to the line through (x, y) at orientation_deg.
double distance_to_line(const CellPlane& cell, double x_m, double y_m, double orientation_deg) {
  const double a = orientation_deg * std::numbers::pi / 180;
  return std::abs((cell.centroid_x_m - x_m) * std::sin(a) -
                  (cell.centroid_y_m - y_m) * std::cos(a));
}

TEST(TransferGroundPoint, FollowsTheYawBetweenTheCaptures) {
  CaptureOutcome a, b;
  b.capture.pose.yaw_deg = 90;  // nose from north to east
  b.capture.pose.east_m = 1;    // and 1 m east
  // 1 m to the right of the first camera (east) is right under the second.
  GroundPoint p = transfer_ground_point(a, b, {1, 0});
  EXPECT_NEAR(p.x_m, 0, 1e-9);
  EXPECT_NEAR(p.y_m, 0, 1e-9);
  // 1 m ahead of the first camera (camera y points to the tail) is world
  // (0, 1): from the second, facing east, 1 m north (its left, x = -1) and
  // 1 m west (behind it, y = +1).
  p = transfer_ground_point(a, b, {0, -1});
  EXPECT_NEAR(p.x_m, -1, 1e-9);
  EXPECT_NEAR(p.y_m, 1, 1e-9);
}

TEST(RecommendSiteAcrossViews, KeepsClearOfACableOnlyTheFirstViewSaw) {
  // View 1 (yaw 0) sees a cable at 80 deg through the ground point 0.12 m
  // right of the centre. After a 45 deg yaw it lies at 35 deg in the image,
  // through (0.085, -0.085), and stereo misses it there (invisible).
  testing::SyntheticScene first;
  first.cables.push_back({0.12, 0, 80, 0.6, 0.016, false});
  testing::SyntheticScene second;
  const double s = 0.12 * std::sqrt(0.5);
  second.cables.push_back({s, -s, 35, 0.6, 0.016, true});
  const CaptureOutcome one = capture_of(first, 0, 1), two = capture_of(second, 45, 2);
  ASSERT_EQ(one.analysis.cables.cables.size(), 1u);
  ASSERT_TRUE(two.analysis.cables.cables.empty()) << "the cable is hidden from view 2";

  CableMatchParams match;
  match.expected_rotation_deg = -45;
  const CableViewComparison views =
      compare_cable_views(one.analysis.cables.cables, two.analysis.cables.cables, match);
  ASSERT_EQ(views.hidden.size(), 1u);
  ASSERT_EQ(views.hidden[0].view, 1);

  // The thesis' rule (most clearance wins) shows the effect on this 1.4 m
  // wide view, too small for the robot's footprint under the default rule.
  const SiteParams rule = SiteParams::clearance_only();
  const std::vector<GroundPoint> none;
  const SiteRecommendation alone = recommend_site(
      {two.analysis.grid, two.analysis.traversability, two.capture.cloud, none, rule});
  const SiteRecommendation across = recommend_site_across_views(one, two, views, rule);
  ASSERT_TRUE(alone.found && across.found);
  const PlaneGrid& g = two.analysis.grid;
  const double alone_d = distance_to_line(g.at(alone.row, alone.col), s, -s, 35);
  const double across_d = distance_to_line(g.at(across.row, across.col), s, -s, 35);
  EXPECT_LT(alone_d, 0.15) << "view 2 alone puts the site next to the unseen cable";
  EXPECT_GT(across_d, 0.25) << "across both views the site keeps its distance";
  EXPECT_LT(across.clearance_m, alone.clearance_m) << "the cable counts in the clearance";
  EXPECT_LE(across.clearance_m, across_d + 0.05);
  // The distance a manual choice is checked with: to the nearest point
  // under the cable (its own stereo points: within a few cm of the line),
  // here of a mission recorded before maps were fused (no fused map).
  MissionModel m;
  m.captures[0] = std::make_shared<const CaptureOutcome>(one);
  m.captures[1] = std::make_shared<const CaptureOutcome>(two);
  m.cable_views = views;
  EXPECT_LT(nearest_cable_m(m, alone.row, alone.col), 0.15);
  EXPECT_GT(nearest_cable_m(m, across.row, across.col), 0.25);
  EXPECT_NEAR(nearest_cable_m(m, across.row, across.col), across_d, 0.08);
  // Under the default rule the site next to the unseen cable is refused.
  const SiteAssessment a = assess_site_in(m, SiteParams{}, alone.row, alone.col);
  ASSERT_FALSE(a.safe());
  EXPECT_NE(a.failures.back().find("from a cable (keep 0.50 m)"), std::string::npos)
      << a.failures.back();
}

}  // namespace
}  // namespace nadir
