// Tests of the stereo pipeline on synthetic pairs with known geometry: depth
// of a plane and a step, the cable-parallel-to-baseline blind spot, errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "engine/stereo/stereo_pipeline.h"
#include "tests/stereo/synthetic_stereo.h"

namespace nadir {
namespace {

using testing::Layer;
using testing::StereoPair;
using testing::Texture;

constexpr int kWidth = 640, kHeight = 480;
constexpr double kBaselineM = 0.24;

struct Rig {
  StereoCalibration calib = make_ideal_stereo_rig(kWidth, kHeight, 50, kBaselineM);
  double f_px = calib.K1.at<double>(0, 0);
};

const Texture& ground_texture() {
  static const Texture texture(kWidth + 160, kHeight + 16, 12345);
  return texture;
}
const Texture& near_texture() {
  static const Texture texture(kWidth + 160, kHeight + 16, 777);
  return texture;
}

StereoParams params_for(StereoAlgorithm algorithm) {
  StereoParams params;
  params.algorithm = algorithm;
  return params;
}

// OpenCV's matchers leave the leftmost num_disparities + block/2 columns
// without a match (their partner would be left of the right image), so the
// per-region scores look only at the columns right of them.
constexpr int kMatchableFromCol = 64 + 8;

// Fraction of the pixels in `mask` (CV_8U) whose point lies within
// `tolerance` (relative) of depth_m, and the fraction with any point.
struct Score {
  double at_depth = 0;
  double matched = 0;
};
Score score(const PointCloud& cloud, const cv::Mat& mask, double depth_m, double tolerance) {
  const cv::Rect matchable(kMatchableFromCol, 0, mask.cols - kMatchableFromCol, mask.rows);
  int in_mask = cv::countNonZero(mask(matchable)), at_depth = 0, matched = 0;
  for (const CloudPoint& p : cloud.points) {
    if (p.col < kMatchableFromCol || !mask.at<std::uint8_t>(p.row, p.col)) continue;
    ++matched;
    if (std::abs(p.z_m - depth_m) <= tolerance * depth_m) ++at_depth;
  }
  const Score result{in_mask ? double(at_depth) / in_mask : 0.0,
                     in_mask ? double(matched) / in_mask : 0.0};
  std::printf("    depth %.2f m: %.1f %% at depth, %.1f %% matched\n", depth_m,
              100 * result.at_depth, 100 * result.matched);
  return result;
}

cv::Mat depth_mask(const StereoPair& pair, double depth_m) {
  cv::Mat mask;
  cv::compare(pair.depth_m, depth_m, mask, cv::CMP_EQ);
  return mask;
}

class StereoPipelineTest : public ::testing::TestWithParam<StereoAlgorithm> {};

TEST_P(StereoPipelineTest, FrontoParallelPlaneAtKnownDepth) {
  const Rig rig;
  const double depth_m = 3.5;
  const StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(rig.f_px, kBaselineM, depth_m, &ground_texture())});
  StereoPipeline pipeline(rig.calib, params_for(GetParam()));
  ASSERT_TRUE(pipeline.status().ok()) << pipeline.status().error().message;
  StereoTimings timings;
  Expected<PointCloud> cloud = pipeline.compute(pair.left, pair.right, &timings);
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  EXPECT_EQ(cloud->width, kWidth);
  EXPECT_EQ(cloud->height, kHeight);
  EXPECT_EQ(cloud->image.width, kWidth);
  EXPECT_EQ(cloud->image.rgb.size(), std::size_t(kWidth * kHeight * 3));
  EXPECT_GT(cloud->density(), 0.80);
  EXPECT_GT(score(*cloud, depth_mask(pair, depth_m), depth_m, 0.02).at_depth, 0.90);
  EXPECT_GT(timings.total_ms, 0.0);
  EXPECT_GE(timings.total_ms, timings.disparity_ms);

