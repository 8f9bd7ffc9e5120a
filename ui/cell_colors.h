// How the 3D view and the terrain map colour cells (the thesis' F1-F5:
// slope, neighbour angle, acceptability, kurtosis, traversability), in the
// overlay's colours where they mean the same thing.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "engine/analysis/site_analysis.h"

namespace nadir::ui {

enum class CellColoring { Slope, NeighborAngle, Acceptability, Kurtosis, Traversability };
const char* cell_coloring_name(CellColoring coloring);

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

// An overlay colour (OpenCV BGR scalar) as RGB.
Rgb rgb_from_bgr(const cv::Scalar& bgr);
// Green (0) through yellow to red (1 and above).
Rgb ramp(double fraction);

inline const Rgb kInvalidCell{90, 90, 90};
inline const Rgb kRobotCell{40, 110, 255};  // blue, as in the thesis

// Slope and neighbour angle are scaled so the acceptability limit sits in
// the middle of the ramp; kurtosis 0..6; invalid cells grey.
Rgb cell_color(const SiteAnalysis& analysis, int cell_index, CellColoring coloring);

}  // namespace nadir::ui
