// Stereo calibration: cv::calibrateCamera per camera for the starting
// intrinsics, cv::stereoCalibrate refining everything jointly, a robust
// outlier round, then cv::stereoRectify and the corners' row error.
#include "engine/stereo/stereo_calibrator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

namespace nadir {
namespace {

constexpr int kMinViews = 3;
// Rounds of outlier removal: a second round catches a view the first
// outlier hid by inflating the fit; more rounds only chase noise.
constexpr int kMaxOutlierRounds = 2;

struct JointFit {
  cv::Mat K1, D1, K2, D2, R, T;
  double rms_px = 0, left_rms_px = 0, right_rms_px = 0;
  std::vector<double> left_view_px, right_view_px;
};

const cv::TermCriteria kCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-7);

Expected<JointFit> fit(const std::vector<CalibrationView>& views, const std::vector<int>& use,
                       const ChessboardSpec& board, cv::Size size) {
  const std::vector<cv::Point3f> object = chessboard_object_points(board);
  std::vector<std::vector<cv::Point3f>> objects(use.size(), object);
  std::vector<std::vector<cv::Point2f>> left, right;
  for (int i : use) {
    left.push_back(views[std::size_t(i)].left);
    right.push_back(views[std::size_t(i)].right);
  }
  JointFit f;
  try {
    std::vector<cv::Mat> rvecs, tvecs;
    // Each camera alone: five distortion coefficients (k1 k2 p1 p2 k3), the
    // model the rest of Nadir (and most lens files) use.
    f.left_rms_px =
        cv::calibrateCamera(objects, left, size, f.K1, f.D1, rvecs, tvecs, 0, kCriteria);
    f.right_rms_px =
        cv::calibrateCamera(objects, right, size, f.K2, f.D2, rvecs, tvecs, 0, kCriteria);
    // Jointly: the intrinsics from above as the start, refined together with
    // R and T, so each camera's intrinsics also fit the pair's geometry.
    cv::Mat E, F, per_view;
    f.rms_px = cv::stereoCalibrate(objects, left, right, f.K1, f.D1, f.K2, f.D2, size, f.R, f.T, E,
                                   F, per_view, cv::CALIB_USE_INTRINSIC_GUESS, kCriteria);
    for (int k = 0; k < per_view.rows; ++k) {
      f.left_view_px.push_back(per_view.at<double>(k, 0));
      f.right_view_px.push_back(per_view.at<double>(k, 1));
    }
  } catch (const cv::Exception& e) {
    return Error{"calibration failed: " + e.err};
  }
  if (!std::isfinite(f.rms_px)) return Error{"calibration failed: the fit diverged"};
  return f;
}

double view_error(const JointFit& f, std::size_t k) {
  return std::sqrt(
      0.5 * (f.left_view_px[k] * f.left_view_px[k] + f.right_view_px[k] * f.right_view_px[k]));
}

double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Indices (into `use`) of the outliers of this fit, worst first, never so many
// that fewer than min_views remain.
std::vector<std::size_t> find_outliers(const JointFit& f, std::size_t used,
                                       const StereoCalibratorOptions& o, double& limit_px) {
  std::vector<double> errors;
  for (std::size_t k = 0; k < used; ++k) errors.push_back(view_error(f, k));
  limit_px = std::max(o.outlier_factor * median_of(errors), o.min_outlier_px);
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < used; ++k)
    if (errors[k] > limit_px) out.push_back(k);
  std::sort(out.begin(), out.end(),
            [&](std::size_t a, std::size_t b) { return errors[a] > errors[b]; });
  const std::size_t may_drop =
      used > std::size_t(o.min_views) ? used - std::size_t(o.min_views) : 0;
  if (out.size() > may_drop) out.resize(may_drop);
  return out;
}

Status check_views(const std::vector<CalibrationView>& views, const ChessboardSpec& board,
                   cv::Size size) {
  if (int(views.size()) < kMinViews)
    return Error{"calibration needs at least " + std::to_string(kMinViews) +
                 " views with the board found in both images, got " + std::to_string(views.size())};
  if (size.width <= 0 || size.height <= 0) return Error{"calibration: empty image size"};
  if (!(board.square_m > 0)) return Error{"calibration: the square size must be positive"};
  const std::size_t n = std::size_t(board.inner_corners.area());
  for (const CalibrationView& v : views)
    if (v.left.size() != n || v.right.size() != n)
      return Error{v.name + ": " + std::to_string(v.left.size()) + "/" +
                   std::to_string(v.right.size()) + " corners, the board has " + std::to_string(n)};
  return Ok{};
}

