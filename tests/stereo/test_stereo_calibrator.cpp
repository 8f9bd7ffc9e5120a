// Tests of the stereo calibrator: a synthetic rig recovered from projected
// corners (with an outlier view dropped), and the real opencv-doc set
// against OpenCV's own stereoCalibrate on the same corners.
#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/calib3d.hpp>

#include "engine/stereo/stereo_calibrator.h"
#include "tests/stereo/opencv_doc_data.h"

namespace nadir {
namespace {

// A rig like a small real one: 640x480, f 600 px, 0.1 m baseline, the right
// camera turned by half a degree, mild barrel distortion.
struct SyntheticRig {
  StereoCalibration truth;
  SyntheticRig() {
    truth.K1 = (cv::Mat_<double>(3, 3) << 600, 0, 322, 0, 601, 238, 0, 0, 1);
    truth.K2 = (cv::Mat_<double>(3, 3) << 605, 0, 318, 0, 604, 244, 0, 0, 1);
    truth.D1 = (cv::Mat_<double>(1, 5) << -0.12, 0.05, 0, 0, 0);
    truth.D2 = (cv::Mat_<double>(1, 5) << -0.10, 0.03, 0, 0, 0);
    cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.004, -0.008, 0.002);
    cv::Rodrigues(rvec, truth.R);
    truth.T = (cv::Mat_<double>(3, 1) << -0.1, 0.001, 0.0005);
    truth.image_size = cv::Size(640, 480);
  }

  // Board poses in front of the rig, tilted in turn about x and y; corners
  // projected into both cameras with Gaussian noise of `noise_px`.
  std::vector<CalibrationView> views(const ChessboardSpec& board, int n, double noise_px,
                                     std::uint64_t seed) const {
    cv::RNG rng(seed);
    const std::vector<cv::Point3f> object = chessboard_object_points(board);
    std::vector<CalibrationView> out;
    for (int i = 0; i < n; ++i) {
      const double a = 0.35 * std::sin(1.3 * i), b = 0.35 * std::cos(0.9 * i);
      cv::Mat rvec = (cv::Mat_<double>(3, 1) << a, b, 0.1 * std::sin(2.1 * i));
      cv::Mat tvec = (cv::Mat_<double>(3, 1) << -0.1 + 0.02 * std::sin(i),
                      -0.06 + 0.02 * std::cos(1.7 * i), 0.5 + 0.05 * (i % 4));
      CalibrationView v;
      v.name = "view" + std::to_string(i);
      cv::projectPoints(object, rvec, tvec, truth.K1, truth.D1, v.left);
      cv::Mat R1;
      cv::Rodrigues(rvec, R1);
      cv::Mat R2 = truth.R * R1, t2 = truth.R * tvec + truth.T, rvec2;
      cv::Rodrigues(R2, rvec2);
      cv::projectPoints(object, rvec2, t2, truth.K2, truth.D2, v.right);
      for (auto* list : {&v.left, &v.right})
        for (cv::Point2f& p : *list)
          p += cv::Point2f(float(rng.gaussian(noise_px)), float(rng.gaussian(noise_px)));
      out.push_back(std::move(v));
    }
    return out;
  }
};

TEST(StereoCalibrator, RecoversASyntheticRig) {
  const SyntheticRig rig;
  const ChessboardSpec board{{9, 6}, 0.03};
  const auto views = rig.views(board, 12, 0.1, 7);
  auto report = calibrate_stereo_rig(views, board, rig.truth.image_size);
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->views_used, 12);
  EXPECT_TRUE(report->notes.empty());
  // Gaussian noise of 0.1 px per axis: an RMS of about 0.1 px.
  EXPECT_LT(report->rms_px, 0.15);  // 0.1 px per axis: 0.14 px RMS in 2D
  EXPECT_NEAR(report->calibration.baseline_m(), 0.1, 0.001);
  EXPECT_NEAR(report->calibration.K1.at<double>(0, 0), 600, 3);
  EXPECT_NEAR(report->calibration.K2.at<double>(0, 0), 605, 3);
  EXPECT_LT(report->epipolar_rms_px, 0.16);  // two cameras: 0.1 x sqrt(2)
}

TEST(StereoCalibrator, DropsAViewThatMovedBetweenExposures) {
  const SyntheticRig rig;
  const ChessboardSpec board{{9, 6}, 0.03};
  auto views = rig.views(board, 12, 0.1, 8);
  // The board slipped while the right camera exposed: every right corner of
  // view 5 is off by a smooth 1.5 px shift and rotation.
  for (cv::Point2f& p : views[5].right)
    p += cv::Point2f(1.5f + 0.004f * (p.y - 240), 0.8f - 0.004f * (p.x - 320));
  auto report = calibrate_stereo_rig(views, board, rig.truth.image_size);
  ASSERT_TRUE(report.ok()) << report.error().message;
  EXPECT_EQ(report->views_used, 11);
  ASSERT_EQ(report->notes.size(), 1u);
  EXPECT_NE(report->notes[0].find("view5"), std::string::npos) << report->notes[0];
  EXPECT_TRUE(report->views[5].dropped);
  EXPECT_LT(report->rms_px, 0.15);  // 0.1 px per axis: 0.14 px RMS in 2D
  EXPECT_NEAR(report->calibration.baseline_m(), 0.1, 0.001);
}

TEST(StereoCalibrator, TooFewOrMalformedViewsAreErrors) {
  const SyntheticRig rig;
  const ChessboardSpec board{{9, 6}, 0.03};
  auto views = rig.views(board, 2, 0.1, 9);
  auto few = calibrate_stereo_rig(views, board, rig.truth.image_size);
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().message.find("at least 3"), std::string::npos);
  views = rig.views(board, 5, 0.1, 9);
  views[2].right.pop_back();
  auto bad = calibrate_stereo_rig(views, board, rig.truth.image_size);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("view2"), std::string::npos) << bad.error().message;
}

