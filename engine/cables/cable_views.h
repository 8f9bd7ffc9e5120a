// Cross-view cable check: cables of the first capture are expected again,
// rotated by the measured yaw change, in the second; the rest are hidden.
#pragma once

#include <vector>

#include "engine/cables/cable_detector.h"

namespace nadir {

struct CableMatchParams {
  // Orientation change from view 1 to view 2 (pass the measured rotation).
  double expected_rotation_deg = 45;
  double tolerance_deg = 20;  // a match differs from the expectation by at most this
};

struct CableMatch {
  int first_index, second_index;
  double orientation_error_deg;  // |second - (first + rotation)| mod 180, in [0, 90]
};

struct HiddenCable {
  int view;  // 1 = seen in view 1 only, 2 = seen in view 2 only
  int cable_index;
  double orientation_deg;
  double expected_orientation_deg;  // where it should have been in the other view
};

struct CableViewComparison {
  std::vector<CableMatch> matches;
  std::vector<HiddenCable> hidden;
};

// One-to-one matching: the most matches, then the smallest summed error
// (exact up to 6 cables a view, the detector reports at most 4 by default;
// greedy smallest error first beyond). Matches listed smallest error first.
// Orientations are taken modulo 180 deg.
CableViewComparison compare_cable_views(const std::vector<Cable>& first,
                                        const std::vector<Cable>& second,
                                        const CableMatchParams& params);

}  // namespace nadir
