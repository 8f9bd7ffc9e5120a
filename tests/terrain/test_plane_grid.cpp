// Plane grid: per-cell least-squares planes, slopes, areas, the recovered
// camera model and the pixel -> ground mapping, on synthetic clouds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "engine/terrain/plane_grid.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/terrain_fixtures.h"

namespace nadir {
namespace {

using terrain_test::focal_px;
using terrain_test::footprint_m2;

TEST(PlaneGrid, FlatGroundIsLevelEverywhere) {
  const testing::SyntheticScene s;
  const PointCloud cloud = testing::make_synthetic_cloud(s);
  const PlaneGrid g = fit_plane_grid(cloud, TerrainParams{});
  ASSERT_EQ(g.rows, 30);
  ASSERT_EQ(g.cols, 30);
  ASSERT_EQ(g.cells.size(), 900u);
  EXPECT_NEAR(g.mean_points_per_cell, 640.0 * 480.0 / 900.0, 1e-9);
  int total_points = 0;
  double area = 0, bbox_area = 0;
  for (const CellPlane& c : g.cells) {
    ASSERT_TRUE(c.valid) << c.row << "," << c.col;
    EXPECT_LT(c.slope_deg, 0.01);
    EXPECT_LT(c.neighbor_angle_deg, 0.01);
    EXPECT_NEAR(c.centroid_z_m, 1.5, 1e-5);
    EXPECT_NEAR(c.c, 1.5, 1e-4);
    EXPECT_NEAR(c.normal[2], 1.0, 1e-8);
    EXPECT_TRUE(std::isnan(c.kurtosis));  // kurtosis off by default
    EXPECT_EQ(c.points, (c.row1 - c.row0) * (c.col1 - c.col0));
    total_points += c.points;
    area += c.area_m2;
    bbox_area += c.points_bbox_area_m2;
  }
  EXPECT_EQ(total_points, 640 * 480);
  // Half-open, non-overlapping pixel ranges with integer-division starts.
  EXPECT_EQ(g.at(0, 1).col0, 21);
  EXPECT_EQ(g.at(0, 0).col1, 21);
  EXPECT_EQ(g.at(1, 0).row0, 16);
  EXPECT_EQ(g.at(29, 29).row1, 480);
  EXPECT_EQ(g.at(29, 29).col1, 640);
  EXPECT_FALSE(g.at(30, 0).valid);  // out of range: placeholder, no crash
  // Ray-based cell areas tile the camera footprint; the thesis' bounding box
  // misses about one pixel pitch per cell and side.
  const double footprint = footprint_m2(s, 1.5);
  EXPECT_NEAR(area, footprint, 1e-3 * footprint);
  // (Cells are 21 or 22 pixels wide, 16 high: the boxes span w-1 by h-1.)
  EXPECT_NEAR(bbox_area / footprint, (640.0 - 30) * (480.0 - 30) / (640.0 * 480.0), 1e-3);
  // The pinhole recovered from the points.
  ASSERT_TRUE(g.has_camera);
  EXPECT_NEAR(g.fx_px, focal_px(s), 1e-2);
  EXPECT_NEAR(g.fy_px, focal_px(s), 1e-2);
  EXPECT_NEAR(g.cx_px, 319.5, 1e-2);
  EXPECT_NEAR(g.cy_px, 239.5, 1e-2);
}

// The thesis took the normal as (A, B, C) normalised, which made slopes grow
// with the distance to the ground; (-A, -B, 1) does not.
TEST(PlaneGrid, TiltedSlopeIsIndependentOfAltitude) {
  for (const double slope : {10.0, 30.0}) {
    for (const double altitude : {1.5, 3.0, 6.0}) {
      testing::SyntheticScene s;
      s.altitude_m = altitude;
      s.ground_height_m = testing::tilted_ground(slope);
      const PlaneGrid g = fit_plane_grid(testing::make_synthetic_cloud(s), TerrainParams{});
      double worst = 0;
      for (const CellPlane& c : g.cells) {
        ASSERT_TRUE(c.valid);
        worst = std::max(worst, std::abs(c.slope_deg - slope));
        // Rising towards +x = closer to the camera: z falls with x.
        EXPECT_NEAR(c.a, -std::tan(slope * std::numbers::pi / 180), 1e-3);
        EXPECT_NEAR(c.b, 0.0, 1e-3);
        EXPECT_GT(c.normal[0], 0.0);
      }
      EXPECT_LT(worst, 0.5) << "slope " << slope << " altitude " << altitude;
    }
  }
}

// Coordinates hundreds of metres from the origin: centred sums keep the fit
// exact where raw float-sized sums would not.
TEST(PlaneGrid, FarAwayCloudStaysWellConditioned) {
  testing::SyntheticScene s;
  s.altitude_m = 400;
  s.ground_height_m = testing::tilted_ground(10);
  const PlaneGrid g = fit_plane_grid(testing::make_synthetic_cloud(s), TerrainParams{});
  for (const CellPlane& c : g.cells) {
    ASSERT_TRUE(c.valid);
    EXPECT_NEAR(c.slope_deg, 10.0, 0.2);
  }
}

// Keeps the points of cell (0, 0) accepted by `keep`, all others untouched.
template <typename Keep>
PointCloud thin_cell00(PointCloud cloud, Keep keep) {
  CloudPoints out;
  for (const CloudPoint& p : cloud.points) {
    const bool in00 = p.row < 16 && p.col < 21;
    if (!in00 || keep(p)) out.push_back(p);
  }
  cloud.points = out;
  return cloud;
}

TEST(PlaneGrid, TooFewOrCollinearPointsLeaveTheCellInvalid) {
  const PointCloud flat = testing::make_synthetic_cloud(testing::SyntheticScene{});
  const auto corner = [](int n) {
    return [n](const CloudPoint& p) {
      return (p.row == 0 && p.col < 2) || (p.row == 1 && p.col < n - 2);
    };
  };
  {
    const PlaneGrid g = fit_plane_grid(thin_cell00(flat, corner(3)), TerrainParams{});
    EXPECT_EQ(g.at(0, 0).points, 3);
    EXPECT_FALSE(g.at(0, 0).valid);
    EXPECT_TRUE(g.at(0, 1).valid);
    EXPECT_EQ(g.at(0, 1).valid_neighbors, 4);  // (0,0) is not counted
  }
  {
    const PlaneGrid g = fit_plane_grid(thin_cell00(flat, corner(4)), TerrainParams{});
    EXPECT_EQ(g.at(0, 0).points, 4);
    EXPECT_TRUE(g.at(0, 0).valid);
    EXPECT_NEAR(g.at(0, 0).slope_deg, 0.0, 0.01);
  }
  {
    // 21 points on one image row lie on one ground line: no plane.
    const PlaneGrid g = fit_plane_grid(
        thin_cell00(flat, [](const CloudPoint& p) { return p.row == 7; }), TerrainParams{});
    EXPECT_EQ(g.at(0, 0).points, 21);
    EXPECT_FALSE(g.at(0, 0).valid);
  }
}

TEST(PlaneGrid, EmptyAndAllHoleCloudsGiveInvalidCells) {
  PointCloud empty;
  const PlaneGrid e = fit_plane_grid(empty, TerrainParams{});
  EXPECT_EQ(e.cells.size(), 900u);
  EXPECT_EQ(e.mean_points_per_cell, 0.0);
  EXPECT_FALSE(e.has_camera);
  for (const CellPlane& c : e.cells) EXPECT_FALSE(c.valid);
  EXPECT_FALSE(pixel_to_ground_m(e, 10, 10).has_value());

  PointCloud holes = testing::make_synthetic_cloud(testing::SyntheticScene{});
  holes.points.clear();
  const PlaneGrid h = fit_plane_grid(holes, TerrainParams{});
  for (const CellPlane& c : h.cells) EXPECT_FALSE(c.valid);
  EXPECT_FALSE(pixel_to_ground_m(h, 240, 320).has_value());

  // Every point on one spot: degenerate, not a crash.
  PointCloud spot = holes;
  for (int k = 0; k < 50; ++k) {
    CloudPoint p;
    p.x_m = 0.1f;
    p.y_m = 0.2f;
    p.z_m = 1.5f;
    p.row = std::uint16_t(100 + k % 5);
    p.col = std::uint16_t(100 + k / 5);
    spot.points.push_back(p);
  }
  const PlaneGrid sp = fit_plane_grid(spot, TerrainParams{});
  for (const CellPlane& c : sp.cells) EXPECT_FALSE(c.valid);
}

// Bad data is skipped or leaves cells invalid; nothing aborts.
TEST(PlaneGrid, GarbagePointsAreSkipped) {
  PointCloud cloud = testing::make_synthetic_cloud(testing::SyntheticScene{});
  const float inf = std::numeric_limits<float>::infinity();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t k = 0; k < cloud.points.size(); k += 7) {
    CloudPoint& p = cloud.points[k];
    switch (k % 4) {
      case 0:
        p.x_m = nan;
        break;
      case 1:
        p.z_m = inf;
        break;
      case 2:
        p.row = 60000;
        break;  // outside the image
      default:
        p.y_m = -inf;
        break;
    }
  }
  TerrainParams params;
  params.compute_kurtosis = true;
  const PlaneGrid g = fit_plane_grid(cloud, params);
  for (const CellPlane& c : g.cells) {
    ASSERT_TRUE(c.valid);
    EXPECT_LT(c.slope_deg, 0.01);
    EXPECT_TRUE(std::isfinite(c.area_m2));
  }
  params.grid_rows = 0;  // nonsense sizes are clamped
  params.grid_cols = 1 << 30;
  const PlaneGrid odd = fit_plane_grid(cloud, params);
  EXPECT_EQ(odd.rows, 1);
  EXPECT_EQ(odd.cols, 4096);
}

TEST(PlaneGrid, KurtosisOfGaussianResidualsIsNearZero) {
  testing::SyntheticScene s;
  s.z_noise_m = 0.004;
  TerrainParams params;
  params.compute_kurtosis = true;
  const PlaneGrid g = fit_plane_grid(testing::make_synthetic_cloud(s), params);
  double sum = 0, rms = 0;
  for (const CellPlane& c : g.cells) {
    ASSERT_TRUE(std::isfinite(c.kurtosis));
    sum += c.kurtosis;
    rms += c.rms_residual_m;
  }
  EXPECT_NEAR(sum / 900, 0.0, 0.1);  // Gaussian: excess kurtosis 0
  EXPECT_NEAR(rms / 900, 0.004, 0.0003);
}

// 3 mm depth noise on a 47 x 35 mm cell of 341 points tilts its plane by
// about sigma / (sqrt(n) * extent / sqrt(12)): 0.7 degrees along x, 0.9 along
// y, 1.0 degrees on average in the image centre. Off-centre, stereo noise
// moves points along their rays (x = z u), which biases z = a x + b y + c
// towards the ray by sigma^2 u / var(x): up to 1.3 degrees at the image edge.
TEST(PlaneGrid, NoisyFlatGroundStaysNearlyLevel) {
  testing::SyntheticScene s;
  s.z_noise_m = 0.003;
  const PlaneGrid g = fit_plane_grid(testing::make_synthetic_cloud(s), TerrainParams{});
  double sum = 0, centre_sum = 0, worst = 0;
  int centre_cells = 0;
  for (const CellPlane& c : g.cells) {
    sum += c.slope_deg;
    worst = std::max(worst, c.slope_deg);
    if (c.row >= 10 && c.row < 20 && c.col >= 10 && c.col < 20) {
      centre_sum += c.slope_deg;
      ++centre_cells;
    }
  }
  std::printf("noisy flat: mean slope %.3f deg, centre %.3f deg, worst %.3f deg\n", sum / 900,
              centre_sum / centre_cells, worst);
  EXPECT_NEAR(centre_sum / centre_cells, 1.0, 0.3);
  EXPECT_NEAR(sum / 900, 1.5, 0.3);
  EXPECT_LT(worst, 6.0);
}

TEST(PlaneGrid, PixelToGroundFollowsTheCameraEvenInHoles) {
  testing::SyntheticScene s;
  s.hole_fraction = 0.2;
  PointCloud cloud = testing::make_synthetic_cloud(s);
  // Empty cell (5, 5) entirely: its pixels are mapped through a neighbour.
  std::erase_if(cloud.points, [](const CloudPoint& p) {
    return p.row >= 80 && p.row < 96 && p.col >= 106 && p.col < 128;
  });
  const PlaneGrid g = fit_plane_grid(cloud, TerrainParams{});
  EXPECT_FALSE(g.at(5, 5).valid);
  const double f = focal_px(s);
  for (const auto& px :
       {std::array<double, 2>{0, 0}, {479, 639}, {240.5, 319.5}, {88, 117}, {100.25, 600.75}}) {
    const auto xy = pixel_to_ground_m(g, px[0], px[1]);
    ASSERT_TRUE(xy.has_value());
    EXPECT_NEAR((*xy)[0], 1.5 * (px[1] - 319.5) / f, 1e-4);
    EXPECT_NEAR((*xy)[1], 1.5 * (px[0] - 239.5) / f, 1e-4);
  }
  EXPECT_FALSE(pixel_to_ground_m(g, std::nan(""), 3).has_value());
}

TEST(PlaneGrid, PixelToGroundOnTiltedGround) {
  testing::SyntheticScene s;
  s.ground_height_m = testing::tilted_ground(20);
  const PlaneGrid g = fit_plane_grid(testing::make_synthetic_cloud(s), TerrainParams{});
  const double f = focal_px(s), t = std::tan(20 * std::numbers::pi / 180);
  for (const double col : {10.0, 320.0, 630.0}) {
    // Ray u meets z = 1.5 - t x at z = 1.5 / (1 + t u).
    const double u = (col - 319.5) / f, v = (100 - 239.5) / f;
    const double z = 1.5 / (1 + t * u);
    const auto xy = pixel_to_ground_m(g, 100, col);
    ASSERT_TRUE(xy.has_value());
    EXPECT_NEAR((*xy)[0], z * u, 1e-4);
    EXPECT_NEAR((*xy)[1], z * v, 1e-4);
  }
}

}  // namespace
}  // namespace nadir
