// Where the scene view draws the hidden-cable finding: in the view that did
// not see the cable, a line where and at the orientation it was expected.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir::ui {

struct ImageSegment {
  double col0 = 0, row0 = 0, col1 = 0, row1 = 0;  // pixels
};

// The line through (centre_col, centre_row) at orientation_deg (from +col
// toward +row, as Cable::orientation_deg), clipped to a width x height image.
ImageSegment line_through(double centre_col, double centre_row, double orientation_deg, int width,
                          int height);

struct HiddenCableMarker {
  ImageSegment segment;
  std::string label;  // "hidden cable expected here (seen in view 1 only)"
};

// The markers to draw on capture `view` (1 or 2) of `m`: one per cable seen
// only in the other view, at its expected orientation through where the
// other view's cable lies on the ground (through the image centre when that
// place is outside this view's analysed area, and then labelled so).
std::vector<HiddenCableMarker> hidden_cable_markers(const MissionModel& m, int view, int width,
                                                    int height);

}  // namespace nadir::ui
