// The thesis' utility-cable experiment (Tables 3.1 and 3.2, Appendix B)
// reproduced in the simulator: one or two cables at the thesis' distances and
// orientations, captured by the real stereo pipeline before and after a 45 deg
// yaw, analysed, and matched across the two views.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nadir {

struct ExperimentCable {
  double orientation_deg;  // in the first view's image (0 = parallel to the baseline)
  double distance_m;       // from the camera, along the optical axis
  bool on_ground = false;  // lying on the ground instead (distance ignored)
};

struct CableCase {
  std::string id;  // the thesis' image id ("30_H1", "Cross_45_1")
  std::vector<ExperimentCable> cables;
};

// Table 3.1 (16 single cables) then Table 3.2 (4 crossings).
const std::vector<CableCase>& thesis_cable_cases();

struct CableExperimentOptions {
  // Camera height above the ground. The thesis does not give it; its 0.74 m
  // and 1.09 m cables were found, which with the Sobel threshold of 60 on
  // h = 30 (mean z - z) needs the ground at least ~0.5 m beyond them.
  double ground_distance_m = 1.9;
  double yaw_change_deg = 45;
  double match_tolerance_deg = 10;  // a detection this close to a true cable finds it
  std::uint32_t seed = 1;
};

struct CableOutcome {
  ExperimentCable truth;
  double expected_view2_deg = 0;
  bool found_view1 = false, found_view2 = false;
  // The mission's cross-view comparison flagged it (seen in one view only).
  bool hidden_warning = false;
};

struct CableCaseResult {
  CableCase spec;
  std::vector<CableOutcome> cables;
  int false_cables_view1 = 0, false_cables_view2 = 0;  // detections matching no true cable
  double stereo_density_view1 = 0;
  // Missed by the two-view plan: an elevated cable found in neither view.
  bool any_missed() const;
};

// Runs one case; builds its own small world (the same terrain for every case
// of a seed). Never throws; a failed capture leaves the cables unfound.
CableCaseResult run_cable_case(const CableCase& c, const CableExperimentOptions& options);

}  // namespace nadir