std::string format_px(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

}  // namespace

EpipolarError rectified_epipolar_error(const StereoCalibration& calib,
                                       const std::vector<CalibrationView>& views) {
  EpipolarError e;
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(calib.K1, calib.D1, calib.K2, calib.D2, calib.image_size, calib.R, calib.T, R1,
                    R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0, calib.image_size);
  double sum_sq = 0;
  for (const CalibrationView& v : views) {
    std::vector<cv::Point2f> l, r;
    cv::undistortPoints(v.left, l, calib.K1, calib.D1, R1, P1);
    cv::undistortPoints(v.right, r, calib.K2, calib.D2, R2, P2);
    for (std::size_t i = 0; i < l.size() && i < r.size(); ++i) {
      const double dy = double(l[i].y) - double(r[i].y);
      sum_sq += dy * dy;
      e.max_px = std::max(e.max_px, std::abs(dy));
      ++e.corners;
    }
  }
  e.rms_px = e.corners > 0 ? std::sqrt(sum_sq / e.corners) : 0.0;
  return e;
}

Expected<StereoCalibrationReport> calibrate_stereo_rig(const std::vector<CalibrationView>& views,
                                                       const ChessboardSpec& board,
                                                       cv::Size image_size,
                                                       const StereoCalibratorOptions& options) {
  if (Status s = check_views(views, board, image_size); !s) return s.error();
  StereoCalibrationReport report;
  for (const CalibrationView& v : views) report.views.push_back({v.name, 0, 0, false});

  std::vector<int> use(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) use[i] = int(i);
  Expected<JointFit> f = fit(views, use, board, image_size);
  for (int round = 0; f && round < kMaxOutlierRounds; ++round) {
    double limit_px = 0;
    const std::vector<std::size_t> out = find_outliers(*f, use.size(), options, limit_px);
    if (out.empty()) break;
    for (std::size_t k : out) {
      ViewError& ve = report.views[std::size_t(use[k])];
      ve = {ve.name, f->left_view_px[k], f->right_view_px[k], true};
      report.notes.push_back("dropped " + ve.name + ": reprojection error " +
                             format_px(view_error(*f, k)) + " px (left " +
                             format_px(ve.left_rms_px) + ", right " + format_px(ve.right_rms_px) +
                             ") > limit " + format_px(limit_px) + " px");
    }
    std::vector<int> kept;
    for (std::size_t k = 0; k < use.size(); ++k)
      if (std::find(out.begin(), out.end(), k) == out.end()) kept.push_back(use[k]);
    use = kept;
    f = fit(views, use, board, image_size);
  }
  if (!f) return f.error();

  for (std::size_t k = 0; k < use.size(); ++k) {
    ViewError& ve = report.views[std::size_t(use[k])];
    ve.left_rms_px = f->left_view_px[k];
    ve.right_rms_px = f->right_view_px[k];
  }
  StereoCalibration& c = report.calibration;
  c.K1 = f->K1;
  c.D1 = f->D1.reshape(1, 1);
  c.K2 = f->K2;
  c.D2 = f->D2.reshape(1, 1);
  c.R = f->R;
  c.T = f->T.reshape(1, 3);
  c.image_size = image_size;
  report.rms_px = f->rms_px;
  report.left_rms_px = f->left_rms_px;
  report.right_rms_px = f->right_rms_px;
  report.views_used = int(use.size());
  if (Status s = validate_stereo_calibration(c, "calibration"); !s) return s.error();

  std::vector<CalibrationView> kept;
  for (int i : use) kept.push_back(views[std::size_t(i)]);
  try {
    const EpipolarError e = rectified_epipolar_error(c, kept);
    report.epipolar_rms_px = e.rms_px;
    report.epipolar_max_px = e.max_px;
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(c.K1, c.D1, c.K2, c.D2, image_size, c.R, c.T, R1, R2, P1, P2, Q,
                      cv::CALIB_ZERO_DISPARITY, 0.0, image_size);
    report.rectified_f_px = P1.at<double>(0, 0);
  } catch (const cv::Exception& e) {
    return Error{"calibration: cannot rectify: " + e.err};
  }
  return report;
}

}  // namespace nadir
