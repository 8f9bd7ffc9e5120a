// Tests of the disparity scores, of the matcher on the real Middlebury Aloe
// pair against OpenCV's sample SGBM, and of the stereo-eval command.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/image/image_io.h"
#include "engine/stereo/disparity_eval.h"
#include "tests/stereo/opencv_doc_data.h"
#include "tests/stereo/synthetic_stereo.h"
#include "tests/support/cli_test.h"

namespace nadir {
namespace {

TEST(DisparityScores, CountBadPixelsOverThePixelsWithGroundTruth) {
  cv::Mat gt(2, 4, CV_8U, cv::Scalar(0)), d(2, 4, CV_32F, cv::Scalar(NAN));
  // Ground truth 20 (scale 2 -> 10 px) on 6 pixels, 2 unknown.
  gt.setTo(20);
  gt.at<std::uint8_t>(1, 3) = 0;
  gt.at<std::uint8_t>(1, 2) = 0;
  d.at<float>(0, 0) = 10.2f;  // good
  d.at<float>(0, 1) = 11.5f;  // bad1 only
  d.at<float>(0, 2) = 7.0f;   // bad1 and bad2
  d.at<float>(0, 3) = 10.0f;  // good
  d.at<float>(1, 2) = 50.0f;  // no ground truth: not scored
  auto s = score_disparity(d, gt, 2.0);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->gt_pixels, 6);
  EXPECT_EQ(s->matched_pixels, 4);
  EXPECT_DOUBLE_EQ(s->density, 4.0 / 6);
  EXPECT_DOUBLE_EQ(s->bad1, 2.0 / 6);
  EXPECT_DOUBLE_EQ(s->bad2, 1.0 / 6);
  EXPECT_NEAR(s->mae_px, (0.2 + 1.5 + 3.0 + 0.0) / 4, 1e-6);
  EXPECT_EQ(disparities_for_ground_truth(gt, 2.0), 16);
  EXPECT_FALSE(score_disparity(d, cv::Mat(3, 4, CV_8U, cv::Scalar(1)), 1.0).ok());
  EXPECT_FALSE(score_disparity(d, cv::Mat(2, 4, CV_8U, cv::Scalar(0)), 1.0).ok());
}

TEST(AloeQuality, NoWorseThanOpenCvSgbmSampleDefaultsAtAHigherDensity) {
  if (const std::string m =
          testing::missing_opencv_doc_files({"aloeL.jpg", "aloeR.jpg", "aloeGT.png"});
      !m.empty())
    GTEST_SKIP() << m;
  const std::string dir = std::string(testing::opencv_doc_data_dir()) + "/";
  auto lf = read_image(dir + "aloeL.jpg", ImageColor::Bgr);
  auto rf = read_image(dir + "aloeR.jpg", ImageColor::Bgr);
  auto gf = read_image(dir + "aloeGT.png", ImageColor::GrayKeepDepth);
  ASSERT_TRUE(lf && rf && gf);
  const cv::Mat &l = lf->image, &r = rf->image, &gt = gf->image;
  const int num = disparities_for_ground_truth(gt, 1.0);
  EXPECT_EQ(num, 224);  // ground truth up to 211 px
  StereoParams params;  // the mission's matcher settings, Aloe's disparity range
  params.min_disparity_px = 0;
  params.num_disparities = num;
  params.max_depth_m = 1e9;
  auto nadir_disp = nadir_rectified_disparity(l, r, params);
  ASSERT_TRUE(nadir_disp.ok()) << nadir_disp.error().message;
  auto nadir = score_disparity(*nadir_disp, gt, 1.0);
  auto opencv = score_disparity(opencv_sample_sgbm_disparity(l, r, num), gt, 1.0);
  ASSERT_TRUE(nadir.ok() && opencv.ok());
  RecordProperty("nadir_bad2", std::to_string(nadir->bad2));
  RecordProperty("nadir_density", std::to_string(nadir->density));
  RecordProperty("opencv_bad2", std::to_string(opencv->bad2));
  RecordProperty("opencv_density", std::to_string(opencv->density));
  // OpenCV's sample, measured: bad2 2.83 %, density 72.6 %.
  EXPECT_NEAR(opencv->bad2, 0.0283, 0.002);
  EXPECT_NEAR(opencv->density, 0.726, 0.005);
  // Must reach: bad2 no worse, density at least as high.
  EXPECT_LE(nadir->bad2, opencv->bad2);
  EXPECT_GE(nadir->density, opencv->density);
  EXPECT_LT(nadir->mae_px, opencv->mae_px);
}

class StereoEvalCli : public testing::CliTest {};

TEST_F(StereoEvalCli, PrintsBothMatchersScoresAsTheIssueSpecifies) {
  // A synthetic rectified pair: a textured plane 48 px of disparity away.
  const testing::Texture texture(640 + 160, 480 + 16, 5);
  const testing::StereoPair pair =
      testing::render_layers(640, 480, {testing::textured_plane(1000, 0.1, 100.0 / 48, &texture)});
  cv::Mat gt(480, 640, CV_8U, cv::Scalar(4 * 48));  // --gt-scale 4
  ASSERT_TRUE(write_png((dir_ / "l.png").string(), pair.left).ok());
  ASSERT_TRUE(write_png((dir_ / "r.png").string(), pair.right).ok());
  ASSERT_TRUE(write_png((dir_ / "gt.png").string(), gt).ok());
  const std::string d = dir_.string() + "/";
  const testing::CliRun run1 = run("stereo-eval " + d + "l.png " + d + "r.png --gt " + d +
                                   "gt.png --gt-scale 4 --json " + d + "scores.json");
  ASSERT_EQ(run1.status, 0) << run1.err;
  EXPECT_EQ(run1.err, "");
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(dir_ / "scores.json"));
  ASSERT_EQ(j.size(), 2u) << j.dump();
  for (const char* matcher : {"nadir", "opencv_sgbm"}) {
    ASSERT_TRUE(j.contains(matcher)) << run1.out;
    EXPECT_EQ(j[matcher].size(), 4u);
    for (const char* key : {"bad1", "bad2", "mae_px", "density"})
      EXPECT_TRUE(j[matcher].contains(key)) << matcher << "." << key;
  }
  EXPECT_LT(j["nadir"]["bad2"].get<double>(), 0.01);
  EXPECT_GT(j["nadir"]["density"].get<double>(), j["opencv_sgbm"]["density"].get<double>());
  EXPECT_NE(run1.out.find("OpenCV StereoSGBM, sample defaults"), std::string::npos) << run1.out;

