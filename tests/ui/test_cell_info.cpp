// Scene-view tooltip model: image pixel -> cell, safe-move text, and the lines shown for a cell.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "ui/cell_info.h"

namespace nadir::ui {
namespace {

// A 2 x 3 grid over a 60 x 40 pixel image: cells of 20 x 20 pixels.
PlaneGrid two_by_three() {
  PlaneGrid g;
  g.rows = 2;
  g.cols = 3;
  g.width_px = 60;
  g.height_px = 40;
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      CellPlane cell;
      cell.row = r;
      cell.col = c;
      cell.row0 = r * 20;
      cell.row1 = r * 20 + 20;
      cell.col0 = c * 20;
      cell.col1 = c * 20 + 20;
      g.cells.push_back(cell);
    }
  return g;
}

TEST(CellInfo, CellAtPixel) {
  const PlaneGrid g = two_by_three();
  EXPECT_EQ(cell_at_pixel(g, 0, 0), 0);
  EXPECT_EQ(cell_at_pixel(g, 10, 10), 0);
  EXPECT_EQ(cell_at_pixel(g, 10, 30), 1);
  EXPECT_EQ(cell_at_pixel(g, 10, 50), 2);
  EXPECT_EQ(cell_at_pixel(g, 30, 5), 3);
  EXPECT_EQ(cell_at_pixel(g, 30, 45), 5);
  EXPECT_EQ(cell_at_pixel(g, 39.4, 59.4), 5);
  EXPECT_EQ(cell_at_pixel(g, 21, 21), 4);
}

TEST(CellInfo, CellAtPixelOutside) {
  const PlaneGrid g = two_by_three();
  EXPECT_EQ(cell_at_pixel(g, -0.1, 10), -1);
  EXPECT_EQ(cell_at_pixel(g, 10, -0.1), -1);
  EXPECT_EQ(cell_at_pixel(g, 40, 10), -1);
  EXPECT_EQ(cell_at_pixel(g, 10, 60), -1);
  EXPECT_EQ(cell_at_pixel(PlaneGrid{}, 1, 1), -1);
}

TEST(CellInfo, SafeMovesText) {
  EXPECT_EQ(safe_moves_text({}), "none");
  SafeMoves m;
  m.right = m.down = true;
  EXPECT_EQ(safe_moves_text(m), "right, down");
  m.up = m.left = true;
  EXPECT_EQ(safe_moves_text(m), "up, right, down, left");
  SafeMoves left;
  left.left = true;
  EXPECT_EQ(safe_moves_text(left), "left");
}

// One row of four cells: a valid one in the largest region, a valid
// unacceptable one, an invalid one, and one in a smaller region.
SiteAnalysis four_cells() {
  SiteAnalysis a;
  PlaneGrid& g = a.grid;
  g.rows = 1;
  g.cols = 4;
  g.width_px = 80;
  g.height_px = 20;
  g.cells.resize(4);
  for (int c = 0; c < 4; ++c) {
    g.cells[std::size_t(c)].col = c;
    g.cells[std::size_t(c)].valid = c != 2;
  }
  CellPlane& c0 = g.cells[0];
  c0.slope_deg = 3.14;
  c0.neighbor_angle_deg = 1.52;
  c0.points = 120;
  c0.area_m2 = 0.1234;
  c0.kurtosis = 0.5;
  CellPlane& c1 = g.cells[1];
  c1.slope_deg = 17.96;
  c1.neighbor_angle_deg = 9.04;
  c1.points = 87;
  c1.area_m2 = 0.5;
  c1.kurtosis = std::nan("");
  g.cells[2].points = 3;
  g.cells[3].points = 200;
  g.cells[3].area_m2 = 0.25;
  g.cells[3].kurtosis = -1.239;
  Traversability& t = a.traversability;
  t.slope_limit_deg = 8;
  t.acceptable = {true, false, false, true};
  t.region_of_cell = {0, -1, -1, 1};
  t.largest_region = 0;
  SafeMoves right;
  right.right = true;
  t.safe = {right, {}, {}, {}};
  return a;
}

TEST(CellInfo, LinesOfACellInTheLargestRegion) {
  EXPECT_EQ(cell_info_lines(four_cells(), 0, 0),
            (std::vector<std::string>{"Cell row 0, col 0", "slope 3.1 deg, neighbour angle 1.5 deg",
                                      "limit 8.0 deg", "120 points, area 0.123 m^2",
                                      "acceptable, largest traversable region", "safe moves: right",
                                      "kurtosis 0.50"}));
}

TEST(CellInfo, LinesOfAnUnacceptableCellWithoutKurtosis) {
  EXPECT_EQ(cell_info_lines(four_cells(), 0, 1),
            (std::vector<std::string>{
                "Cell row 0, col 1", "slope 18.0 deg, neighbour angle 9.0 deg", "limit 8.0 deg",
                "87 points, area 0.500 m^2", "not acceptable", "safe moves: none"}));
}

TEST(CellInfo, LinesOfAnInvalidCell) {
  EXPECT_EQ(cell_info_lines(four_cells(), 0, 2),
            (std::vector<std::string>{"Cell row 0, col 2", "no plane (3 points)"}));
}

TEST(CellInfo, LinesOfACellInASmallerRegion) {
  const auto lines = cell_info_lines(four_cells(), 0, 3);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[3], "200 points, area 0.250 m^2");
  EXPECT_EQ(lines[4], "acceptable, a smaller region");
  EXPECT_EQ(lines[6], "kurtosis -1.24");
}

TEST(CellInfo, NoLinesOutsideTheGrid) {
  const SiteAnalysis a = four_cells();
  EXPECT_TRUE(cell_info_lines(a, -1, 0).empty());
  EXPECT_TRUE(cell_info_lines(a, 0, -1).empty());
  EXPECT_TRUE(cell_info_lines(a, 1, 0).empty());
  EXPECT_TRUE(cell_info_lines(a, 0, 4).empty());
}

}  // namespace
}  // namespace nadir::ui
