// The matchers behind StereoPipeline::disparity(): one OpenCV matcher over
// the full range, and the band strips (see the header for why they work).
#include "engine/stereo/disparity_matcher.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <vector>

namespace nadir {
namespace {

constexpr int kSgbmDefaultBlockPx = 5;
constexpr int kBmDefaultBlockPx = 15;
// Width of a band strip: the disparity step between strips (OpenCV wants
// multiples of 16).
constexpr int kStripPx = 16;
// Columns right of a strip that it also matches and then discards: the cost
// aggregation along rows needs some run-up, and the strip's rightmost
// columns would otherwise be the ends of every horizontal path.
constexpr int kStripContextPx = 16;
// Both images are extended this far to the left (edge pixels repeated) so a
// strip may search up to its own last column: OpenCV's validity rule then
// starts the strip's output exactly at its first column. Candidates that land
// in the padding see a flat, textureless patch and lose to the true match.
constexpr int kPadPx = kStripPx;
// A match is occluded when a left pixel with a disparity this much larger
// (1/16 px; 1 px, OpenCV's own left-right tolerance) claims the same right pixel.
constexpr int kOccludedBy16 = 16;

int block_size_of(const StereoParams& p) {
  if (p.block_size > 0) return p.block_size;
  return p.algorithm == StereoAlgorithm::BM ? kBmDefaultBlockPx : kSgbmDefaultBlockPx;
}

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

cv::Ptr<cv::StereoMatcher> make_stereo_matcher(const StereoParams& p, int min_disparity_px,
                                               int num_disparities) {
  const int block = block_size_of(p);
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

DisparityMatcher::DisparityMatcher(const StereoParams& params, cv::Size size)
    : params_(params), size_(size) {
  main_first_col_ = std::min(size.width, params.min_disparity_px + params.num_disparities);
  main_ = make_stereo_matcher(params, params.min_disparity_px, params.num_disparities);
  if (!params.recover_left_band) return;
  // Strip k fills [min + 16k, min + 16(k+1)) searching [min, min + 16(k+1)):
  // every disparity up to the strip's last column, on the padded images.
  const int min_d = params.min_disparity_px;
  for (int first = min_d; first < main_first_col_; first += kStripPx) {
    Strip s;
    s.first_col = first;
    s.end_col = std::min(first + kStripPx, main_first_col_);
    s.crop_width = std::min(size.width, s.end_col + kStripContextPx);
    s.matcher = make_stereo_matcher(params, min_d, first + kPadPx - min_d);
    strips_.push_back(std::move(s));
  }
}

int DisparityMatcher::band_first_col() const {
  return strips_.empty() ? main_first_col_ : strips_.front().first_col;
}

void DisparityMatcher::compute(const cv::Mat& left_grey, const cv::Mat& right_grey,
                               cv::Mat& disparity_16) {
  main_->compute(left_grey, right_grey, disparity_16);
  if (strips_.empty()) return;
  // One padded copy of the band (and its context) a frame, into buffers
  // kept from the last frame.
  const int band_width = strips_.back().crop_width;
  cv::copyMakeBorder(left_grey.colRange(0, band_width), padded_left_, 0, 0, kPadPx, 0,
                     cv::BORDER_REPLICATE);
  cv::copyMakeBorder(right_grey.colRange(0, band_width), padded_right_, 0, 0, kPadPx, 0,
                     cv::BORDER_REPLICATE);
  for (const Strip& s : strips_) {
    const cv::Range cols(0, kPadPx + s.crop_width);
    s.matcher->compute(padded_left_.colRange(cols), padded_right_.colRange(cols), strip_disparity_);
    strip_disparity_.colRange(kPadPx + s.first_col, kPadPx + s.end_col)
        .copyTo(disparity_16.colRange(s.first_col, s.end_col));
  }
  drop_occluded_matches(disparity_16);
}

// A right-image pixel shows one surface: the nearest of the left pixels
// matched to it (larger disparities occlude smaller ones). A band pixel
// whose true partner lies left of the right image (seen by the left camera
// only) still gets the best match the strip offers, a wrong one, which
// usually claims a right pixel that a nearer, correctly matched left pixel
// also claims. The strips' own left-right check cannot see that pixel when
// it lies beyond the strip, so the check is redone here over the merged map,
// every column. Matches into the left padding are dropped too.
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
