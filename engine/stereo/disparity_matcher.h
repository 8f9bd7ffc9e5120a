// DisparityMatcher: OpenCV's SGBM or BM over the whole disparity range, plus
// the recovery of the left band those matchers leave empty.
//
// OpenCV's matchers give no disparity in the columns x < min + num: there a
// candidate x - d could fall left of the right image. But a pixel at column x
// only needs the candidates d <= x. The band is therefore matched again in
// strips 16 px wide: the strip of columns [a, a + 16) searches [min, a + 16)
// on images cropped after its columns (plus a little context for the cost
// aggregation) and extended 16 px to the left, so that OpenCV's own rule
// leaves exactly that strip valid. Every point in the band that the right
// camera sees within the depth range gets its chance to match. The strips
// cost about sum(a + 16 - min) x 32 columns: at 160 disparities about a third
// of the main pass's cost cells, less in time (narrow, cache-friendly).
// Band pixels seen by the left camera only cannot match right; they are
// dropped by an occlusion check over the merged map (drop_occluded_matches).
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "engine/stereo/stereo_pipeline.h"

namespace nadir {

class DisparityMatcher {
 public:
  // `params` must be valid (validate_stereo_params) and `size` the images'.
  DisparityMatcher(const StereoParams& params, cv::Size size);

  // 8-bit grey rectified pair -> CV_16S disparity in 1/16 px, OpenCV's
  // "no match" value (min - 1) * 16 where nothing matched. Not thread-safe
  // (the OpenCV matchers keep scratch buffers).
  void compute(const cv::Mat& left_grey, const cv::Mat& right_grey, cv::Mat& disparity_16);

  // The first column the main pass matches (min + num), and the first the
  // band strips match (== it when the band is not recovered).
  int main_first_col() const { return main_first_col_; }
  int band_first_col() const;

 private:
  struct Strip {
    int first_col = 0, end_col = 0;  // the columns this strip fills
    int crop_width = 0;              // columns of the images it matches
    cv::Ptr<cv::StereoMatcher> matcher;
  };
  void drop_occluded_matches(cv::Mat& disparity_16);
  StereoParams params_;
  cv::Size size_;
  int main_first_col_ = 0;
  cv::Ptr<cv::StereoMatcher> main_;
  std::vector<Strip> strips_;
  cv::Mat padded_left_, padded_right_, strip_disparity_;
  std::vector<int> nearest_;  // per right-image column: the largest disparity claiming it
};

// The matcher for one disparity range with the other settings of `params`.
cv::Ptr<cv::StereoMatcher> make_stereo_matcher(const StereoParams& params, int min_disparity_px,
                                               int num_disparities);

}  // namespace nadir
