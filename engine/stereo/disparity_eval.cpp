// Middlebury-style disparity scores, OpenCV's sample SGBM as the reference,
// and Nadir's pipeline run on an already rectified pair.
#include "engine/stereo/disparity_eval.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace nadir {
namespace {

constexpr float kNoMatch = std::numeric_limits<float>::quiet_NaN();

double gt_value(const cv::Mat& gt, int r, int c) {
  return gt.depth() == CV_16U ? double(gt.at<std::uint16_t>(r, c))
                              : double(gt.at<std::uint8_t>(r, c));
}

}  // namespace

Status check_ground_truth(const cv::Mat& gt, cv::Size pair_size, const std::string& where) {
  if (gt.empty()) return Error{where + ": empty ground truth"};
  if (gt.channels() != 1 || (gt.depth() != CV_8U && gt.depth() != CV_16U))
    return Error{where + ": ground truth must be an 8- or 16-bit single-channel image"};
  if (gt.size() != pair_size)
    return Error{where + ": ground truth is " + std::to_string(gt.cols) + "x" +
                 std::to_string(gt.rows) + ", the images are " + std::to_string(pair_size.width) +
                 "x" + std::to_string(pair_size.height)};
  if (cv::countNonZero(gt) == 0) return Error{where + ": no pixel has a ground-truth disparity"};
  return Ok{};
}

Expected<DisparityScores> score_disparity(const cv::Mat& disparity_px, const cv::Mat& gt,
                                          double gt_scale) {
  if (Status s = check_ground_truth(gt, disparity_px.size(), "ground truth"); !s) return s.error();
  if (disparity_px.type() != CV_32FC1) return Error{"score_disparity: expects a CV_32F disparity"};
  if (!(gt_scale > 0)) return Error{"score_disparity: the ground-truth scale must be positive"};
  DisparityScores s;
  long bad1 = 0, bad2 = 0;
  double abs_sum = 0;
  for (int r = 0; r < gt.rows; ++r) {
    const float* d = disparity_px.ptr<float>(r);
    for (int c = 0; c < gt.cols; ++c) {
      const double truth = gt_value(gt, r, c);
      if (truth <= 0) continue;
      ++s.gt_pixels;
      if (!(d[c] >= 0)) continue;  // NaN or negative: no match
      ++s.matched_pixels;
      const double err = std::abs(double(d[c]) - truth / gt_scale);
      abs_sum += err;
      bad1 += err > 1.0;
      bad2 += err > 2.0;
    }
  }
  const double n = double(std::max(1L, s.gt_pixels));
  s.bad1 = double(bad1) / n;
  s.bad2 = double(bad2) / n;
  s.density = double(s.matched_pixels) / n;
  s.mae_px = s.matched_pixels > 0 ? abs_sum / double(s.matched_pixels) : 0.0;
  return s;
}

int disparities_for_ground_truth(const cv::Mat& gt, double gt_scale) {
  double max_value = 0;
  cv::minMaxLoc(gt, nullptr, &max_value);
  const int max_d = int(std::ceil(max_value / gt_scale));
  return std::max(16, (max_d + 1 + 15) / 16 * 16);
}

cv::Mat disparity_16_to_px(const cv::Mat& disparity_16, int min_disparity_px) {
  cv::Mat out(disparity_16.size(), CV_32F);
  const int min16 = min_disparity_px * 16;
  for (int r = 0; r < out.rows; ++r) {
    const std::int16_t* in = disparity_16.ptr<std::int16_t>(r);
    float* o = out.ptr<float>(r);
    for (int c = 0; c < out.cols; ++c) o[c] = in[c] >= min16 ? float(in[c]) / 16.f : kNoMatch;
  }
  return out;
}

cv::Mat opencv_sample_sgbm_disparity(const cv::Mat& left, const cv::Mat& right,
                                     int num_disparities) {
  const int block = 3, cn = left.channels();
  cv::Ptr<cv::StereoSGBM> sgbm = cv::StereoSGBM::create(0, num_disparities, block);
  sgbm->setPreFilterCap(63);
  sgbm->setP1(8 * cn * block * block);
  sgbm->setP2(32 * cn * block * block);
  sgbm->setUniquenessRatio(10);
  sgbm->setSpeckleWindowSize(100);
  sgbm->setSpeckleRange(32);
  sgbm->setDisp12MaxDiff(1);
  sgbm->setMode(cv::StereoSGBM::MODE_SGBM);
  cv::Mat d16;
  sgbm->compute(left, right, d16);
  return disparity_16_to_px(d16, 0);
}

Expected<cv::Mat> nadir_rectified_disparity(const cv::Mat& left, const cv::Mat& right,
                                            const StereoParams& params) {
  if (left.size() != right.size()) return Error{"the left and right images differ in size"};
  // Any focal length and baseline: only the disparity is used.
  const StereoCalibration rig = make_rectified_stereo_rig(
      left.size(), 1000.0, 0.1, 0.5 * (left.cols - 1), 0.5 * (left.rows - 1));
  const StereoPipeline pipeline(rig, params);
  if (!pipeline.status()) return pipeline.status().error();
  cv::Mat left_rect, left_grey, right_grey, d16;
  if (Status s = pipeline.rectify(left, right, left_rect, left_grey, right_grey); !s)
    return s.error();
  if (Status s = pipeline.disparity(left_grey, right_grey, d16); !s) return s.error();
  return disparity_16_to_px(d16, params.min_disparity_px);
}

}  // namespace nadir
