// nadir-cli analyze and compare as a user runs them: files in, JSON and an
// overlay out, one clear line and exit status 2 on bad input.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/cloud/cloud_file.h"
#include "engine/image/image_io.h"
#include "tests/support/cli_test.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;

class CliTest : public testing::CliTest {
 protected:
  std::string write_cloud(const std::string& name, const nadir::testing::SyntheticScene& scene) {
    const std::string path = (dir_ / name).string();
    EXPECT_TRUE(save_cloud(path, nadir::testing::make_synthetic_cloud(scene)).ok());
    return path;
  }

  static nadir::testing::SyntheticScene scene_with_cable(double orientation_deg, bool invisible) {
    nadir::testing::SyntheticScene s;
    s.altitude_m = 1.8;
    s.hole_fraction = 0.1;
    s.cables.push_back({.center_x_m = 0.1,
                        .orientation_deg = orientation_deg,
                        .height_m = 0.7,
                        .invisible = invisible});
    return s;
  }
};

TEST_F(CliTest, AnalyzeWritesTheDocumentedJsonAndAnOverlay) {
  const std::string cloud = write_cloud("cable.ppm", scene_with_cable(90, false));
  const fs::path overlay = dir_ / "overlay.png";
  const CliRun r = run("analyze " + cloud + " --json - --overlay " + overlay.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["input"]["format"], "thesis-ppm");
  EXPECT_EQ(j["input"]["width"], 640);
  EXPECT_EQ(j["grid"]["rows"], 30);
  EXPECT_EQ(j["cells"].size(), 900u);
  for (const char* key : {"row", "col", "points", "valid", "slope_deg", "neighbor_angle_deg",
                          "acceptable", "region", "area_m2", "safe"})
    EXPECT_TRUE(j["cells"][0].contains(key)) << key;
  ASSERT_EQ(j["cables"].size(), 1u);
  EXPECT_NEAR(j["cables"][0]["orientation_deg"].get<double>(), 90, 3);
  EXPECT_EQ(j["cables"][0]["class"], "primary");
  EXPECT_TRUE(j["site"]["found"].get<bool>());
  EXPECT_GT(j["largest_region"]["area_m2"].get<double>(), 0.5);
  for (const char* key : {"load", "planes", "traversability", "cables", "total"})
    EXPECT_TRUE(j["timings_ms"].contains(key)) << key;
  EXPECT_TRUE(r.err.empty()) << "stdout is the JSON's, stderr is for errors: " << r.err;
  const CliRun human = run("analyze " + cloud);
  ASSERT_EQ(human.status, 0) << human.err;
  EXPECT_NE(human.out.find("cable (primary)"), std::string::npos) << "human summary on stdout";

  auto decoded = read_image(overlay.string(), ImageColor::Bgr);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  const cv::Mat& image = decoded->image;
  int red = 0;
  for (int i = 0; i < image.rows; ++i)
    for (int k = 0; k < image.cols; ++k) {
      const cv::Vec3b p = image.at<cv::Vec3b>(i, k);
      red += p[2] == 255 && p[1] == 0 && p[0] == 0;
    }
  EXPECT_GT(red, 500) << "cable pixels drawn in red";
}

TEST_F(CliTest, BadInputIsOneClearLineAndExitTwo) {
  CliRun r = run("analyze " + (dir_ / "missing.ppm").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.ppm"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  { std::ofstream(dir_ / "garbage.ppm") << "P6\n#time= 1\n#pointcount= 3\n# 1 2 3\n"; }
  r = run("analyze " + (dir_ / "garbage.ppm").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("line 3: point count 3"), std::string::npos) << r.err;

  const std::string cloud = write_cloud("flat.ply", nadir::testing::SyntheticScene{});
  { std::ofstream(dir_ / "p.json") << R"({"terrain": {"grid_rowz": 10}})"; }
  r = run("analyze " + cloud + " --params " + (dir_ / "p.json").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("terrain.grid_rowz: unknown parameter"), std::string::npos) << r.err;

  r = run("analyze " + cloud + " --json /nonexistent-dir/out.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir/out.json"), std::string::npos) << r.err;

  r = run("");
  EXPECT_EQ(r.status, 2);
}

TEST_F(CliTest, ParametersFromJsonChangeTheAnalysis) {
  const std::string cloud = write_cloud("flat.ply", nadir::testing::SyntheticScene{});
  { std::ofstream(dir_ / "p.json") << R"({"terrain": {"grid_rows": 10, "grid_cols": 12}})"; }
  const CliRun r = run("analyze " + cloud + " --json - --params " + (dir_ / "p.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["cells"].size(), 120u);
  EXPECT_EQ(j["params"]["terrain"]["grid_rows"], 10);
  EXPECT_EQ(j["input"]["format"], "ply");
}

TEST_F(CliTest, CompareReportsTheCableHiddenInTheFirstView) {
  // View 1: the cable lies along the baseline and stereo missed it; after a
  // 45 deg rotation it is seen at 135 deg.
  const std::string first = write_cloud("first.ppm", scene_with_cable(0, true));
  const std::string second = write_cloud("second.ppm", scene_with_cable(135, false));
  const CliRun r = run("compare " + first + " " + second + " --rotation-deg -45 --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["first"]["cables"].empty());
  ASSERT_EQ(j["second"]["cables"].size(), 1u);
  ASSERT_EQ(j["hidden"].size(), 1u);
  EXPECT_EQ(j["hidden"][0]["view"], 2);
  EXPECT_NEAR(j["hidden"][0]["expected_orientation_deg"].get<double>(), 0, 3);
  const CliRun human = run("compare " + first + " " + second + " --rotation-deg -45");
  EXPECT_NE(human.out.find("HIDDEN CABLE"), std::string::npos) << human.out;
}

}  // namespace
}  // namespace nadir
