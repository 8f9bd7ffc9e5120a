// The stereo pipeline: rectification maps built once, OpenCV SGBM/BM matching
// on grey images, speckle filtering, and a direct Q-matrix reprojection loop.
#include "engine/stereo/stereo_pipeline.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/common/stopwatch.h"
#include "engine/stereo/disparity_matcher.h"

namespace nadir {
namespace {

constexpr int kDisparityScale = 16;  // OpenCV matchers return 1/16 px fixed point

std::string size_text(const cv::Size& s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

Status check_image(const cv::Mat& image, const char* what, const cv::Size& expected) {
  if (image.empty()) return Error{std::string(what) + " is empty"};
  if (image.depth() != CV_8U || (image.channels() != 1 && image.channels() != 3))
    return Error{std::string(what) + " must be 8-bit grey or BGR, it has " +
                 std::to_string(image.channels()) + " channels of depth " +
                 std::to_string(image.depth())};
  if (image.size() != expected)
    return Error{std::string(what) + " is " + size_text(image.size()) +
                 ", the calibration is for " + size_text(expected)};
  return Ok{};
}

// Two identical distortion-free pinholes side by side along x: the images
// are already rectified, and resampling them would only blur them.
bool is_rectified_rig(const StereoCalibration& c) {
  const cv::Mat I = cv::Mat::eye(3, 3, CV_64F);
  return cv::countNonZero(c.D1) == 0 && cv::countNonZero(c.D2) == 0 &&
         cv::norm(c.R, I, cv::NORM_INF) == 0 && cv::norm(c.K1, c.K2, cv::NORM_INF) == 0 &&
         c.T.at<double>(1) == 0 && c.T.at<double>(2) == 0 && c.T.at<double>(0) < 0;
}

// P1 and Q as cv::stereoRectify(CALIB_ZERO_DISPARITY) gives them for a rig
// that needs no rectification, but keeping the principal point where it is
// (stereoRectify would move an off-centre one to the centre, shifting the image).
void rectified_rig_projection(const StereoCalibration& c, cv::Mat& P1, cv::Mat& Q) {
  const double f = c.K1.at<double>(0, 0), cx = c.K1.at<double>(0, 2), cy = c.K1.at<double>(1, 2);
  const double baseline = -c.T.at<double>(0);
  P1 = cv::Mat::zeros(3, 4, CV_64F);
  c.K1.copyTo(P1.colRange(0, 3));
  Q = (cv::Mat_<double>(4, 4) << 1, 0, 0, -cx, 0, 1, 0, -cy, 0, 0, 0, f, 0, 0, 1.0 / baseline, 0);
}

}  // namespace

Status validate_stereo_params(const StereoParams& p) {
  if (p.num_disparities <= 0 || p.num_disparities % 16 != 0)
    return Error{"stereo params: num_disparities " + std::to_string(p.num_disparities) +
                 " is not a positive multiple of 16"};
  if (p.min_disparity_px < 0)
    return Error{"stereo params: min_disparity_px " + std::to_string(p.min_disparity_px) +
                 " is negative (points behind the rig)"};
  const int block = stereo_block_size(p);
  const int min_block = p.algorithm == StereoAlgorithm::BM ? 5 : 1;
  if (block % 2 == 0 || block < min_block || block > 255)
    return Error{"stereo params: block_size " + std::to_string(block) + " must be odd and in " +
                 std::to_string(min_block) + "..255"};
  if (p.uniqueness_ratio < 0 || p.uniqueness_ratio > 100)
    return Error{"stereo params: uniqueness_ratio " + std::to_string(p.uniqueness_ratio) +
                 " is outside 0..100"};
  if (p.texture_threshold < 0) return Error{"stereo params: texture_threshold is negative"};
  if (p.speckle_window_size < 0 || p.speckle_range < 0)
    return Error{"stereo params: speckle_window_size and speckle_range must be >= 0"};
  if (!(p.min_depth_m >= 0) || !(p.max_depth_m > p.min_depth_m))
    return Error{"stereo params: depth range [" + std::to_string(p.min_depth_m) + ", " +
                 std::to_string(p.max_depth_m) + "] m is empty"};
  if (!(p.rectify_alpha >= 0 && p.rectify_alpha <= 1))
    return Error{"stereo params: rectify_alpha must be in [0, 1]"};
  return Ok{};
}

StereoParams stereo_params_for_depth_range(const StereoCalibration& calib, double near_m,
                                           double far_m, StereoParams base) {
  // The rectified focal length can differ from K's (alpha scaling); K1's fx
  // is within a few percent, and the +-2 px margins below cover that.
  double f_px = calib.K1.empty() ? 0.0 : calib.K1.at<double>(0, 0);
  try {
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(calib.K1, calib.D1, calib.K2, calib.D2, calib.image_size, calib.R, calib.T,
                      R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, base.rectify_alpha);
    f_px = P1.at<double>(0, 0);
  } catch (const cv::Exception&) {
    // Keep K1's focal length; the pipeline will report the calibration error.
  }
  const double fb = f_px * calib.baseline_m();
  // Clamped before the cast (a near limit of a micrometre would overflow an
  // int); validate_stereo_params and the callers refuse a range that large.
  constexpr double kMaxDisparityPx = 1 << 20;
  const int d_max =
      static_cast<int>(std::min(kMaxDisparityPx, std::ceil(fb / std::max(near_m, 1e-6)))) + 2;
  const int d_min =
      far_m > 0
          ? std::max(0, static_cast<int>(std::min(kMaxDisparityPx, std::floor(fb / far_m))) - 2)
          : 0;
  base.min_disparity_px = d_min;
  base.num_disparities = std::max(16, (d_max - d_min + 15) / 16 * 16);
  base.min_depth_m = near_m;
  base.max_depth_m = far_m;
  return base;
}

struct StereoPipeline::Impl {
  StereoParams params;
  cv::Size size;
  Status status = Ok{};
  bool identity_rectification = false;  // an already rectified rig: no remap
  cv::Mat map1_left, map2_left, map1_right, map2_right;
  cv::Mat P1, Q;
  // OpenCV matchers keep scratch buffers, so one call at a time.
  mutable std::mutex matcher_mutex;
  std::unique_ptr<DisparityMatcher> matcher;
};

StereoPipeline::StereoPipeline(const StereoCalibration& calib, const StereoParams& params)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.params = params;
  m.size = calib.image_size;
  if (Status s = validate_stereo_calibration(calib, "calibration"); !s) {
    m.status = s;
    return;
  }
  if (Status s = validate_stereo_params(params); !s) {
    m.status = s;
    return;
  }
  try {
    m.matcher = std::make_unique<DisparityMatcher>(params);
    if (is_rectified_rig(calib)) {
      m.identity_rectification = true;
      rectified_rig_projection(calib, m.P1, m.Q);
      return;
    }
    cv::Mat R1, R2, P2;
    // ZERO_DISPARITY: both rectified cameras share the principal point, so
    // disparity 0 is at infinity and d = f*B/Z.
    cv::stereoRectify(calib.K1, calib.D1, calib.K2, calib.D2, calib.image_size, calib.R, calib.T,
                      R1, R2, m.P1, P2, m.Q, cv::CALIB_ZERO_DISPARITY, params.rectify_alpha,
                      calib.image_size);
    // stereoRectify turns a rig with a mostly vertical baseline into
    // vertically rectified images; the matchers only search along rows.
    if (std::abs(P2.at<double>(1, 3)) > std::abs(P2.at<double>(0, 3))) {
      m.status =
          Error{"calibration: the baseline is vertical; only side-by-side rigs are supported"};
      return;
    }
    // Fixed-point maps (CV_16SC2) make remap about twice as fast as float maps.
    cv::initUndistortRectifyMap(calib.K1, calib.D1, R1, m.P1, calib.image_size, CV_16SC2,
                                m.map1_left, m.map2_left);
    cv::initUndistortRectifyMap(calib.K2, calib.D2, R2, P2, calib.image_size, CV_16SC2,
                                m.map1_right, m.map2_right);
  } catch (const cv::Exception& e) {
    m.status = Error{"calibration: cannot rectify: " + e.err};
  }
}

StereoPipeline::~StereoPipeline() = default;

const Status& StereoPipeline::status() const { return impl_->status; }
const cv::Mat& StereoPipeline::Q() const { return impl_->Q; }
const cv::Mat& StereoPipeline::P1() const { return impl_->P1; }

Status StereoPipeline::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_rect,
                               cv::Mat& left_grey_rect, cv::Mat& right_grey_rect) const {
  const Impl& m = *impl_;
  if (!m.status) return m.status;
  if (Status s = check_image(left, "left image", m.size); !s) return s;
  if (Status s = check_image(right, "right image", m.size); !s) return s;
  try {
    if (m.identity_rectification)
      left_rect = left;
    else
      cv::remap(left, left_rect, m.map1_left, m.map2_left, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
    if (left_rect.channels() == 3)
      cv::cvtColor(left_rect, left_grey_rect, cv::COLOR_BGR2GRAY);
    else
      left_grey_rect = left_rect;
    // The right image is only matched, never shown: convert before remapping
    // so only one channel is resampled.
    cv::Mat right_grey;
    if (right.channels() == 3)
      cv::cvtColor(right, right_grey, cv::COLOR_BGR2GRAY);
    else
      right_grey = right;
    if (m.identity_rectification)
      right_grey_rect = right_grey;
    else
      cv::remap(right_grey, right_grey_rect, m.map1_right, m.map2_right, cv::INTER_LINEAR,
                cv::BORDER_CONSTANT);
  } catch (const cv::Exception& e) {
    return Error{"stereo rectification failed: " + e.err};
  }
  return Ok{};
}

Status StereoPipeline::disparity(const cv::Mat& left_grey_rect, const cv::Mat& right_grey_rect,
                                 cv::Mat& disparity_16) const {
  const Impl& m = *impl_;
  if (!m.status) return m.status;
  if (left_grey_rect.type() != CV_8UC1 || right_grey_rect.type() != CV_8UC1 ||
      left_grey_rect.size() != m.size || right_grey_rect.size() != m.size)
    return Error{"stereo disparity: expects two 8-bit grey rectified images of " +
                 size_text(m.size)};
  try {
    {
      std::lock_guard<std::mutex> lock(m.matcher_mutex);
      m.matcher->compute(left_grey_rect, right_grey_rect, disparity_16);
    }
    if (m.params.speckle_window_size > 0) {
      // Speckles become OpenCV's own "no match" value, (min - 1) * 16.
      const double invalid = (m.params.min_disparity_px - 1.0) * kDisparityScale;
      cv::filterSpeckles(disparity_16, invalid, m.params.speckle_window_size,
                         m.params.speckle_range * kDisparityScale);
    }
  } catch (const cv::Exception& e) {
    return Error{"stereo matching failed: " + e.err};
  }
  return Ok{};
}

Expected<PointCloud> StereoPipeline::reproject(const cv::Mat& disparity_16,
                                               const cv::Mat& left_rect) const {
  const Impl& m = *impl_;
  if (!m.status) return m.status.error();
  if (disparity_16.type() != CV_16SC1 || disparity_16.size() != m.size)
    return Error{"stereo reprojection: expects a CV_16S disparity of " + size_text(m.size)};
  if (left_rect.size() != m.size || left_rect.depth() != CV_8U ||
      (left_rect.channels() != 1 && left_rect.channels() != 3))
    return Error{"stereo reprojection: expects an 8-bit grey or BGR left image of " +
                 size_text(m.size)};

  PointCloud cloud;
  cloud.width = m.size.width;
  cloud.height = m.size.height;
  cloud.image.width = m.size.width;
  cloud.image.height = m.size.height;
  cloud.image.rgb.resize(std::size_t(m.size.area()) * 3);
  try {
    cv::Mat rgb(m.size, CV_8UC3, cloud.image.rgb.data());
    cv::cvtColor(left_rect, rgb,
                 left_rect.channels() == 3 ? cv::COLOR_BGR2RGB : cv::COLOR_GRAY2RGB);
  } catch (const cv::Exception& e) {
    return Error{"stereo reprojection failed: " + e.err};
  }

  // [X Y Z W]^T = Q [u v d 1]^T, point = (X, Y, Z) / W. For a side-by-side
  // rig Q has only these non-zero entries, so the 4x4 product reduces to a
  // few multiply-adds a pixel (and works for rigs with cx != cx' too).
  const cv::Mat& Q = m.Q;
  const double q00 = Q.at<double>(0, 0), q03 = Q.at<double>(0, 3);
  const double q11 = Q.at<double>(1, 1), q13 = Q.at<double>(1, 3);
  const double q23 = Q.at<double>(2, 3), q32 = Q.at<double>(3, 2), q33 = Q.at<double>(3, 3);
  const int min_valid_16 = std::max(1, m.params.min_disparity_px * kDisparityScale);
  const float min_z = static_cast<float>(m.params.min_depth_m);
  const float max_z = static_cast<float>(m.params.max_depth_m);
  const std::uint8_t* rgb = cloud.image.rgb.data();

  cloud.points.reserve(std::size_t(m.size.area()));
  for (int v = 0; v < m.size.height; ++v) {
    const std::int16_t* drow = disparity_16.ptr<std::int16_t>(v);
    const double y_num = q11 * v + q13;
    for (int u = 0; u < m.size.width; ++u) {
      const int d16 = drow[u];
      if (d16 < min_valid_16) continue;
      const double d_px = d16 * (1.0 / kDisparityScale);
      const double w = q32 * d_px + q33;
      if (!(w > 0)) continue;  // at or behind infinity: not a point in front of the rig
      const double inv_w = 1.0 / w;
      const float z = static_cast<float>(q23 * inv_w);
      if (!(z >= min_z && z <= max_z)) continue;
      CloudPoint p;
      p.x_m = static_cast<float>((q00 * u + q03) * inv_w);
      p.y_m = static_cast<float>(y_num * inv_w);
      p.z_m = z;
      p.disparity_px = static_cast<float>(d_px);
      p.row = static_cast<std::uint16_t>(v);
      p.col = static_cast<std::uint16_t>(u);
      const std::uint8_t* c = rgb + (std::size_t(v) * m.size.width + u) * 3;
      p.r = c[0];
      p.g = c[1];
      p.b = c[2];
      cloud.points.push_back(p);
    }
  }
  return cloud;
}

Expected<PointCloud> StereoPipeline::compute(const cv::Mat& left, const cv::Mat& right,
                                             StereoTimings* timings) const {
  Stopwatch total, stage;
  cv::Mat left_rect, left_grey, right_grey, disp;
  if (Status s = rectify(left, right, left_rect, left_grey, right_grey); !s) return s.error();
  const double rectify_ms = stage.elapsed_ms();
  stage.restart();
  if (Status s = disparity(left_grey, right_grey, disp); !s) return s.error();
  const double disparity_ms = stage.elapsed_ms();
  stage.restart();
  Expected<PointCloud> cloud = reproject(disp, left_rect);
  if (timings) {
    timings->rectify_ms = rectify_ms;
    timings->disparity_ms = disparity_ms;
    timings->reproject_ms = stage.elapsed_ms();
    timings->total_ms = total.elapsed_ms();
  }
  return cloud;
}

}  // namespace nadir
