// The matcher behind StereoPipeline::disparity(): one OpenCV matcher over
// the full range, on images padded on the left when the band is recovered
// (see the header for why that works), and the occlusion check.
#include "engine/stereo/disparity_matcher.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

namespace nadir {
namespace {

constexpr int kSgbmDefaultBlockPx = 3;
constexpr int kBmDefaultBlockPx = 15;
// A match is occluded when a left pixel with a disparity this much larger
// (1/16 px; 1 px, OpenCV's own left-right tolerance) claims the same right pixel.
constexpr int kOccludedBy16 = 16;

int opencv_mode(SgbmMode m) {
  switch (m) {
    case SgbmMode::ThreeWay:
      return cv::StereoSGBM::MODE_SGBM_3WAY;
    case SgbmMode::EightPaths:
      return cv::StereoSGBM::MODE_HH;
    case SgbmMode::FourPaths:
      return cv::StereoSGBM::MODE_HH4;
    case SgbmMode::FivePaths:
      break;
  }
  return cv::StereoSGBM::MODE_SGBM;
}

}  // namespace

int stereo_block_size(const StereoParams& p) {
  if (p.block_size > 0) return p.block_size;
  return p.algorithm == StereoAlgorithm::BM ? kBmDefaultBlockPx : kSgbmDefaultBlockPx;
}

cv::Ptr<cv::StereoMatcher> make_stereo_matcher(const StereoParams& p, int min_disparity_px,
                                               int num_disparities) {
  const int block = stereo_block_size(p);
  if (p.algorithm == StereoAlgorithm::BM) {
    cv::Ptr<cv::StereoBM> bm = cv::StereoBM::create(num_disparities, block);
    bm->setMinDisparity(min_disparity_px);
    bm->setPreFilterType(cv::StereoBM::PREFILTER_XSOBEL);
    bm->setPreFilterCap(31);
    bm->setTextureThreshold(p.texture_threshold);
    bm->setUniquenessRatio(p.uniqueness_ratio);
    bm->setDisp12MaxDiff(p.lr_max_diff_px);
    // Speckles are filtered by the pipeline itself, with the same units for
    // both matchers (OpenCV's BM and SGBM disagree on speckleRange's scale).
    bm->setSpeckleWindowSize(0);
    bm->setSpeckleRange(0);
    return bm;
  }
  // P1/P2 regularise disparity across pixels but do not fill holes: pixels
  // that fail the uniqueness or left-right checks stay unmatched.
  const int area = block * block;
  return cv::StereoSGBM::create(min_disparity_px, num_disparities, block, p.p1_per_pixel * area,
                                p.p2_per_pixel * area, p.lr_max_diff_px, /*preFilterCap=*/63,
                                p.uniqueness_ratio, /*speckleWindowSize=*/0, /*speckleRange=*/0,
                                opencv_mode(p.sgbm_mode));
}

DisparityMatcher::DisparityMatcher(const StereoParams& params)
    : params_(params),
      matcher_(make_stereo_matcher(params, params.min_disparity_px, params.num_disparities)) {}

int DisparityMatcher::first_matched_col() const {
  return params_.min_disparity_px + (params_.recover_left_band ? 0 : params_.num_disparities);
}

void DisparityMatcher::compute(const cv::Mat& left_grey, const cv::Mat& right_grey,
                               cv::Mat& disparity_16) {
  if (!params_.recover_left_band) {
    matcher_->compute(left_grey, right_grey, disparity_16);
    return;
  }
  // Into buffers kept from the last frame: no fresh pages to touch.
  const int pad = params_.num_disparities;
  cv::copyMakeBorder(left_grey, padded_left_, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  cv::copyMakeBorder(right_grey, padded_right_, 0, 0, pad, 0, cv::BORDER_REPLICATE);
  matcher_->compute(padded_left_, padded_right_, padded_disparity_);
  padded_disparity_.colRange(pad, pad + left_grey.cols).copyTo(disparity_16);
  drop_occluded_matches(disparity_16);
}

// A right-image pixel shows one surface: the nearest of the left pixels
// matched to it (larger disparities occlude smaller ones). A band pixel
// whose true partner lies left of the right image (seen by the left camera
// only) still gets the best match on offer, a wrong one, which usually
// claims a right pixel that a nearer, correctly matched left pixel also
// claims; OpenCV's left-right check lets many through, because in the padded
// images the wrong match's cost is compared with matches into the padding.
// Matches into the padding itself have no partner at all and go too.
void DisparityMatcher::drop_occluded_matches(cv::Mat& disparity_16) {
  const int width = disparity_16.cols;
  const int invalid = (params_.min_disparity_px - 1) * 16;
  nearest_.resize(std::size_t(width));
  for (int r = 0; r < disparity_16.rows; ++r) {
    std::int16_t* d = disparity_16.ptr<std::int16_t>(r);
    std::fill(nearest_.begin(), nearest_.end(), invalid);
    for (int x = 0; x < width; ++x) {
      if (d[x] <= invalid) continue;
      const int xr = (x * 16 - d[x] + 8) >> 4;  // the right pixel, rounded
      if (xr < 0) {
        d[x] = std::int16_t(invalid);  // into the padding: no partner
        continue;
      }
      nearest_[std::size_t(xr)] = std::max(nearest_[std::size_t(xr)], int(d[x]));
    }
    for (int x = 0; x < width; ++x) {
      if (d[x] <= invalid) continue;
      const int xr = (x * 16 - d[x] + 8) >> 4;
      if (d[x] < nearest_[std::size_t(xr)] - kOccludedBy16) d[x] = std::int16_t(invalid);
    }
  }
}

}  // namespace nadir