  // The geometry of the points: x, y from the pinhole, disparity = f*B/Z,
  // colour from the left image (grey here), no pixel twice.
  cv::Mat seen(kHeight, kWidth, CV_8U, cv::Scalar(0));
  for (const CloudPoint& p : cloud->points) {
    ASSERT_LT(p.row, kHeight);
    ASSERT_LT(p.col, kWidth);
    ASSERT_EQ(seen.at<std::uint8_t>(p.row, p.col), 0);
    seen.at<std::uint8_t>(p.row, p.col) = 1;
    EXPECT_NEAR(p.x_m, (p.col - 319.5) * p.z_m / rig.f_px, 1e-4);
    EXPECT_NEAR(p.y_m, (p.row - 239.5) * p.z_m / rig.f_px, 1e-4);
    EXPECT_NEAR(p.z_m * p.disparity_px, rig.f_px * kBaselineM, 1e-3);
    EXPECT_EQ(p.r, p.g);
    EXPECT_EQ(p.r, pair.left.at<std::uint8_t>(p.row, p.col));
  }
}

TEST_P(StereoPipelineTest, StepBetweenTwoDepths) {
  const Rig rig;
  const double near_m = 3.0, far_m = 4.0;
  Layer near = testing::textured_plane(rig.f_px, kBaselineM, near_m, &near_texture());
  near.covers = [](double u, double) { return u >= kWidth / 2; };  // right half raised
  const StereoPair pair = testing::render_layers(
      kWidth, kHeight,
      {testing::textured_plane(rig.f_px, kBaselineM, far_m, &ground_texture()), near});
  StereoPipeline pipeline(rig.calib, params_for(GetParam()));
  Expected<PointCloud> cloud = pipeline.compute(pair.left, pair.right);
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  EXPECT_GT(cloud->density(), 0.80);
  EXPECT_GT(score(*cloud, depth_mask(pair, near_m), near_m, 0.02).at_depth, 0.85);
  EXPECT_GT(score(*cloud, depth_mask(pair, far_m), far_m, 0.02).at_depth, 0.85);
}

// The physical effect the two-view mission is built on: a uniform bar along
// the rows (a cable parallel to the baseline) has no horizontal structure to
// match, so it comes out as holes or as the ground behind it; the same bar
// across the rows is found at its own depth.
TEST_P(StereoPipelineTest, BarParallelToBaselineIsNotMatchedButAcrossItIs) {
  const Rig rig;
  const double ground_m = 4.5, bar_m = 3.0, bar_width_px = 16;
  const Layer ground = testing::textured_plane(rig.f_px, kBaselineM, ground_m, &ground_texture());
  StereoPipeline pipeline(rig.calib, params_for(GetParam()));

  const StereoPair along = testing::render_layers(
      kWidth, kHeight,
      {ground, testing::shaded_bar(rig.f_px, kBaselineM, bar_m, true, 240, bar_width_px)});
  Expected<PointCloud> along_cloud = pipeline.compute(along.left, along.right);
  ASSERT_TRUE(along_cloud.ok()) << along_cloud.error().message;
  const cv::Mat along_mask = depth_mask(along, bar_m);
  const Score along_bar = score(*along_cloud, along_mask, bar_m, 0.05);
  EXPECT_LT(along_bar.at_depth, 0.05);
  // What it becomes instead: holes, or the ground seen through it.
  const Score along_ground = score(*along_cloud, along_mask, ground_m, 0.05);
  EXPECT_GT((1 - along_bar.matched) + along_ground.at_depth, 0.90);

  const StereoPair across = testing::render_layers(
      kWidth, kHeight,
      {ground, testing::shaded_bar(rig.f_px, kBaselineM, bar_m, false, 400, bar_width_px)});
  Expected<PointCloud> across_cloud = pipeline.compute(across.left, across.right);
  ASSERT_TRUE(across_cloud.ok()) << across_cloud.error().message;
  EXPECT_GT(score(*across_cloud, depth_mask(across, bar_m), bar_m, 0.03).at_depth, 0.70);
}

INSTANTIATE_TEST_SUITE_P(BothMatchers, StereoPipelineTest,
                         ::testing::Values(StereoAlgorithm::SGBM, StereoAlgorithm::BM),
                         [](const auto& test_info) {
                           return test_info.param == StereoAlgorithm::SGBM ? "SGBM" : "BM";
                         });