  // A 16-bit ground truth keeps its sub-pixel values: 48.25 px at scale 256.
  ASSERT_TRUE(write_png(d + "gt16.png", cv::Mat(480, 640, CV_16U, cv::Scalar(48 * 256 + 64))).ok());
  const testing::CliRun wide = run("stereo-eval " + d + "l.png " + d + "r.png --gt " + d +
                                   "gt16.png --gt-scale 256 --json -");
  ASSERT_EQ(wide.status, 0) << wide.err;
  const nlohmann::json w = nlohmann::json::parse(wide.out);
  EXPECT_NEAR(w["nadir"]["mae_px"].get<double>(), j["nadir"]["mae_px"].get<double>(), 0.3);
  EXPECT_LT(w["nadir"]["bad2"].get<double>(), 0.01);

  // Bad input: one line naming the file.
  const testing::CliRun bad =
      run("stereo-eval " + d + "l.png " + d + "missing.png --gt " + d + "gt.png");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("missing.png: cannot open: No such file"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.out, "");
  ASSERT_TRUE(write_png((dir_ / "small.png").string(), cv::Mat(10, 10, CV_8U, cv::Scalar(1))).ok());
  const testing::CliRun size =
      run("stereo-eval " + d + "l.png " + d + "r.png --gt " + d + "small.png");
  EXPECT_EQ(size.status, 2);
  EXPECT_NE(size.err.find("small.png: ground truth is 10x10"), std::string::npos) << size.err;
}

TEST_F(StereoEvalCli, ExperimentStereoScoresTheBandAgainstTheSimulatorsTruth) {
  // One simulated capture of each set, every 8th pixel, no Aloe.
  const testing::CliRun r =
      run("experiment-stereo --scenes mission_default --seeds 1 --held-out 2 --step 8 --settings "
          "before,chosen --aloe " +
          dir_.string() + " --json " + (dir_ / "stereo.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(dir_ / "stereo.json"));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["setting"], "before");
  EXPECT_EQ(j[1]["setting"], "chosen");
  for (const char* set : {"tuning", "held_out"}) {
    const nlohmann::json& before = j[0][set];
    const nlohmann::json& chosen = j[1][set];
    // Before: the band has no point; now the ground both cameras see has
    // points almost everywhere, the band included, without more blunders.
    EXPECT_EQ(before["band_density"].get<double>(), 0.0) << set;
    EXPECT_GT(chosen["ground_matchable_density"].get<double>(), 0.97) << set;
    EXPECT_GT(chosen["band_matchable_density"].get<double>(), 0.95) << set;
    EXPECT_GT(chosen["ground_density"].get<double>(), before["ground_density"].get<double>() + 0.15)
        << set;
    // Measured: 0.6 / 1.0 % against 1.2 / 1.7 % before.
    EXPECT_LT(chosen["ground_gross"].get<double>(), before["ground_gross"].get<double>()) << set;
    EXPECT_GT(chosen["band_cable_recall"].get<double>(), 0.3) << set;
  }
  EXPECT_NE(r.out.find("Aloe not measured: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("install opencv-doc"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace nadir
