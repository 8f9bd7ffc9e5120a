// Cell colours of the 3D view and terrain map: BGR conversion, the green-red ramp, F1-F5 modes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <ostream>

#include "ui/cell_colors.h"

namespace nadir::ui {

std::ostream& operator<<(std::ostream& os, const Rgb& c) {
  return os << "rgb(" << int(c.r) << ", " << int(c.g) << ", " << int(c.b) << ")";
}

namespace {

TEST(CellColors, Names) {
  EXPECT_STREQ(cell_coloring_name(CellColoring::Slope), "slope");
  EXPECT_STREQ(cell_coloring_name(CellColoring::NeighborAngle), "neighbour angle");
  EXPECT_STREQ(cell_coloring_name(CellColoring::Acceptability), "acceptability");
  EXPECT_STREQ(cell_coloring_name(CellColoring::Kurtosis), "kurtosis");
  EXPECT_STREQ(cell_coloring_name(CellColoring::Traversability), "traversability");
}

TEST(CellColors, RgbFromBgr) {
  EXPECT_EQ(rgb_from_bgr(cv::Scalar(200, 200, 0)), (Rgb{0, 200, 200}));  // the teal region
  EXPECT_EQ(rgb_from_bgr(cv::Scalar(50, 50, 220)), (Rgb{220, 50, 50}));
  EXPECT_EQ(rgb_from_bgr(cv::Scalar(-5, 300, 12.7)), (Rgb{12, 255, 0}));  // clamped, truncated
}

TEST(CellColors, Ramp) {
  EXPECT_EQ(ramp(0), (Rgb{40, 200, 40}));      // green
  EXPECT_EQ(ramp(0.25), (Rgb{140, 200, 40}));  // yellow-green
  EXPECT_EQ(ramp(0.5), (Rgb{240, 200, 40}));   // yellow
  EXPECT_EQ(ramp(0.75), (Rgb{240, 120, 40}));  // orange
  EXPECT_EQ(ramp(1), (Rgb{240, 40, 40}));      // red
  EXPECT_EQ(ramp(-3), ramp(0));
  EXPECT_EQ(ramp(7), ramp(1));
  EXPECT_EQ(ramp(std::nan("")), kInvalidCell);
}

// Three cells in a row: 0 acceptable in the largest region, 1 valid but
// unacceptable and in no region, 2 without a plane.
SiteAnalysis three_cells(double slope_limit_deg) {
  SiteAnalysis a;
  a.grid.rows = 1;
  a.grid.cols = 3;
  a.grid.cells.resize(3);
  CellPlane& c0 = a.grid.cells[0];
  c0.valid = true;
  c0.slope_deg = 5;
  c0.neighbor_angle_deg = 10;
  c0.kurtosis = -3;
  CellPlane& c1 = a.grid.cells[1];
  c1.valid = true;
  c1.slope_deg = 30;
  c1.neighbor_angle_deg = 15;
  c1.kurtosis = std::numeric_limits<double>::quiet_NaN();
  a.traversability.slope_limit_deg = slope_limit_deg;
  a.traversability.acceptable = {true, false, false};
  a.traversability.region_of_cell = {0, -1, -1};
  a.traversability.largest_region = 0;
  return a;
}

TEST(CellColors, SlopeAndNeighbourAngleHaveTheLimitMidRamp) {
  const SiteAnalysis a = three_cells(10);
  EXPECT_EQ(cell_color(a, 0, CellColoring::Slope), ramp(0.25));          // 5 / (2 * 10)
  EXPECT_EQ(cell_color(a, 0, CellColoring::NeighborAngle), ramp(0.5));   // 10 / 20: yellow
  EXPECT_EQ(cell_color(a, 1, CellColoring::Slope), (Rgb{240, 40, 40}));  // 30 / 20: red
  EXPECT_EQ(cell_color(a, 1, CellColoring::NeighborAngle), ramp(0.75));
  const SiteAnalysis tighter = three_cells(5);
  EXPECT_EQ(cell_color(tighter, 0, CellColoring::Slope), ramp(0.5));
  // No limit computed: 10 degrees.
  const SiteAnalysis none = three_cells(0);
  EXPECT_EQ(cell_color(none, 0, CellColoring::Slope), ramp(0.25));
}

TEST(CellColors, KurtosisMagnitudeOverSix) {
  const SiteAnalysis a = three_cells(10);
  EXPECT_EQ(cell_color(a, 0, CellColoring::Kurtosis), (Rgb{240, 200, 40}));  // |-3| / 6
  EXPECT_EQ(cell_color(a, 1, CellColoring::Kurtosis), kInvalidCell);         // NaN
}

TEST(CellColors, AcceptabilityAndTraversabilityUseTheOverlayColours) {
  SiteAnalysis a = three_cells(10);
  EXPECT_EQ(cell_color(a, 0, CellColoring::Acceptability), (Rgb{60, 200, 60}));
  EXPECT_EQ(cell_color(a, 1, CellColoring::Acceptability), (Rgb{220, 50, 50}));
  EXPECT_EQ(cell_color(a, 0, CellColoring::Traversability), (Rgb{0, 200, 200}));
  EXPECT_EQ(cell_color(a, 1, CellColoring::Traversability), (Rgb{220, 50, 50}));
  // Acceptable but in a smaller region: green, not teal.
  a.traversability.region_of_cell[0] = 1;
  EXPECT_EQ(cell_color(a, 0, CellColoring::Traversability), (Rgb{60, 200, 60}));
}

TEST(CellColors, InvalidAndOutOfRangeCellsAreGrey) {
  const SiteAnalysis a = three_cells(10);
  for (CellColoring c :
       {CellColoring::Slope, CellColoring::NeighborAngle, CellColoring::Acceptability,
        CellColoring::Kurtosis, CellColoring::Traversability}) {
    EXPECT_EQ(cell_color(a, 2, c), kInvalidCell) << cell_coloring_name(c);
    EXPECT_EQ(cell_color(a, -1, c), kInvalidCell) << cell_coloring_name(c);
    EXPECT_EQ(cell_color(a, 3, c), kInvalidCell) << cell_coloring_name(c);
  }
  EXPECT_EQ(kInvalidCell, (Rgb{90, 90, 90}));
}

TEST(CellColors, ShortTraversabilityVectorsDoNotCrash) {
  SiteAnalysis a = three_cells(10);
  a.traversability.acceptable.clear();
  a.traversability.region_of_cell.clear();
  EXPECT_EQ(cell_color(a, 0, CellColoring::Acceptability), (Rgb{220, 50, 50}));
  EXPECT_EQ(cell_color(a, 0, CellColoring::Traversability), (Rgb{220, 50, 50}));
}

}  // namespace
}  // namespace nadir::ui
