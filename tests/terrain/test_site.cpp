// Site recommendation: clearance from the region boundary (image edge
// included), drop-offs and hazards (the thesis' rule, SiteParams::
// clearance_only); room for the robot's footprint, level ground under it and
// distance from cables (the default rule); no site without a region.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/terrain/site.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/terrain_fixtures.h"

namespace nadir {
namespace {

using terrain_test::focal_px;
using terrain_test::platform_on_cells;

struct Analysed {
  PointCloud cloud;
  PlaneGrid grid;
  Traversability trav;
};

Analysed analyse(const testing::SyntheticScene& s) {
  Analysed a;
  a.cloud = testing::make_synthetic_cloud(s);
  a.grid = fit_plane_grid(a.cloud, TerrainParams{});
  a.trav = analyze_traversability(a.grid, TerrainParams{});
  return a;
}

// The thesis' rule: the most clearance wins, nothing else is required.
SiteRecommendation clearance_site(const Analysed& a, const std::vector<GroundPoint>& hazards = {}) {
  return recommend_site({a.grid, a.trav, a.cloud, hazards, SiteParams::clearance_only()});
}

// Ground point of a cell's central pixel on flat ground at 1.5 m.
std::array<double, 2> flat_centre(const CellPlane& c, double f) {
  const double row = 0.5 * (c.row0 + c.row1 - 1), col = 0.5 * (c.col0 + c.col1 - 1);
  return {1.5 * (col - 319.5) / f, 1.5 * (row - 239.5) / f};
}

TEST(Site, FlatGroundSiteIsCentral) {
  const testing::SyntheticScene s;
  const Analysed a = analyse(s);
  const SiteRecommendation site = clearance_site(a);
  ASSERT_TRUE(site.found) << site.reason;
  // Rows 14 and 15 are equally far (232 px) from the top/bottom image edge;
  // among the many columns that far from the side edges, column 15 (centre
  // pixel 330) is nearest the image centre; row 14 wins the exact tie.
  EXPECT_EQ(site.row, 14);
  EXPECT_EQ(site.col, 15);
  EXPECT_NEAR(site.clearance_m, 232.0 * 1.5 / focal_px(s), 1e-4);  // 0.507 m
}

TEST(Site, HazardsPushTheSiteAway) {
  const testing::SyntheticScene s;
  const Analysed a = analyse(s);
  const std::vector<GroundPoint> hazard{{0.0, 0.0}};  // under the image centre
  const SiteRecommendation site = clearance_site(a, hazard);
  ASSERT_TRUE(site.found);
  const auto centre = flat_centre(a.grid.at(site.row, site.col), focal_px(s));
  const double to_hazard = std::hypot(centre[0], centre[1]);
  EXPECT_GE(to_hazard, site.clearance_m - 1e-9);
  // Best trade-off: halfway between the hazard and a side edge (0.70 m away)
  // on the horizontal centre line, within one cell pitch.
  EXPECT_NEAR(site.clearance_m, 0.35, 0.03);
  EXPECT_NEAR(std::abs(centre[0]), 0.35, 0.05);
  EXPECT_LT(std::abs(centre[1]), 0.06);  // within two cell rows of the centre line

  // A line of hazards (a cable on the ground) along the vertical centre line.
  std::vector<GroundPoint> cable;
  for (int k = -60; k <= 60; ++k) cable.push_back({0.1, 0.01 * k});
  const SiteRecommendation away = clearance_site(a, cable);
  ASSERT_TRUE(away.found);
  const auto c2 = flat_centre(a.grid.at(away.row, away.col), focal_px(s));
  EXPECT_LT(c2[0], 0.0);  // the wider side, left of the cable
  EXPECT_NEAR(away.clearance_m, std::min(c2[0] + 0.6995, 0.1 - c2[0]), 1e-3);
}

TEST(Site, StaysOffThePlatformAndAwayFromItsEdges) {
  const Analysed a = analyse(platform_on_cells(10, 20, 10, 20, 0.1));
  const SiteRecommendation site = clearance_site(a);
  ASSERT_TRUE(site.found);
  EXPECT_EQ(a.trav.region_of_cell[std::size_t(site.row * 30 + site.col)], 0);
  // The ground ring is at most 10 cells wide: clearance is bounded by half a
  // ring width (10 cells x 16 rows x 1.5 m / f / 2 = 0.175 m), or a little more
  // in the corners.
  EXPECT_GT(site.clearance_m, 0.1);
  EXPECT_LT(site.clearance_m, 0.3);
}

// A drop-off inside the region (the thesis' Figure 3.23) is kept clear of too.
TEST(Site, DropOffInsideTheRegionCounts) {
  const testing::SyntheticScene s;
  Analysed a = analyse(s);
  a.trav.dropoffs.push_back({14 * 30 + 15, 15 * 30 + 15, 0.06});
  const SiteRecommendation site = clearance_site(a);
  ASSERT_TRUE(site.found);
  EXPECT_FALSE(site.row == 14 && site.col == 15);
  EXPECT_LT(site.clearance_m, 232.0 * 1.5 / focal_px(s) - 1e-3);
}

TEST(Site, NoRegionMeansNoSite) {
  const PlaneGrid empty = fit_plane_grid(PointCloud{}, TerrainParams{});
  const Traversability t = analyze_traversability(empty, TerrainParams{});
  const PointCloud none_cloud;
  const SiteRecommendation site = recommend_site({empty, t, none_cloud, {}, SiteParams{}});
  EXPECT_FALSE(site.found);
  EXPECT_FALSE(site.reason.empty());

  PointCloud holes = testing::make_synthetic_cloud(testing::SyntheticScene{});
  holes.points.clear();
  const PlaneGrid g = fit_plane_grid(holes, TerrainParams{});
  const Traversability tg = analyze_traversability(g, TerrainParams{});
  const SiteRecommendation none = recommend_site({g, tg, holes, {}, SiteParams{}});
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.reason.find("no traversable region"), std::string::npos);

