// The cable detector's response curve (issue 11): detection rate of one
// elevated cable by its image angle from the stereo baseline and its height
// above the ground, with the real stereo matcher on rendered pairs of the
// default rig, and the false cables on ground-only scenes. Each run also says
// why a cable was missed (stereo recall on the cable, edge votes, shape check).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/cables/cable_params.h"

namespace nadir {

struct CableAngleOptions {
  std::vector<double> angles_deg;  // image angle from the baseline, [0, 90]
  std::vector<double> heights_m;   // cable axis above the ground at midspan
  std::vector<std::uint32_t> seeds;
  // The default mission's hover (assets/scenes/mission_default.json) and its
  // matcher depth range (mission_stereo_params: 0.8 m to altitude + 0.7 m).
  double altitude_m = 2.5;
  // The cable passes within this of the view centre (drawn from the seed).
  double position_radius_m = 0.5;
  double match_tolerance_deg = 10;  // a detection this close finds the cable
  // Render the simulator's depth truth too, for the stereo recall on the
  // cable (every 2nd pixel; about a third more time).
  bool stereo_truth = true;
  CableParams params;
};

// Why the detector did what it did with the true cable's line.
enum class CableMissReason {
  Found,
  NoVotes,      // no Hough peak near its orientation above min_votes
  NotRidge,     // its peak failed the paired-edge (ridge) check
  BelowRatio,   // its peak fell below the vote ratios against a stronger line
  NotExamined,  // a peak, but beyond the candidates examined
};
const char* miss_reason_name(CableMissReason r);

struct CableAngleRun {
  double angle_deg = 0;        // from the baseline, as asked
  double orientation_deg = 0;  // in the image: angle_deg on even seeds, 180 - angle on odd
  double height_m = 0;
  std::uint32_t seed = 0;
  bool found = false;
  int false_cables = 0;  // detections matching no true cable
  int detected = 0;
  // Share of the cable's pixels both cameras see that got a point within
  // 5 cm of the cable (NaN without stereo_truth).
  double stereo_cable_recall = 0;
  int edge_pixels = 0;
  int best_votes_near = 0;   // strongest examined peak within 5 deg of the cable
  double pair_fraction = 0;  // of that peak
  CableMissReason reason = CableMissReason::NoVotes;
};

struct CableAngleResult {
  std::vector<CableAngleRun> runs;  // angle-major, then height, then seed
};

// progress(k, n) after each run. Never throws; a failed capture counts as
// not found.
CableAngleResult run_cable_angle_experiment(const CableAngleOptions& options,
                                            const std::function<void(int, int)>& progress = {});

// False cables on ground-only scenes: each scene (name under assets/scenes)
// at each seed, captured at yaw 0 and 45 deg (the mission's two views).
struct GroundOnlyRun {
  std::string scene;
  std::uint32_t seed = 0;
  double yaw_deg = 0;
  bool ok = false;  // the scene loaded and the capture matched
  int cables = 0;   // every reported cable is false here
  int best_candidate_votes = 0;
};
std::vector<GroundOnlyRun> run_ground_only_scenes(
    const std::vector<std::string>& scenes, const std::vector<std::uint32_t>& seeds,
    const CableParams& params, const std::function<void(int, int)>& progress = {});

}  // namespace nadir
