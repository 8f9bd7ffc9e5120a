// StereoPipeline: a left/right image pair -> the organised point cloud of the
// engine (rectify, match with OpenCV SGBM or BM, filter, reproject).
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"
#include "engine/stereo/stereo_calibration.h"

namespace nadir {

enum class StereoAlgorithm {
  SGBM,  // semi-global matching: denser, fewer blunders, ~3-4x slower than BM
  BM,    // SAD block matching, as the thesis' Point Grey software did: fast, sparser
};

// How many directions SGBM aggregates its matching cost along (OpenCV's modes).
enum class SgbmMode {
  FivePaths,   // MODE_SGBM: 5 directions in one pass
  ThreeWay,    // MODE_SGBM_3WAY: 3 directions, a faster implementation, runs on all threads
  EightPaths,  // MODE_HH: all 8 directions, two passes, much more memory
  FourPaths,   // MODE_HH4: 4 directions
};

// Matcher and filter settings. Disparities are in pixels of the rectified
// images; depth Z = f_px * baseline_m / disparity_px. The defaults are the
// mission's, chosen by measurement against the simulator's truth and the
// Middlebury Aloe pair together (README, "Stereo matcher"; nadir-cli
// experiment-stereo): SGBM in MODE_SGBM_3WAY with the left band recovered,
// a 3 px window and a 15 % uniqueness margin.
struct StereoParams {
  StereoAlgorithm algorithm = StereoAlgorithm::SGBM;
  // Smallest disparity searched (px). Raise it when nothing is farther than a
  // known depth (the ground below a hover) to spend the range on near things.
  int min_disparity_px = 0;
  // Width of the disparity search (px), a positive multiple of 16. Depths
  // nearer than f*B/(min + num - 1) cannot be matched; cost grows linearly
  // with it, and without recover_left_band the leftmost min + num columns get
  // no match (OpenCV leaves them invalid). See stereo_params_for_depth_range().
  int num_disparities = 64;
  // Matching window side (px, odd, 1..255). 0 = the algorithm's default: 3 for
  // SGBM (its smoothness term does the rest; 3 measured better than 5 or 7 on
  // both the simulator's ground and Aloe: fewer blunders, lower error, the
  // same cables), 15 for BM (SAD needs a large window to be reliable).
  // Larger: smoother and denser but rounds off small things such as a 10 px
  // cable; smaller: noisier.
  int block_size = 0;
  // A match is kept only if its cost beats the second best (outside +-1 px)
  // by this margin (percent, 0 disables). Higher: fewer but surer points; this is what
  // turns ambiguous matches (repetitive texture, a cable along the rows) into
  // holes instead of guesses.
  int uniqueness_ratio = 15;
  // SGBM only: aggregation directions, and the smoothness penalties per
  // pixel of the matching window (P1 = p1_per_pixel * block^2 for a 1 px
  // disparity change between neighbours, P2 for larger jumps). Larger P2:
  // flatter surfaces, fewer blunders on repetitive texture, rounder edges.
  // 3WAY: the same quality as FivePaths at about 60 % of its CPU time.
  SgbmMode sgbm_mode = SgbmMode::ThreeWay;
  int p1_per_pixel = 8;
  int p2_per_pixel = 32;
  // The matchers leave the leftmost min + num columns without a match (their
  // partner could lie left of the right image). With this on, the images are
  // padded on the left so those columns are matched too, and the band pixels
  // only the left camera sees are dropped by an occlusion check (see
  // disparity_matcher.h): about a third more matcher time.
  bool recover_left_band = true;
  // BM only: windows whose summed prefiltered texture is below this are
  // left unmatched. Higher: fewer points on bland surfaces.
  int texture_threshold = 10;
  // Connected regions of similar disparity smaller than this (pixels) are
  // removed as speckles; 0 disables. Larger removes more small blunders but
  // also small real objects.
  int speckle_window_size = 100;
  // Disparity step (px) that separates two speckle regions (px, >= 1).
  int speckle_range = 2;
  // Left-right consistency: the match from the right image must land within
  // this many px of the left one (occlusions fail it); negative disables.
  int lr_max_diff_px = 1;
  // Points outside [min, max] depth are dropped (metres). The thesis kept
  // z < 5 m from its Point Grey camera.
  double min_depth_m = 0.0;
  double max_depth_m = 5.0;
  // cv::stereoRectify's free scaling: 0 keeps only valid pixels (no black
  // borders to mismatch), 1 keeps all source pixels. Irrelevant for an ideal rig.
  double rectify_alpha = 0.0;
};

// Milliseconds spent in each stage of one compute() call.
struct StereoTimings {
  double rectify_ms = 0;    // remap of both images and grey conversion
  double disparity_ms = 0;  // matcher and speckle filter
  double reproject_ms = 0;  // disparity -> points, depth filter, colour
  double total_ms = 0;
};

// Params whose disparity range covers depths [near_m, far_m] for this rig
// (num_disparities rounded up to a multiple of 16); other fields from `base`.
StereoParams stereo_params_for_depth_range(const StereoCalibration& calib, double near_m,
                                           double far_m, StereoParams base = {});

// Checks the params (ranges OpenCV would otherwise assert on).
Status validate_stereo_params(const StereoParams& params);

// Rectification maps are computed once, in the constructor. compute() is
// const and may be called from several threads (the matcher is used under a
// lock, so calls then run one at a time).
class StereoPipeline {
 public:
  StereoPipeline(const StereoCalibration& calib, const StereoParams& params);
  ~StereoPipeline();
  StereoPipeline(const StereoPipeline&) = delete;
  StereoPipeline& operator=(const StereoPipeline&) = delete;

  // Ok, or why the calibration/params cannot be used (compute() then fails
  // with the same error).
  const Status& status() const;

  // left/right: 8-bit BGR or grey images of calib.image_size (else an Error).
  // Output: organised cloud in the rectified left camera frame (x right,
  // y down, z forward, metres), one point per valid pixel with row, col,
  // disparity and colour; holes where there is no valid match (never filled).
  // cloud.image = the rectified left image as RGB.
  Expected<PointCloud> compute(const cv::Mat& left, const cv::Mat& right,
                               StereoTimings* timings = nullptr) const;

  // The stages of compute(), for benchmarks and diagnostics.
  // Rectified left colour (BGR, or grey if the input was grey) and both grey images.
  Status rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rect,
                 cv::Mat& left_grey_rect, cv::Mat& right_grey_rect) const;
  // CV_16S disparity of the left image in 1/16 px; values below
  // min_disparity_px * 16, and values <= 0, mark pixels without a match.
  Status disparity(const cv::Mat& left_grey_rect, const cv::Mat& right_grey_rect,
                   cv::Mat& disparity_16) const;
  // Disparity (CV_16S, 1/16 px) + rectified left image -> cloud.
  Expected<PointCloud> reproject(const cv::Mat& disparity_16, const cv::Mat& left_rect) const;

  // Reprojection matrix from cv::stereoRectify (4x4, CV_64F) and the
  // rectified left camera matrix (3x4).
  const cv::Mat& Q() const;
  const cv::Mat& P1() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace nadir
