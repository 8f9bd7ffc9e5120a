// Tests of the left-band recovery (the columns OpenCV's matchers leave empty)
// and of already rectified rigs, on synthetic pairs with known geometry.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/stereo/stereo_pipeline.h"
#include "tests/stereo/synthetic_stereo.h"

namespace nadir {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kBaselineM = 0.24;

const testing::Texture& texture(int seed) {
  static const testing::Texture a(kWidth + 160, kHeight + 16, 4242);
  static const testing::Texture b(kWidth + 160, kHeight + 16, 99);
  return seed == 0 ? a : b;
}

struct ColumnScore {
  double with_point = 0;  // share of the pixels in the columns with a point
  double at_depth = 0;    // share with a point within 2 % of depth_m
};

// Pixels of columns [first, end) (of `mask` if given) with points.
ColumnScore columns(const PointCloud& cloud, int first, int end, double depth_m,
                    const cv::Mat& mask = cv::Mat()) {
  long n = 0, with = 0, at = 0;
  cv::Mat z(kHeight, kWidth, CV_32F, cv::Scalar(0));
  for (const CloudPoint& p : cloud.points) z.at<float>(p.row, p.col) = p.z_m;
  for (int r = 0; r < kHeight; ++r)
    for (int c = first; c < end; ++c) {
      if (!mask.empty() && !mask.at<std::uint8_t>(r, c)) continue;
      ++n;
      const float zz = z.at<float>(r, c);
      with += zz > 0;
      at += zz > 0 && std::abs(zz - depth_m) < 0.02 * depth_m;
    }
  return {double(with) / double(std::max(1L, n)), double(at) / double(std::max(1L, n))};
}

StereoParams band_params(bool recover) {
  StereoParams p;
  p.min_disparity_px = 0;
  p.num_disparities = 96;
  p.recover_left_band = recover;
  return p;
}

TEST(BandRecovery, MatchesTheGroundLeftOfTheMainPassAndDropsWhatOnlyTheLeftCameraSees) {
  const StereoCalibration rig = make_ideal_stereo_rig(kWidth, kHeight, 50, kBaselineM);
  const double f = rig.K1.at<double>(0, 0), depth_m = 3.0;
  const int d = int(std::round(f * kBaselineM / depth_m));  // 55 px
  const testing::StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(f, kBaselineM, depth_m, &texture(0))});
  auto off = StereoPipeline(rig, band_params(false)).compute(pair.left, pair.right);
  auto on = StereoPipeline(rig, band_params(true)).compute(pair.left, pair.right);
  ASSERT_TRUE(off.ok() && on.ok());
  // Without recovery the first 96 columns are empty.
  EXPECT_EQ(columns(*off, 0, 96, depth_m).with_point, 0.0);
  // With it, the columns the right camera sees (x >= d) are matched...
  EXPECT_GT(columns(*on, d + 3, 96, depth_m).at_depth, 0.95);  // measured 1.00
  // ... as well as the rest of the image (which did not change)...
  EXPECT_NEAR(columns(*on, 96, kWidth, depth_m).at_depth,
              columns(*off, 96, kWidth, depth_m).at_depth, 0.01);
  // ... and the columns only the left camera sees stay (almost) empty.
  EXPECT_LT(columns(*on, 0, d - 3, depth_m).with_point, 0.03);  // measured 0.000
}

TEST(BandRecovery, ANearBarInTheBandIsMatchedAtItsDepth) {
  const StereoCalibration rig = make_ideal_stereo_rig(kWidth, kHeight, 50, kBaselineM);
  const double f = rig.K1.at<double>(0, 0);
  // A cable-like bar across the rows at 1.6 m (disparity 103 px) over ground
  // at 3 m; the bar runs through column 150, inside the band of a 0.8-4 m range.
  testing::Layer bar = testing::shaded_bar(f, kBaselineM, 1.6, /*horizontal=*/false, 150, 12);
  const testing::StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(f, kBaselineM, 3.0, &texture(1)), bar});
  StereoParams base;
  base.recover_left_band = true;
  const StereoParams params = stereo_params_for_depth_range(rig, 0.8, 4.0, base);
  ASSERT_GT(params.min_disparity_px + params.num_disparities, 170);  // the bar is in the band
  auto cloud = StereoPipeline(rig, params).compute(pair.left, pair.right);
  ASSERT_TRUE(cloud.ok());
  cv::Mat bar_mask;
  cv::compare(pair.depth_m, 1.6, bar_mask, cv::CMP_EQ);
  EXPECT_GT(columns(*cloud, 0, kWidth, 1.6, bar_mask).at_depth, 0.7);  // 0.92; 0 without recovery
}

TEST(RectifiedRig, ImagesAreUsedAsTheyAreAndPointsFollowThePinhole) {
  // An off-centre principal point, as a rectified data set may have.
  const double f = 700, cx = 300.25, cy = 250.5;
  const StereoCalibration rig = make_rectified_stereo_rig({kWidth, kHeight}, f, kBaselineM, cx, cy);
  ASSERT_TRUE(validate_stereo_calibration(rig, "rig").ok());
  const testing::StereoPair pair = testing::render_layers(
      kWidth, kHeight, {testing::textured_plane(f, kBaselineM, 3.0, &texture(0))});
  const StereoPipeline pipeline(rig, {});
  ASSERT_TRUE(pipeline.status().ok()) << pipeline.status().error().message;
  cv::Mat left_rect, left_grey, right_grey;
  ASSERT_TRUE(pipeline.rectify(pair.left, pair.right, left_rect, left_grey, right_grey).ok());
  EXPECT_EQ(cv::norm(left_grey, pair.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(right_grey, pair.right, cv::NORM_INF), 0);
  EXPECT_DOUBLE_EQ(pipeline.P1().at<double>(0, 2), cx);
  auto cloud = pipeline.compute(pair.left, pair.right);
  ASSERT_TRUE(cloud.ok());
  ASSERT_GT(cloud->points.size(), 100000u);
  for (std::size_t i = 0; i < cloud->points.size(); i += 97) {
    const CloudPoint& p = cloud->points[i];
    EXPECT_NEAR(p.x_m, (p.col - cx) * p.z_m / f, 1e-4);
    EXPECT_NEAR(p.y_m, (p.row - cy) * p.z_m / f, 1e-4);
    EXPECT_NEAR(p.z_m * p.disparity_px, f * kBaselineM, 1e-3);
  }
}

}  // namespace
}  // namespace nadir
