// Stereo rig calibration from chessboard views: each camera alone, then the
// pair jointly, outlier views dropped, and the rectification checked on the
// corners themselves.
#pragma once

#include <string>
#include <vector>

#include "engine/common/expected.h"
#include "engine/stereo/chessboard.h"
#include "engine/stereo/stereo_calibration.h"

namespace nadir {

// One pose of the board seen by both cameras: the same corners, same order.
struct CalibrationView {
  std::string name;  // for the report, e.g. "left03.jpg + right03.jpg"
  std::vector<cv::Point2f> left, right;
};

struct StereoCalibratorOptions {
  // A view is an outlier when its reprojection error (RMS of both cameras)
  // exceeds outlier_factor x the median view's AND min_outlier_px: a board
  // that moved between the two exposures, or a mis-detected corner, stands
  // out by several times the others; a uniformly good set loses nothing.
  double outlier_factor = 2.0;
  double min_outlier_px = 0.3;
  // Never drop below this many views (a stereo calibration with fewer poses
  // is poorly constrained; better to keep a mediocre view and say so).
  int min_views = 6;
};

struct ViewError {
  std::string name;
  double left_rms_px = 0, right_rms_px = 0;  // in the joint calibration it took part in
  bool dropped = false;
};

struct StereoCalibrationReport {
  StereoCalibration calibration;
  double rms_px = 0;                         // joint (stereo) RMS reprojection error, views kept
  double left_rms_px = 0, right_rms_px = 0;  // each camera calibrated alone, views kept
  std::vector<ViewError> views;              // every view given, kept or dropped
  int views_used = 0;
  std::vector<std::string> notes;  // one line per dropped view, and why
  // After rectification the two images of a corner must lie on the same row:
  // RMS and largest |y_left - y_right| over all corners of the views kept.
  double epipolar_rms_px = 0, epipolar_max_px = 0;
  double rectified_f_px = 0;  // focal length of the rectified pair
};

// Needs at least 3 views; every view's lists must have inner_corners.area()
// points. `image_size` is the cameras' (both the same).
Expected<StereoCalibrationReport> calibrate_stereo_rig(const std::vector<CalibrationView>& views,
                                                       const ChessboardSpec& board,
                                                       cv::Size image_size,
                                                       const StereoCalibratorOptions& options = {});

struct EpipolarError {
  double rms_px = 0, max_px = 0;
  int corners = 0;
};

// The row misalignment of corresponding corners after rectifying with
// `calib` (as StereoPipeline rectifies: zero disparity at infinity, alpha 0).
EpipolarError rectified_epipolar_error(const StereoCalibration& calib,
                                       const std::vector<CalibrationView>& views);

}  // namespace nadir
