// The stereo matcher against the simulator's truth: per-pixel true depth
// (cast_ray from the left camera), what each pixel shows, and whether the
// right camera sees it; scores of a cloud against it, the left band apart.
#pragma once

#include <opencv2/core.hpp>

#include "engine/cloud/point_cloud.h"
#include "engine/sim/renderer.h"
#include "engine/sim/world.h"

namespace nadir {

enum class TruthKind : std::uint8_t { kNone = 0, kGround = 1, kCable = 2, kRobot = 3 };

// Sampled every `step_px` pixels (row and column) of the left image.
struct StereoTruth {
  int step_px = 1;
  cv::Mat depth_m;        // CV_32F, depth along the left optical axis; NaN: no hit
  cv::Mat kind;           // CV_8U TruthKind
  cv::Mat right_visible;  // CV_8U 1 when the right camera sees the same point
};

StereoTruth render_stereo_truth(const sim::World& world, const sim::StereoFrame& frame,
                                int step_px = 2);

// Pooled counts (add them over captures), and the rates they give.
struct StereoTruthScores {
  // Ground (terrain, pallets, blocks): all sampled pixels, those both
  // cameras see, those with a point; the same for the left band alone.
  long ground = 0, ground_matchable = 0, ground_matched = 0, ground_matchable_matched = 0;
  long band_ground = 0, band_ground_matchable = 0, band_ground_matched = 0;
  long band_ground_matchable_matched = 0, band_ground_gross = 0;
  // Matched ground pixels: |disparity error| > 1 px; depth error > 5 cm (a
  // blunder: a phantom step or hole for the terrain analysis); sum of |dz|.
  long ground_bad1 = 0, ground_gross = 0;
  double ground_abs_dz_m = 0;
  // Cable pixels both cameras see, and those with a point within 5 cm of the
  // cable (a point at ground depth is no cable point); the band alone too.
  long cable_matchable = 0, cable_ok = 0, band_cable_matchable = 0, band_cable_ok = 0;

  StereoTruthScores& operator+=(const StereoTruthScores& o);
  double ground_density() const { return rate(ground_matched, ground); }
  double ground_matchable_density() const {
    return rate(ground_matchable_matched, ground_matchable);
  }
  double band_density() const { return rate(band_ground_matched, band_ground); }
  double band_matchable_density() const {
    return rate(band_ground_matchable_matched, band_ground_matchable);
  }
  double band_gross() const { return rate(band_ground_gross, band_ground_matched); }
  double bad1() const { return rate(ground_bad1, ground_matched); }
  double gross() const { return rate(ground_gross, ground_matched); }
  double mae_mm() const { return ground_matched ? 1e3 * ground_abs_dz_m / ground_matched : 0; }
  double cable_recall() const { return rate(cable_ok, cable_matchable); }
  double band_cable_recall() const { return rate(band_cable_ok, band_cable_matchable); }
  static double rate(long n, long d) { return d > 0 ? double(n) / double(d) : 0.0; }
};

// `band_end_col`: columns below it are the band the main matcher leaves
// empty (min + num disparities). f_px * baseline_m converts depth to disparity.
StereoTruthScores score_against_truth(const PointCloud& cloud, const StereoTruth& truth,
                                      double f_px, double baseline_m, int band_end_col);

}  // namespace nadir