TEST(Chessboard, ReversedRightListIsReordered) {
  const SyntheticRig rig;
  const ChessboardSpec board{{9, 6}, 0.03};
  auto views = rig.views(board, 1, 0.0, 3);
  std::vector<cv::Point2f> right = views[0].right;
  EXPECT_FALSE(align_corner_order(views[0].left, right));
  std::reverse(right.begin(), right.end());
  EXPECT_TRUE(align_corner_order(views[0].left, right));
  EXPECT_EQ(right, views[0].right);
}

// The opencv-doc chessboard pairs, detected as calibrate-stereo detects them.
std::vector<CalibrationView> detect_opencv_set(cv::Size& image_size) {
  std::vector<CalibrationView> views;
  for (const std::string& id : testing::opencv_calibration_ids()) {
    const cv::Mat l = testing::read_opencv_doc_image("left" + id + ".jpg", ImageColor::Gray);
    const cv::Mat r = testing::read_opencv_doc_image("right" + id + ".jpg", ImageColor::Gray);
    auto cl = find_chessboard_corners(l, {9, 6});
    auto cr = find_chessboard_corners(r, {9, 6});
    EXPECT_TRUE(cl && cr) << "board not found in pair " << id;
    if (!cl || !cr) continue;
    image_size = l.size();
    CalibrationView v{id, cl->corners, cr->corners};
    align_corner_order(v.left, v.right);
    views.push_back(std::move(v));
  }
  return views;
}

// OpenCV's own stereo calibration on the same corners. `sample`: as its
// stereo_calib sample runs it (intrinsics from initCameraMatrix2D, the
// sample's flags: same focal length, rational model, ...); otherwise with no
// flags (stereoCalibrate initialises and refines every parameter itself).
double opencv_rms(const std::vector<CalibrationView>& views, const ChessboardSpec& board,
                  cv::Size size, bool sample, double& baseline_m) {
  std::vector<std::vector<cv::Point3f>> obj(views.size(), chessboard_object_points(board));
  std::vector<std::vector<cv::Point2f>> l, r;
  for (const CalibrationView& v : views) {
    l.push_back(v.left);
    r.push_back(v.right);
  }
  cv::Mat K1, K2, D1, D2, R, T, E, F;
  int flags = 0;
  if (sample) {
    K1 = cv::initCameraMatrix2D(obj, l, size, 0);
    K2 = cv::initCameraMatrix2D(obj, r, size, 0);
    flags = cv::CALIB_FIX_ASPECT_RATIO + cv::CALIB_ZERO_TANGENT_DIST +
            cv::CALIB_USE_INTRINSIC_GUESS + cv::CALIB_SAME_FOCAL_LENGTH + cv::CALIB_RATIONAL_MODEL +
            cv::CALIB_FIX_K3 + cv::CALIB_FIX_K4 + cv::CALIB_FIX_K5;
  }
  const double rms = cv::stereoCalibrate(
      obj, l, r, K1, D1, K2, D2, size, R, T, E, F, flags,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-5));
  baseline_m = cv::norm(T);
  return rms;
}

TEST(StereoCalibrator, OpenCvDocSetMatchesOpenCvsOwnCalibration) {
  if (const std::string m = testing::missing_opencv_doc_files(testing::opencv_calibration_files());
      !m.empty())
    GTEST_SKIP() << m;
  cv::Size size;
  const std::vector<CalibrationView> views = detect_opencv_set(size);
  ASSERT_EQ(views.size(), 13u);
  // The set's square size is not published; 25 mm is assumed (the baseline
  // scales with it).
  const ChessboardSpec board{{9, 6}, 0.025};
  auto report = calibrate_stereo_rig(views, board, size);
  ASSERT_TRUE(report.ok()) << report.error().message;

  double sample_baseline_m = 0, opencv_baseline_m = 0;
  const double sample_rms = opencv_rms(views, board, size, true, sample_baseline_m);
  const double free_rms = opencv_rms(views, board, size, false, opencv_baseline_m);
  RecordProperty("rms_px", std::to_string(report->rms_px));
  RecordProperty("opencv_sample_rms_px", std::to_string(sample_rms));  // measured 0.495
  RecordProperty("opencv_free_rms_px", std::to_string(free_rms));      // measured 0.215
  // Must reach: within 10 % of OpenCV's own RMS on the same corners, the
  // better of its two ways.
  EXPECT_LE(report->rms_px, 1.1 * std::min(sample_rms, free_rms))
      << "OpenCV's stereoCalibrate: " << sample_rms << " (sample flags), " << free_rms
      << " (no flags)";
  EXPECT_LT(report->rms_px, 0.3);  // measured 0.215 px
  EXPECT_LE(report->epipolar_rms_px, 0.5);
  EXPECT_LT(report->epipolar_rms_px, 0.25);  // measured 0.165 px
  // Baseline: 3.33 squares in OpenCV's result and ours (83 mm at 25 mm).
  EXPECT_NEAR(report->calibration.baseline_m(), opencv_baseline_m, 0.01 * opencv_baseline_m);
  EXPECT_NEAR(report->calibration.baseline_m() / board.square_m, 3.33, 0.05);
  EXPECT_NEAR(report->calibration.K1.at<double>(0, 0), 533, 10);
  EXPECT_GE(report->views_used, 12);
}

}  // namespace
}  // namespace nadir
