// The thesis' analysis (its Cloud::ComposeGrid, ProximityEvaluation,
// RangeCount and LineDetect, Appendix A) rewritten with the same loop
// structure, float arithmetic and data layout, as the baseline the
// benchmarks measure Nadir against in the same process. Never used by Nadir.
#pragma once

#include <vector>

#include "engine/cloud/point_cloud.h"

namespace nadir::bench {

// The thesis' Point (float colours, int pixel indices, Hough scratch fields).
struct ThesisPoint {
  float x = 0, y = 0, z = 0, r = 0, g = 0, b = 0;
  int i = 0, j = 0, d = 0;
  long ref = -1;
  float h = 0, grade = 0;
  bool on_edge = false;
};

// What the thesis' code had loaded into Cloud::Points.
std::vector<ThesisPoint> thesis_points(const PointCloud& cloud);

struct ThesisAnalysis {
  int valid_planes = 0;
  int largest_subgraph = 0;
  int edge_pixels = 0;
  int most_t = -1, most_r = -1;  // the best line's accumulator cell
  int accepted_lines = 0;        // cells passing the vote rules (each highlighted)
};

// ComposeGrid(30, 30) (each cell scans every point), ProximityEvaluation and
// RangeCount (a merge relabels the whole grid).
ThesisAnalysis thesis_planes_and_regions(const std::vector<ThesisPoint>& points, int width,
                                         int height);
// LineDetect: image bounds, running mean, the TDPoints image, Sobel, a
// 90 x 300 Hough with the trigonometry per vote, and the highlight loop over
// every pixel for every accepted line.
ThesisAnalysis thesis_line_detect(std::vector<ThesisPoint>& points);
// Both, as the thesis analysed a capture.
ThesisAnalysis thesis_whole_analysis(std::vector<ThesisPoint>& points, int width, int height);

}  // namespace nadir::bench
