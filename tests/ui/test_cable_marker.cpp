// line_through: the hidden-cable marker's line through a point at an angle, clipped to the image.
#include <gtest/gtest.h>

#include "ui/cable_marker.h"

namespace nadir::ui {
namespace {

void expect_segment(const ImageSegment& s, double col0, double row0, double col1, double row1) {
  EXPECT_NEAR(s.col0, col0, 1e-9);
  EXPECT_NEAR(s.row0, row0, 1e-9);
  EXPECT_NEAR(s.col1, col1, 1e-9);
  EXPECT_NEAR(s.row1, row1, 1e-9);
}

TEST(CableMarker, HorizontalAndVertical) {
  expect_segment(line_through(50, 40, 0, 100, 80), 0, 40, 100, 40);
  expect_segment(line_through(50, 40, 90, 100, 80), 50, 0, 50, 80);
  expect_segment(line_through(50, 40, 180, 100, 80), 100, 40, 0, 40);
}

TEST(CableMarker, DiagonalStopsAtTheNearerEdge) {
  // From (50, 40) at 45 deg the rows run out first (40 px either way).
  expect_segment(line_through(50, 40, 45, 100, 80), 10, 0, 90, 80);
  expect_segment(line_through(50, 40, -45, 100, 80), 10, 80, 90, 0);
  // Off-centre: the columns run out first on the left.
  expect_segment(line_through(20, 40, 45, 100, 80), 0, 20, 60, 80);
}

TEST(CableMarker, ThroughACorner) { expect_segment(line_through(0, 0, 45, 80, 80), 0, 0, 80, 80); }

}  // namespace
}  // namespace nadir::ui
