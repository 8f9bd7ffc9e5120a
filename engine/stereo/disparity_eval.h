// Disparity quality against ground truth, the Middlebury way (bad-pixel
// rates, mean absolute error, density), and the reference matcher it is
// compared with: OpenCV's StereoSGBM at the defaults of its stereo_match sample.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "engine/common/expected.h"
#include "engine/stereo/stereo_pipeline.h"

namespace nadir {

// All rates are fractions of the pixels WITH ground truth: bad1/bad2 count
// matched pixels whose error exceeds 1 / 2 px (unmatched pixels are not bad,
// they are the 1 - density), so bad2 + (1 - density) is the share without a
// good match. mae_px averages |error| over the matched pixels.
struct DisparityScores {
  double bad1 = 0, bad2 = 0, mae_px = 0, density = 0;
  long gt_pixels = 0, matched_pixels = 0;
};

// disparity_px: CV_32F, pixels; no match = NaN or a value < 0.
// gt: 8- or 16-bit ground truth, disparity = value / gt_scale, 0 = unknown
// (Middlebury's PNG convention). Sizes must agree.
Expected<DisparityScores> score_disparity(const cv::Mat& disparity_px, const cv::Mat& gt,
                                          double gt_scale);

// A ground-truth image fit for score_disparity: 8/16-bit, one channel, the
// pair's size, some known pixels. `where` names it in the message.
Status check_ground_truth(const cv::Mat& gt, cv::Size pair_size, const std::string& where);

// The smallest multiple of 16 above the largest ground-truth disparity:
// the search width both matchers get.
int disparities_for_ground_truth(const cv::Mat& gt, double gt_scale);

// OpenCV's samples/cpp/stereo_match.cpp defaults for SGBM on an 8-bit image
// with `channels` channels: block 3, P1 = 8*cn*9, P2 = 32*cn*9, minimum
// disparity 0, uniqueness 10, speckle window 100 with range 32, disp12MaxDiff
// 1, preFilterCap 63, MODE_SGBM. Returns CV_32F pixels, NaN where no match.
cv::Mat opencv_sample_sgbm_disparity(const cv::Mat& left, const cv::Mat& right,
                                     int num_disparities);

// Nadir's matcher on an already rectified pair (no calibration needed: an
// ideal rig is assumed, so rectification is the identity). CV_32F pixels,
// NaN where no match.
Expected<cv::Mat> nadir_rectified_disparity(const cv::Mat& left, const cv::Mat& right,
                                            const StereoParams& params);

// CV_16S OpenCV disparity (1/16 px) -> CV_32F pixels, NaN below min_disparity.
cv::Mat disparity_16_to_px(const cv::Mat& disparity_16, int min_disparity_px);

}  // namespace nadir
