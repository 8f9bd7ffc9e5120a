// Tests of the stereo calibration files: ideal rig, YAML round trip, the
// shipped calibration, and clear errors for malformed files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/calib3d.hpp>

#include "engine/stereo/stereo_calibration.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

class CalibrationFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("nadir_stereo_calib_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // A valid file with one key's text replaced (or removed when replacement is "").
  std::string valid_text() {
    const std::string path = (dir_ / "valid.yaml").string();
    EXPECT_TRUE(save_stereo_calibration(path, make_ideal_stereo_rig(640, 480, 50, 0.24)).ok());
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  fs::path dir_;
};

double max_abs_diff(const cv::Mat& a, const cv::Mat& b) {
  return cv::norm(a.reshape(1, 1), b.reshape(1, 1), cv::NORM_INF);
}

TEST(StereoCalibration, IdealRigFollowsOpenCvConventions) {
  const StereoCalibration rig = make_ideal_stereo_rig(640, 480, 50, 0.24);
  const double f_px = 320 / std::tan(25 * CV_PI / 180);
  EXPECT_NEAR(rig.K1.at<double>(0, 0), f_px, 1e-9);
  EXPECT_NEAR(rig.K1.at<double>(1, 1), f_px, 1e-9);
  EXPECT_DOUBLE_EQ(rig.K1.at<double>(0, 2), 319.5);
  EXPECT_DOUBLE_EQ(rig.K1.at<double>(1, 2), 239.5);
  EXPECT_DOUBLE_EQ(rig.baseline_m(), 0.24);
  EXPECT_EQ(rig.image_size, cv::Size(640, 480));
  EXPECT_TRUE(validate_stereo_calibration(rig, "rig").ok());

  // The convention check: a point in front of the left camera, projected
  // with R, T into the right camera, lands f*B/Z pixels further left.
  const double z_m = 3.0;
  const cv::Mat X_left = (cv::Mat_<double>(3, 1) << 0.1, -0.2, z_m);
  const cv::Mat X_right = rig.R * X_left + rig.T;
  const double u_left = f_px * 0.1 / z_m + 319.5;
  const double u_right = f_px * X_right.at<double>(0) / X_right.at<double>(2) + 319.5;
  EXPECT_NEAR(u_left - u_right, f_px * 0.24 / z_m, 1e-9);

  // And OpenCV's rectification agrees: Q gives Z = f*B/d with d > 0.
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(rig.K1, rig.D1, rig.K2, rig.D2, rig.image_size, rig.R, rig.T, R1, R2, P1, P2, Q,
                    cv::CALIB_ZERO_DISPARITY, 0);
  const double d_px = f_px * 0.24 / z_m;
  EXPECT_NEAR(Q.at<double>(2, 3) / (Q.at<double>(3, 2) * d_px + Q.at<double>(3, 3)), z_m, 1e-6);
}

TEST_F(CalibrationFiles, RoundTripKeepsEveryValue) {
  StereoCalibration calib = make_ideal_stereo_rig(800, 600, 62.5, 0.12);
  // A realistic, non-ideal rig: distortion, a small rotation, an offset.
  calib.D1 = (cv::Mat_<double>(1, 5) << -0.21, 0.05, 1e-4, -2e-4, 0.0);
  calib.D2 = (cv::Mat_<double>(1, 5) << -0.19, 0.04, 0.0, 1e-4, 0.001);
  cv::Rodrigues(cv::Vec3d(0.01, -0.02, 0.003), calib.R);
  calib.T = (cv::Mat_<double>(3, 1) << -0.1201, 0.0013, -0.0007);
  calib.K2.at<double>(0, 0) += 1.5;
  calib.comment = "test rig";
  const std::string path = (dir_ / "rig.yaml").string();
  ASSERT_TRUE(save_stereo_calibration(path, calib).ok());
  Expected<StereoCalibration> back = load_stereo_calibration(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->image_size, calib.image_size);
  EXPECT_EQ(back->comment, "test rig");
  for (auto [a, b] : {std::pair{&calib.K1, &back->K1},
                      {&calib.D1, &back->D1},
                      {&calib.K2, &back->K2},
                      {&calib.D2, &back->D2},
                      {&calib.R, &back->R},
                      {&calib.T, &back->T}})
    EXPECT_LT(max_abs_diff(*a, *b), 1e-12);
}

TEST(StereoCalibration, ShippedSimulatorRigIsTheIdealRig) {
  const std::string path =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  Expected<StereoCalibration> shipped = load_stereo_calibration(path);
  ASSERT_TRUE(shipped.ok()) << shipped.error().message;
  const StereoCalibration ideal = make_ideal_stereo_rig(640, 480, 50, 0.24);
  EXPECT_EQ(shipped->image_size, ideal.image_size);
  EXPECT_LT(max_abs_diff(shipped->K1, ideal.K1), 1e-9);
  EXPECT_LT(max_abs_diff(shipped->K2, ideal.K2), 1e-9);
  EXPECT_LT(max_abs_diff(shipped->D1, ideal.D1), 1e-12);
  EXPECT_LT(max_abs_diff(shipped->D2, ideal.D2), 1e-12);
  EXPECT_LT(max_abs_diff(shipped->R, ideal.R), 1e-12);
  EXPECT_LT(max_abs_diff(shipped->T, ideal.T), 1e-12);
  EXPECT_NE(shipped->comment.find("50"), std::string::npos) << shipped->comment;
}

// Expects loading to fail with a message that names the file and contains `why`.
void expect_load_error(const std::string& path, const std::string& why) {
  Expected<StereoCalibration> calib = load_stereo_calibration(path);
  ASSERT_FALSE(calib.ok());
  EXPECT_EQ(calib.error().message.rfind(path, 0), 0u) << calib.error().message;
  EXPECT_NE(calib.error().message.find(why), std::string::npos) << calib.error().message;
}

TEST_F(CalibrationFiles, MissingFile) {
  expect_load_error((dir_ / "nope.yaml").string(), "cannot open");
}

TEST_F(CalibrationFiles, EmptyFile) { expect_load_error(write("empty.yaml", ""), "empty"); }

TEST_F(CalibrationFiles, MissingKey) {
  std::string text = valid_text();
  const std::size_t at = text.find("T: !!opencv-matrix");
  ASSERT_NE(at, std::string::npos);
  text = text.substr(0, at);
  expect_load_error(write("no_t.yaml", text), "missing key 'T'");

  std::string no_width = valid_text();
  no_width.replace(no_width.find("image_width"), 11, "image_wide");
  expect_load_error(write("no_width.yaml", no_width), "missing key 'image_width'");
}

TEST_F(CalibrationFiles, WrongMatrixSize) {
  std::string text = valid_text();
  const std::size_t at = text.find("K1: !!opencv-matrix");
  const std::size_t end = text.find("D1:");
  ASSERT_NE(at, std::string::npos);
  text.replace(
      at, end - at,
      "K1: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [ 1., 0., 0., 1. ]\n");
  expect_load_error(write("k1_2x2.yaml", text), "K1 is 2x2, expected 3x3");

  std::string extra = valid_text();
  extra.replace(extra.find("0., 0., 0., 1. ]"), 16, "0., 0., 0., 1., 5. ]");  // R: 10 values
  expect_load_error(write("r_10.yaml", extra), "key 'R' is 3x3 but has 10 values");
}

TEST_F(CalibrationFiles, NotAMatrixOrNotANumber) {
  std::string text = valid_text();
  const std::size_t at = text.find("R: !!opencv-matrix");
  const std::size_t end = text.find("T:");
  text.replace(at, end - at, "R: 42\n");
  expect_load_error(write("r_scalar.yaml", text), "key 'R' is not an opencv-matrix");

  std::string height = valid_text();
  height.replace(height.find("image_height: 480"), 17, "image_height: tall");
  expect_load_error(write("height.yaml", height), "key 'image_height' is not an integer");
}

TEST_F(CalibrationFiles, BadValues) {
  std::string text = valid_text();
  text.replace(text.find("image_width: 640"), 16, "image_width: -640");
  expect_load_error(write("neg.yaml", text), "image size -640x480");

  StereoCalibration calib = make_ideal_stereo_rig(640, 480, 50, 0.24);
  calib.R.at<double>(0, 0) = 2;
  EXPECT_FALSE(save_stereo_calibration((dir_ / "r.yaml").string(), calib).ok());
  calib = make_ideal_stereo_rig(640, 480, 50, 0.0);
  Status s = save_stereo_calibration((dir_ / "t.yaml").string(), calib);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("no baseline"), std::string::npos) << s.error().message;
}

TEST_F(CalibrationFiles, Garbage) {
  expect_load_error(write("garbage.yaml", "%YAML:1.0\n---\nK1: [ 1, 2\n  : : ]]\n"),
                    "cannot parse: line 4:");
  expect_load_error(write("binary.yaml", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)), "");
  expect_load_error(write("text.yaml", "hello world\n"), "");
  expect_load_error(write("list.yaml", "%YAML:1.0\n---\n- 1\n- 2\n"), "not a map");
}

}  // namespace
}  // namespace nadir