TEST(StereoPipeline, ColourInputGivesColouredPoints) {
  const Rig rig;
  const StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(rig.f_px, kBaselineM, 3.5, &ground_texture())});
  cv::Mat left_bgr, right_bgr;
  cv::merge(std::vector<cv::Mat>{pair.left / 2, pair.left, pair.left / 4}, left_bgr);
  cv::cvtColor(pair.right, right_bgr, cv::COLOR_GRAY2BGR);
  StereoPipeline pipeline(rig.calib, {});
  Expected<PointCloud> cloud = pipeline.compute(left_bgr, right_bgr);
  ASSERT_TRUE(cloud.ok()) << cloud.error().message;
  ASSERT_FALSE(cloud->points.empty());
  const CloudPoint& p = cloud->points[cloud->points.size() / 2];
  const cv::Vec3b bgr = left_bgr.at<cv::Vec3b>(p.row, p.col);
  EXPECT_EQ(p.b, bgr[0]);
  EXPECT_EQ(p.g, bgr[1]);
  EXPECT_EQ(p.r, bgr[2]);
  const std::size_t i = (std::size_t(p.row) * kWidth + p.col) * 3;
  EXPECT_EQ(cloud->image.rgb[i], bgr[2]);
  EXPECT_EQ(cloud->image.rgb[i + 2], bgr[0]);
}

TEST(StereoPipeline, DepthRangeDropsPoints) {
  const Rig rig;
  const StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(rig.f_px, kBaselineM, 3.5, &ground_texture())});
  StereoParams params;
  params.max_depth_m = 3.0;
  Expected<PointCloud> cloud = StereoPipeline(rig.calib, params).compute(pair.left, pair.right);
  ASSERT_TRUE(cloud.ok());
  EXPECT_LT(cloud->density(), 0.01);
}

TEST(StereoPipeline, ParamsForDepthRangeCoverIt) {
  const Rig rig;
  const StereoParams params = stereo_params_for_depth_range(rig.calib, 1.0, 1.6);
  EXPECT_TRUE(validate_stereo_params(params).ok());
  const double fb = rig.f_px * kBaselineM;
  EXPECT_LE(params.min_disparity_px, fb / 1.6);
  EXPECT_GE(params.min_disparity_px + params.num_disparities - 1, fb / 1.0);
  EXPECT_EQ(params.num_disparities % 16, 0);
}

TEST(StereoPipeline, BadInputIsAnError) {
  const Rig rig;
  StereoPipeline pipeline(rig.calib, {});
  const cv::Mat good(kHeight, kWidth, CV_8U, cv::Scalar(100));
  const cv::Mat small(240, 320, CV_8U, cv::Scalar(100));
  Expected<PointCloud> cloud = pipeline.compute(good, small);
  ASSERT_FALSE(cloud.ok());
  EXPECT_NE(cloud.error().message.find("right image is 320x240, the calibration is for 640x480"),
            std::string::npos)
      << cloud.error().message;
  EXPECT_FALSE(pipeline.compute(cv::Mat(), good).ok());
  EXPECT_FALSE(pipeline.compute(cv::Mat(kHeight, kWidth, CV_16U, cv::Scalar(1)), good).ok());
  EXPECT_FALSE(pipeline.compute(cv::Mat(kHeight, kWidth, CV_8UC4, cv::Scalar(1)), good).ok());

  StereoParams params;
  params.num_disparities = 50;
  StereoPipeline bad_params(rig.calib, params);
  EXPECT_FALSE(bad_params.status().ok());
  Expected<PointCloud> none = bad_params.compute(good, good);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("multiple of 16"), std::string::npos);

  StereoCalibration vertical = rig.calib;
  vertical.T = (cv::Mat_<double>(3, 1) << 0, -0.24, 0);
  EXPECT_FALSE(StereoPipeline(vertical, {}).status().ok());
  StereoCalibration broken = rig.calib;
  broken.K1 = cv::Mat();
  EXPECT_FALSE(StereoPipeline(broken, {}).compute(good, good).ok());
}

}  // namespace
}  // namespace nadir
