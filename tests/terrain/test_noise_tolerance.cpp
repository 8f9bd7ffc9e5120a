// The acceptability tests under the rig's noise model (issue 11): one bad
// neighbour does not reject a flat cell, a truly tilted cell is still
// rejected, and the tolerance grows with the range as Z^2 / (f B) says.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/terrain/traversability.h"
#include "tests/support/synthetic_cloud.h"
#include "tests/terrain/terrain_fixtures.h"

namespace nadir {
namespace {

using terrain_test::border_u;
using terrain_test::border_v;
using terrain_test::cell_start_px;

struct Analysed {
  PlaneGrid grid;
  Traversability trav;
};

Analysed analyse(const testing::SyntheticScene& s, const TerrainParams& params) {
  Analysed a;
  a.grid = fit_plane_grid(testing::make_synthetic_cloud(s), params);
  a.trav = analyze_traversability(a.grid, params);
  return a;
}

std::size_t idx(int r, int c) { return std::size_t(r * 30 + c); }

// The thesis' test: a fixed limit, the mean over the neighbours.
TerrainParams thesis_rule() {
  TerrainParams p;
  p.noise_tolerance_sigmas = 0;
  p.median_neighbor_angle = false;
  p.slope_support_radius_cells = 0;
  return p;
}

// Ground x/y bounds of grid cell (r, c) at the ground datum (altitude 1.5 m).
struct CellBox {
  double x0, x1, y0, y1;
};
CellBox cell_box(const testing::SyntheticScene& s, int r, int c) {
  const double z = s.altitude_m;
  return {z * border_u(s, cell_start_px(c, s.width, 30)),
          z * border_u(s, cell_start_px(c + 1, s.width, 30)),
          z * border_v(s, cell_start_px(r, s.height, 30)),
          z * border_v(s, cell_start_px(r + 1, s.height, 30))};
}

// Flat ground at the datum except one cell's footprint, a ramp of
// `slope_deg` rising towards +x from its left edge (a plane the fit pulls
// steeply, as a cell under a cable or at the band edge does).
testing::SyntheticScene one_tilted_cell(int r, int c, double slope_deg) {
  testing::SyntheticScene s;
  const CellBox b = cell_box(s, r, c);
  const double k = std::tan(slope_deg * M_PI / 180.0);
  s.ground_height_m = [b, k](double x, double y) {
    const bool inside = x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
    return inside ? k * (x - b.x0) : 0.0;
  };
  s.z_noise_m = 0.0005;
  return s;
}

TEST(NoiseTolerance, FlatCellBesideOneTiltedNeighbourStaysAcceptable) {
  // A corner cell has 3 neighbours, an edge cell 5: one bad one weighs 1/3
  // or 1/5 of the thesis' mean. Cell (0, 1) beside a steep (0, 0).
  // The median is an option (off by default: measured, it let more clearly
  // unsafe cells through, see the README).
  const testing::SyntheticScene s = one_tilted_cell(0, 0, 60);
  TerrainParams robust;
  robust.median_neighbor_angle = true;
  const Analysed now = analyse(s, robust);
  ASSERT_TRUE(now.grid.at(0, 0).valid);
  EXPECT_GT(now.grid.at(0, 0).slope_deg, 30);
  EXPECT_EQ(now.trav.verdict[idx(0, 0)], CellVerdict::kSlopeAndNeighbour);
  for (const auto& [r, c] : {std::pair{0, 1}, std::pair{1, 0}, std::pair{1, 1}}) {
    SCOPED_TRACE(::testing::Message() << "cell " << r << "," << c);
    EXPECT_LT(now.grid.at(r, c).slope_deg, 0.5);
    EXPECT_TRUE(now.trav.acceptable[idx(r, c)]);
  }
  // The thesis' mean rejects the flat cells beside it, which is what the
  // median is for.
  const Analysed thesis = analyse(s, thesis_rule());
  EXPECT_EQ(thesis.trav.verdict[idx(0, 1)], CellVerdict::kNeighbourAngle);
  EXPECT_EQ(thesis.trav.verdict[idx(1, 0)], CellVerdict::kNeighbourAngle);
}

TEST(NoiseTolerance, TrulyTiltedCellIsStillRejected) {
  // Ground tilted 12 deg everywhere: over the limit plus any noise widening.
  testing::SyntheticScene s;
  s.ground_height_m = testing::tilted_ground(12);
  s.z_noise_m = 0.001;
  const Analysed a = analyse(s, TerrainParams{});
  for (std::size_t i = 0; i < a.grid.cells.size(); ++i) {
    ASSERT_TRUE(a.grid.cells[i].valid);
    EXPECT_FALSE(a.trav.acceptable[i]) << "cell " << i;
    EXPECT_EQ(a.trav.verdict[i], CellVerdict::kSlope) << "cell " << i;
  }
  // A 4 x 4 patch tilted 12 deg in flat ground: its inside cells are
  // rejected by their slope, whatever their tilted neighbours say.
  testing::SyntheticScene patch;
  const CellBox lo = cell_box(patch, 10, 10), hi = cell_box(patch, 13, 13);
  const double k = std::tan(12 * M_PI / 180.0);
  patch.ground_height_m = [lo, hi, k](double x, double y) {
    const bool inside = x >= lo.x0 && x < hi.x1 && y >= lo.y0 && y < hi.y1;
    return inside ? k * (x - lo.x0) : 0.0;
  };
  const Analysed p = analyse(patch, TerrainParams{});
  for (int r = 11; r <= 12; ++r)
    for (int c = 11; c <= 12; ++c) {
      EXPECT_NEAR(p.grid.at(r, c).slope_deg, 12, 0.5);
      EXPECT_EQ(p.trav.verdict[idx(r, c)], CellVerdict::kSlope);
    }
}

TEST(NoiseTolerance, ToleranceGrowsWithRange) {
  // sigma_z grows as Z^2 and a cell's extent as Z: the tilt sigma of the
  // same cell grows as Z, and so does the slope limit it is held to (until
  // the widening cap).
  TerrainParams params;
  params.noise_tolerance_sigmas = 2;   // off by default (measured): the model itself here
  params.max_noise_widening_deg = 90;  // no cap here
  testing::SyntheticScene near, far;
  near.altitude_m = 1.5;
  far.altitude_m = 3.0;
  const Analysed a = analyse(near, params), b = analyse(far, params);
  const CellPlane& cn = a.grid.at(15, 15);
  const CellPlane& cf = b.grid.at(15, 15);
  ASSERT_TRUE(cn.valid && cf.valid);
  EXPECT_GT(cn.slope_sigma_deg, 0);
  EXPECT_NEAR(cf.slope_sigma_deg / cn.slope_sigma_deg, 2.0, 0.02);
  // The closed form: sigma_z = Z^2 sd / (f B), per-axis tilt sigma
  // sigma_z sqrt(12 / (n w^2)) for n points spread evenly over a w x h
  // cell: about sqrt(6/n) sigma_z (1/w^2 + 1/h^2)^0.5.
  const double f = terrain_test::focal_px(near);
  const double sigma_z = 1.5 * 1.5 * params.disparity_sigma_px / (f * params.stereo_baseline_m);
  const double w = (cn.col1 - cn.col0) * 1.5 / f, h = (cn.row1 - cn.row0) * 1.5 / f;
  const double n = cn.points;
  const double expected_rad = sigma_z * std::sqrt(6.0 / n * (1 / (w * w) + 1 / (h * h)));
  EXPECT_NEAR(cn.slope_sigma_deg, std::atan(expected_rad) * 180 / M_PI, 0.05 * cn.slope_sigma_deg);
  const double limit_near = cell_slope_limit_deg(cn, a.trav.slope_limit_deg, params);
  const double limit_far = cell_slope_limit_deg(cf, b.trav.slope_limit_deg, params);
  EXPECT_DOUBLE_EQ(a.trav.slope_limit_deg, b.trav.slope_limit_deg);  // same density
  EXPECT_GT(limit_near, a.trav.slope_limit_deg);
  EXPECT_NEAR(limit_far - b.trav.slope_limit_deg, 2.0 * (limit_near - a.trav.slope_limit_deg),
              0.05 * (limit_far - b.trav.slope_limit_deg));
  // Fewer points (a partial cell) give a larger sigma too.
  testing::SyntheticScene holes = near;
  holes.hole_fraction = 0.6;
  const Analysed c = analyse(holes, params);
  EXPECT_GT(c.grid.at(15, 15).slope_sigma_deg, cn.slope_sigma_deg);
}

}  // namespace
}  // namespace nadir