  const Traversability mismatched;
  EXPECT_FALSE(recommend_site({g, mismatched, holes, {}, SiteParams{}}).found);
}

// The default rule on flat ground: the central cell, with room for the
// robot's disc (0.39 m half diagonal with margin + 1.5 m x tan 1 deg sway).
TEST(SiteFootprint, FlatGroundFitsTheRobot) {
  const Analysed a = analyse(testing::SyntheticScene{});
  const SiteParams params;
  const SiteRecommendation site = recommend_site({a.grid, a.trav, a.cloud, {}, params});
  ASSERT_TRUE(site.found) << site.reason;
  EXPECT_EQ(site.row, 14);
  EXPECT_EQ(site.col, 15);
  const SiteAssessment s = assess_site({a.grid, a.trav, a.cloud, {}, params}, site.row, site.col);
  EXPECT_TRUE(s.safe());
  EXPECT_NEAR(s.footprint_radius_m, 0.5 * std::hypot(0.6, 0.5) + 1.5 * std::tan(M_PI / 180), 1e-3);
  EXPECT_GE(s.boundary_m, s.footprint_radius_m);
  EXPECT_LT(s.ground.tilt_deg, 0.1);
  EXPECT_LT(s.ground.step_m, 0.002);
  EXPECT_GT(s.ground.points, 10000);
}

// A corner cell has ground as flat as the centre's, but most of the
// footprint's disc lies beyond the image: too little of it was seen; with
// SiteParams::require_room, there is no room for the robot either.
TEST(SiteFootprint, ACellTooNearTheEdgeIsRefused) {
  const Analysed a = analyse(testing::SyntheticScene{});
  const SiteAssessment s = assess_site({a.grid, a.trav, a.cloud, {}, SiteParams{}}, 2, 3);
  ASSERT_FALSE(s.safe());
  EXPECT_NE(s.failures.front().find("stereo saw"), std::string::npos) << s.failures.front();
  EXPECT_LT(s.boundary_m, s.footprint_radius_m);
  SiteParams room;
  room.require_room = true;
  const SiteAssessment r = assess_site({a.grid, a.trav, a.cloud, {}, room}, 2, 3);
  ASSERT_FALSE(r.safe());
  EXPECT_NE(r.failures.front().find("the robot needs 0.42 m all round"), std::string::npos)
      << r.failures.front();
}

// Cable clearance is a rule, not a trade-off: 0.5 m by default.
TEST(SiteFootprint, ACableNearerThanTheClearanceRefusesTheCell) {
  const Analysed a = analyse(testing::SyntheticScene{});
  const std::vector<GroundPoint> cable{{0.0, 0.0}, {0.0, 0.3}, {0.0, -0.3}};
  const SiteInputs in{a.grid, a.trav, a.cloud, cable, SiteParams{}};
  const SiteAssessment centre = assess_site(in, 14, 15);
  ASSERT_FALSE(centre.safe());
  EXPECT_NE(centre.failures.back().find("from a cable (keep 0.50 m)"), std::string::npos);
  // The image is 1.4 m wide at 1.5 m. 0.5 m from a cable along its middle
  // 79 % of the footprint's disc is in view (75 % needed), but the tether,
  // swaying 1 deg, passes a cable on the ground 1.5 m x tan 1 deg = 0.026 m
  // nearer: no place is both.
  const SiteRecommendation swaying = recommend_site(in);
  EXPECT_FALSE(swaying.found);
  EXPECT_NE(swaying.reason.find("too little seen"), std::string::npos) << swaying.reason;
  // A cell 0.54 m from the cable, on a gusty day (3 deg: 0.079 m).
  SiteParams gusty;
  gusty.sway_deg = 3;
  const SiteAssessment beside = assess_site({a.grid, a.trav, a.cloud, cable, gusty}, 14, 26);
  ASSERT_GE(beside.hazard_m, 0.5);
  ASSERT_LT(beside.hazard_m, 0.5 + 0.079);
  EXPECT_NEAR(beside.tether_m, beside.hazard_m - 1.5 * std::tan(3 * M_PI / 180), 0.005);
  ASSERT_FALSE(beside.failures.empty());
  EXPECT_NE(beside.failures.front().find("the tether, swaying 3.0 deg, passes"), std::string::npos)
      << beside.failures.front();
  SiteParams still;
  still.sway_deg = 0;
  const SiteRecommendation site = recommend_site({a.grid, a.trav, a.cloud, cable, still});
  ASSERT_TRUE(site.found) << site.reason;
  EXPECT_GE(assess_site({a.grid, a.trav, a.cloud, cable, still}, site.row, site.col).hazard_m, 0.5);
  SiteParams room;
  room.require_room = true;
  const SiteRecommendation none = recommend_site({a.grid, a.trav, a.cloud, cable, room});
  EXPECT_FALSE(none.found);
  EXPECT_NE(none.reason.find("have room for the robot"), std::string::npos) << none.reason;
  SiteParams near;
  near.cable_clearance_m = 0.2;
  const SiteRecommendation ok = recommend_site({a.grid, a.trav, a.cloud, cable, near});
  ASSERT_TRUE(ok.found) << ok.reason;
  EXPECT_GE(assess_site({a.grid, a.trav, a.cloud, cable, near}, ok.row, ok.col).hazard_m, 0.2);
}

// Ground steeper than the touchdown limit: every cell is acceptable for
// driving (12 deg < the 20 deg cap on sparse clouds does not apply: the
// dense limit is 2100 / 341 = 6.2 deg, so use a looser terrain limit), but
// the robot may not be set down on it.
TEST(SiteFootprint, TiltedGroundIsRefusedAtTouchdown) {
  testing::SyntheticScene scene;
  scene.ground_height_m = testing::tilted_ground(12);
  Analysed a;
  a.cloud = testing::make_synthetic_cloud(scene);
  TerrainParams loose;
  loose.density_limit_base = 1e5;
  a.grid = fit_plane_grid(a.cloud, loose);
  a.trav = analyze_traversability(a.grid, loose);
  ASSERT_GE(a.trav.largest_region, 0);
  const SiteRecommendation site = recommend_site({a.grid, a.trav, a.cloud, {}, SiteParams{}});
  EXPECT_FALSE(site.found);
  EXPECT_NE(site.reason.find("tilts 12.0 deg (limit 10.0 deg)"), std::string::npos) << site.reason;
  SiteParams steep;
  steep.max_tilt_deg = 15;
  EXPECT_TRUE(recommend_site({a.grid, a.trav, a.cloud, {}, steep}).found);
}

// Not a benchmark (those live in tests/bench): prints the cost of a dense
// cloud's analysis for the record, asserts nothing about time.
TEST(Site, ReportsDenseCloudTiming) {
  const PointCloud cloud = testing::make_synthetic_cloud(testing::SyntheticScene{});
  const int reps = 30;
  double fit_ms = 1e9, trav_ms = 1e9, site_ms = 1e9;  // best of reps: least disturbed
  for (int k = 0; k < reps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const PlaneGrid g = fit_plane_grid(cloud, TerrainParams{});
    const auto t1 = std::chrono::steady_clock::now();
    const Traversability t = analyze_traversability(g, TerrainParams{});
    const auto t2 = std::chrono::steady_clock::now();
    const SiteRecommendation site = recommend_site({g, t, cloud, {}, SiteParams{}});
    const auto t3 = std::chrono::steady_clock::now();
    ASSERT_TRUE(site.found);
    fit_ms = std::min(fit_ms, std::chrono::duration<double, std::milli>(t1 - t0).count());
    trav_ms = std::min(trav_ms, std::chrono::duration<double, std::milli>(t2 - t1).count());
    site_ms = std::min(site_ms, std::chrono::duration<double, std::milli>(t3 - t2).count());
  }
  std::printf(
      "dense 640x480, best of %d: fit_plane_grid %.3f ms, analyze_traversability %.3f ms, "
      "recommend_site %.3f ms\n",
      reps, fit_ms, trav_ms, site_ms);
}

}  // namespace
}  // namespace nadir
