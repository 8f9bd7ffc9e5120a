// A reused AnalysisWorkspace must give exactly the results of a fresh one,
// whatever it analysed before: larger, smaller and empty clouds, holes,
// shuffled point order, other parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "engine/analysis/site_analysis.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

// Bit-for-bit equality (NaN equals NaN).
bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
}

void expect_same_cells(const PlaneGrid& a, const PlaneGrid& b) {
  ASSERT_EQ(a.rows, b.rows);
  ASSERT_EQ(a.cols, b.cols);
  EXPECT_EQ(a.has_camera, b.has_camera);
  EXPECT_TRUE(same(a.fx_px, b.fx_px) && same(a.cx_px, b.cx_px) && same(a.fy_px, b.fy_px) &&
              same(a.cy_px, b.cy_px));
  EXPECT_TRUE(same(a.mean_points_per_cell, b.mean_points_per_cell));
  ASSERT_EQ(a.cells.size(), b.cells.size());
  for (std::size_t i = 0; i < a.cells.size(); ++i) {
    const CellPlane &x = a.cells[i], &y = b.cells[i];
    ASSERT_EQ(x.points, y.points) << "cell " << i;
    ASSERT_EQ(x.valid, y.valid) << "cell " << i;
    ASSERT_EQ(x.valid_neighbors, y.valid_neighbors) << "cell " << i;
    const double xs[] = {x.a,
                         x.b,
                         x.c,
                         x.slope_deg,
                         x.neighbor_angle_deg,
                         x.kurtosis,
                         x.rms_residual_m,
                         x.area_m2,
                         x.points_bbox_area_m2,
                         x.x_min_m,
                         x.x_max_m,
                         x.y_min_m,
                         x.y_max_m,
                         x.centroid_z_m};
    const double ys[] = {y.a,
                         y.b,
                         y.c,
                         y.slope_deg,
                         y.neighbor_angle_deg,
                         y.kurtosis,
                         y.rms_residual_m,
                         y.area_m2,
                         y.points_bbox_area_m2,
                         y.x_min_m,
                         y.x_max_m,
                         y.y_min_m,
                         y.y_max_m,
                         y.centroid_z_m};
    for (std::size_t k = 0; k < std::size(xs); ++k)
      ASSERT_TRUE(same(xs[k], ys[k])) << "cell " << i << " field " << k;
  }
}

void expect_same(const SiteAnalysis& a, const SiteAnalysis& b) {
  expect_same_cells(a.grid, b.grid);
  const Traversability &s = a.traversability, &t = b.traversability;
  EXPECT_TRUE(same(s.slope_limit_deg, t.slope_limit_deg));
  EXPECT_EQ(s.acceptable, t.acceptable);
  EXPECT_EQ(s.region_of_cell, t.region_of_cell);
  EXPECT_EQ(s.largest_region, t.largest_region);
  ASSERT_EQ(s.regions.size(), t.regions.size());
  for (std::size_t k = 0; k < s.regions.size(); ++k) {
    EXPECT_EQ(s.regions[k].cells, t.regions[k].cells);
    EXPECT_TRUE(same(s.regions[k].area_m2, t.regions[k].area_m2));
  }
  ASSERT_EQ(s.dropoffs.size(), t.dropoffs.size());
  for (std::size_t k = 0; k < s.dropoffs.size(); ++k)
    EXPECT_TRUE(same(s.dropoffs[k].step_m, t.dropoffs[k].step_m));
  EXPECT_EQ(a.cables.edge_pixels, b.cables.edge_pixels);
  EXPECT_EQ(a.cables.hole_pixels, b.cables.hole_pixels);
  EXPECT_EQ(a.cables.rejected_lines, b.cables.rejected_lines);
  EXPECT_TRUE(same(a.cables.best_votes, b.cables.best_votes));
  ASSERT_EQ(a.cables.cables.size(), b.cables.cables.size());
  for (std::size_t k = 0; k < a.cables.cables.size(); ++k) {
    const Cable &x = a.cables.cables[k], &y = b.cables.cables[k];
    EXPECT_TRUE(same(x.theta_deg, y.theta_deg) && same(x.rho_px, y.rho_px));
    EXPECT_EQ(x.votes, y.votes);
    ASSERT_EQ(x.pixels.size(), y.pixels.size());
    for (std::size_t p = 0; p < x.pixels.size(); ++p) {
      EXPECT_EQ(x.pixels[p].row, y.pixels[p].row);
      EXPECT_EQ(x.pixels[p].col, y.pixels[p].col);
    }
  }
  EXPECT_EQ(a.site.found, b.site.found);
  EXPECT_EQ(a.site.row, b.site.row);
  EXPECT_EQ(a.site.col, b.site.col);
  EXPECT_TRUE(same(a.site.clearance_m, b.site.clearance_m));
}

struct Case {
  int width, height;
  double hole_fraction;
  bool cable, shuffle;
  int grid;
};

PointCloud make_cloud(const Case& c, std::uint32_t seed) {
  testing::SyntheticScene s;
  s.width = c.width;
  s.height = c.height;
  s.seed = seed;
  s.z_noise_m = 0.002;
  s.hole_fraction = c.hole_fraction;
  s.ground_height_m = testing::platform(-0.3, -0.2, 0.2, 0.25, 0.12);
  if (c.cable) s.cables.push_back({.center_x_m = 0.1, .orientation_deg = 70, .height_m = 0.4});
  PointCloud cloud = testing::make_synthetic_cloud(s);
  if (c.shuffle) std::shuffle(cloud.points.begin(), cloud.points.end(), std::mt19937(seed));
  return cloud;
}

TEST(AnalysisWorkspace, ReusedGivesTheResultsOfAFreshOneAcrossSizes) {
  // Large, then smaller, then larger again, with holes, shuffled order, an
  // empty cloud and other grid sizes in between: stale contents of every
  // buffer would show.
  const Case cases[] = {
      {640, 480, 0.0, true, false, 30},  {320, 240, 0.2, true, false, 30},
      {1280, 720, 0.1, true, false, 40}, {17, 11, 0.0, false, false, 30},
      {0, 0, 0.0, false, false, 30},     {640, 480, 0.2, true, true, 30},
      {160, 120, 0.0, true, false, 12},  {640, 480, 0.0, true, false, 30},
  };
  AnalysisWorkspace workspace;
  std::uint32_t seed = 7;
  int with_cables = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(::testing::Message() << c.width << "x" << c.height << " holes " << c.hole_fraction
                                      << (c.shuffle ? " shuffled" : ""));
    const PointCloud cloud = make_cloud(c, seed++);
    AnalysisParams params;
    params.terrain.grid_rows = params.terrain.grid_cols = c.grid;
    const SiteAnalysis fresh = analyze_cloud(cloud, params);
    const SiteAnalysis reused = analyze_cloud(cloud, params, &workspace);
    expect_same(fresh, reused);
    with_cables += !fresh.cables.cables.empty();
  }
  EXPECT_GE(with_cables, 4);  // the comparison covered detected cables too
}

TEST(AnalysisWorkspace, KurtosisAndParametersChangeBetweenCalls) {
  AnalysisWorkspace workspace;
  const PointCloud cloud = make_cloud({320, 240, 0.1, true, false, 30}, 3);
  for (int k = 0; k < 3; ++k) {
    AnalysisParams params;
    params.terrain.compute_kurtosis = k != 1;
    params.cables.theta_subdivisions = 8 - 3 * k;
    params.cables.rho_subdivisions = 1 + k;
    expect_same(analyze_cloud(cloud, params), analyze_cloud(cloud, params, &workspace));
  }
}

}  // namespace
}  // namespace nadir
