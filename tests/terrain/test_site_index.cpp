// Site choice by the segment index equals the loops over every obstacle and
// hazard it replaced (tests/terrain/brute_force_site.*): the same cell, the
// same clearance to the bit, the same reason, under each rule and at a fine
// grid; and each cell's distances alike.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/terrain/site.h"
#include "engine/terrain/site_scratch.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/brute_force_site.h"

namespace nadir {
namespace {

struct Analysed {
  PointCloud cloud;
  PlaneGrid grid;
  Traversability trav;
};

// The benchmark's scene (a platform and a cable) at `grid` cells a side.
Analysed analyse(int grid, double z_noise_m, int width_px = 640, bool platform = true) {
  testing::SyntheticScene s;
  s.width = width_px;
  s.height = width_px * 3 / 4;
  if (platform) s.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
  s.z_noise_m = z_noise_m;
  TerrainParams p;
  p.grid_rows = p.grid_cols = grid;
  Analysed a;
  a.cloud = testing::make_synthetic_cloud(s);
  a.grid = fit_plane_grid(a.cloud, p);
  a.trav = analyze_traversability(a.grid, p);
  return a;
}

// Two cables' ground points at their heights (as cable_hazards gives them),
// one across the middle and one along the top, and two a cable detector
// could not place: no height, no position.
std::vector<GroundPoint> cable_points(double spacing_m, double middle_x_m = 0.1) {
  std::vector<GroundPoint> h;
  const double c = std::cos(70 * M_PI / 180), s = std::sin(70 * M_PI / 180);
  for (double t = -0.55; t <= 0.55; t += spacing_m) h.push_back({middle_x_m + t * c, t * s, 0.4});
  for (double x = -0.7; x <= 0.0; x += spacing_m) h.push_back({x, -0.55, 1.0});
  h.push_back({0.45, 0.3, NAN});
  h.push_back({std::numeric_limits<double>::infinity(), 0.1, 0.4});
  return h;
}

void expect_same(const SiteInputs& in, const char* what) {
  const SiteRecommendation site = recommend_site(in);
  const SiteRecommendation brute = brute_force::recommend_site(in);
  EXPECT_EQ(site.found, brute.found) << what;
  EXPECT_EQ(site.row, brute.row) << what;
  EXPECT_EQ(site.col, brute.col) << what;
  EXPECT_EQ(site.clearance_m, brute.clearance_m) << what;  // to the bit
  EXPECT_EQ(site.reason, brute.reason) << what;
}

// 240 x 240 cells on the 640 x 480 cloud: the most clearance (the thesis'
// rule) among 57,600 cells, each measured against about 1,400 obstacles and
// 190 hazards.
TEST(SiteIndex, SameChoiceAsTheLoopsAtA240Grid) {
  const Analysed a = analyse(240, 0);
  expect_same({a.grid, a.trav, a.cloud, cable_points(0.01), SiteParams::clearance_only()},
              "clearance only");
}

// The default rule at 240 x 240 on flat ground, the cable near the right
// edge: clearances tie in mirror-image cells, so the ties' order decides.
TEST(SiteIndex, SameChoiceAsTheLoopsAtA240GridOnFlatGround) {
  const Analysed a = analyse(240, 0, 640, false);
  expect_same({a.grid, a.trav, a.cloud, cable_points(0.01, 0.75), SiteParams{}},
              "the default rule");
}

// Hazards at 23 heights: the tether is measured hazard by hazard near the
// nearest.
std::vector<GroundPoint> at_many_heights(std::vector<GroundPoint> h) {
  for (std::size_t k = 0; k < h.size(); ++k) h[k].height_m = 0.05 * double(k % 23);
  return h;
}

// Every rule, on a noisy cloud whose steep cells scatter obstacles all over
// (a quarter of the points, so that the loops' disc fits stay quick).
TEST(SiteIndex, SameChoiceAsTheLoopsUnderEveryRule) {
  const Analysed a = analyse(60, 0.002, 320);
  const std::vector<GroundPoint> hazards = cable_points(0.004);
  expect_same({a.grid, a.trav, a.cloud, hazards, SiteParams{}}, "the default rule");
  SiteParams p;
  p.require_room = true;
  expect_same({a.grid, a.trav, a.cloud, hazards, p}, "room required");
  expect_same({a.grid, a.trav, a.cloud, {}, p}, "room required, no hazards");
  p.cable_clearance_m = 0.35;
  p.sway_deg = 10;
  expect_same({a.grid, a.trav, a.cloud, at_many_heights(hazards), p}, "room required, 23 heights");
  p = SiteParams::clearance_only();
  expect_same({a.grid, a.trav, a.cloud, hazards, p}, "clearance only");
  p = SiteParams{};
  p.cable_clearance_m = 100;  // every cell measured, none judged
  expect_same({a.grid, a.trav, a.cloud, hazards, p}, "no cell clear");
}

// Buffers kept from another choice (another cloud and grid) change nothing.
TEST(SiteIndex, SameChoiceWithBuffersKeptFromAnother) {
  const Analysed a = analyse(60, 0.002, 320), b = analyse(120, 0.0, 640, false);
  const std::vector<GroundPoint> hazards = cable_points(0.004);
  SiteScratch scratch;
  recommend_site({b.grid, b.trav, b.cloud, hazards, SiteParams{}, nullptr, &scratch});
  const SiteRecommendation kept =
      recommend_site({a.grid, a.trav, a.cloud, hazards, SiteParams{}, nullptr, &scratch});
  const SiteRecommendation fresh = recommend_site({a.grid, a.trav, a.cloud, hazards, SiteParams{}});
  EXPECT_EQ(kept.found, fresh.found);
  EXPECT_EQ(kept.row, fresh.row);
  EXPECT_EQ(kept.col, fresh.col);
  EXPECT_EQ(kept.reason, fresh.reason);
}

TEST(SiteIndex, EachCellMeasuresAsByTheLoops) {
  const Analysed a = analyse(60, 0.002, 320);
  const std::vector<GroundPoint> hazards = at_many_heights(cable_points(0.004));
  SiteParams p;
  p.sway_deg = 5;
  const SiteInputs in{a.grid, a.trav, a.cloud, hazards, p};
  int measured = 0;
  for (std::size_t i = 0; i < a.grid.cells.size(); i += 37) {
    const CellPlane& c = a.grid.cells[i];
    if (!c.valid) continue;
    const SiteAssessment s = assess_site(in, c.row, c.col);
    const SiteAssessment b = brute_force::measure_room(in, c.row, c.col);
    EXPECT_EQ(s.boundary_m, b.boundary_m) << c.row << ", " << c.col;
    EXPECT_EQ(s.hazard_m, b.hazard_m) << c.row << ", " << c.col;
    EXPECT_EQ(s.tether_m, b.tether_m) << c.row << ", " << c.col;
    EXPECT_EQ(s.footprint_radius_m, b.footprint_radius_m);
    ASSERT_FALSE(b.failures.size() > s.failures.size());
    for (std::size_t k = 0; k < b.failures.size(); ++k) EXPECT_EQ(s.failures[k], b.failures[k]);
    ++measured;
  }
  EXPECT_GT(measured, 50);
}

}  // namespace
}  // namespace nadir
