// DisparityMatcher: OpenCV's SGBM or BM over the whole disparity range, with
// the recovery of the left band those matchers leave empty.
//
// OpenCV's matchers give no disparity in the columns x < min + num: there a
// candidate x - d could fall left of the right image. But a pixel at column x
// only needs the candidates d <= x. With band recovery on, both images are
// extended num columns to the left (edge pixels repeated) before matching, so
// OpenCV's rule leaves only the columns x < min empty, and every point in the
// band that both cameras see gets its chance to match; candidates that land
// in the flat padding lose to the true match. Band pixels that the left
// camera alone sees (their partner lies left of the right image) still get
// the best match on offer, a wrong one: an occlusion check over the whole
// map drops them (drop_occluded_matches). Measured: the padding costs the
// matcher about a third more time for the 37 % more columns it matches
// (160 disparities at 640 px; README, "Stereo matcher").
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/stereo/stereo_pipeline.h"

namespace nadir {

class DisparityMatcher {
 public:
  // `params` must be valid (validate_stereo_params).
  explicit DisparityMatcher(const StereoParams& params);

  // 8-bit grey rectified pair -> CV_16S disparity in 1/16 px, OpenCV's
  // "no match" value (min - 1) * 16 where nothing matched. Not thread-safe
  // (the OpenCV matcher and the padded images are kept between calls).
  void compute(const cv::Mat& left_grey, const cv::Mat& right_grey, cv::Mat& disparity_16);

  // The first column that can get a disparity: min + num without band
  // recovery, min with it.
  int first_matched_col() const;

 private:
  void drop_occluded_matches(cv::Mat& disparity_16);

  StereoParams params_;
  cv::Ptr<cv::StereoMatcher> matcher_;
  cv::Mat padded_left_, padded_right_, padded_disparity_;
  std::vector<int> nearest_;  // per right-image column: the largest disparity claiming it
};

// The matching window a matcher uses: params.block_size, or the algorithm's
// default when it is 0.
int stereo_block_size(const StereoParams& params);

// The matcher for one disparity range with the other settings of `params`.
cv::Ptr<cv::StereoMatcher> make_stereo_matcher(const StereoParams& params, int min_disparity_px,
                                               int num_disparities);

}  // namespace nadir
