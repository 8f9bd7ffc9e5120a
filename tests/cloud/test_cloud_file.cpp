// Whole-file load/save: format detection by content, extension-based save,
// errors that name the path, and the fuzz seed corpus staying valid.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "engine/cloud/cloud_file.h"
#include "engine/cloud/ply_format.h"
#include "engine/cloud/thesis_format.h"
#include "tests/cloud/cloud_test_util.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

namespace fs = std::filesystem;
using test_util::fails_with;

class CloudFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nadir_cloud_file_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    testing::SyntheticScene s;
    s.width = 32;
    s.height = 24;
    s.hole_fraction = 0.15;
    s.hole_blob_px = 2;
    cloud_ = testing::make_synthetic_cloud(s);
    cloud_.time = "1700000000";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  static void write(const std::string& p, std::string_view bytes) {
    std::ofstream(p, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
  }

  fs::path dir_;
  PointCloud cloud_;
};

TEST(CloudFormat, Names) {
  EXPECT_EQ(cloud_format_name(CloudFormat::Thesis), "thesis-ppm");
  EXPECT_EQ(cloud_format_name(CloudFormat::Ply), "ply");
}

TEST(CloudFormat, DetectsByContent) {
  EXPECT_EQ(detect_cloud_format("P6\n#time= 1\n"), CloudFormat::Thesis);
  EXPECT_EQ(detect_cloud_format("ply\nformat ascii 1.0\n"), CloudFormat::Ply);
  EXPECT_EQ(detect_cloud_format("ply\r\nformat ascii 1.0\r\n"), CloudFormat::Ply);
  EXPECT_EQ(detect_cloud_format(""), std::nullopt);
  EXPECT_EQ(detect_cloud_format("P6"), std::nullopt);
  EXPECT_EQ(detect_cloud_format("P60\n"), std::nullopt);
  EXPECT_EQ(detect_cloud_format("P3\n"), std::nullopt);
  EXPECT_EQ(detect_cloud_format("plyx\n"), std::nullopt);
  EXPECT_EQ(detect_cloud_format("\x89PNG\r\n"), std::nullopt);
}

TEST_F(CloudFile, SavesAndLoadsEveryFormat) {
  struct Case {
    std::string name;
    bool ply_ascii;
    CloudFormat format;
  };
  for (const Case& c :
       {Case{"a.ppm", false, CloudFormat::Thesis}, Case{"b.ply", false, CloudFormat::Ply},
        Case{"c.ply", true, CloudFormat::Ply}, Case{"D.PLY", false, CloudFormat::Ply}}) {
    ASSERT_TRUE(save_cloud(path(c.name), cloud_, c.ply_ascii).ok()) << c.name;
    const auto loaded = load_cloud(path(c.name));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->format, c.format) << c.name;
    EXPECT_TRUE(test_util::same_points(cloud_, loaded->cloud)) << c.name;
    EXPECT_EQ(loaded->cloud.time, cloud_.time);
    EXPECT_EQ(loaded->cloud.width, 32);
    EXPECT_EQ(loaded->cloud.height, 24);
  }
  // The PLY writer asked for was binary or ASCII as requested.
  std::ifstream in(path("c.ply"));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "format ascii 1.0");
}

// A full-size cloud's file (7 MB binary, 16 MB thesis) is read into a huge-page
// buffer, not the heap: the same points come back.
TEST_F(CloudFile, LoadsAFullSizeCloudReadIntoHugePages) {
  testing::SyntheticScene s;
  s.hole_fraction = 0.1;
  const PointCloud full = testing::make_synthetic_cloud(s);
  for (const std::string name : {"full.ply", "full.ppm"}) {
    ASSERT_TRUE(save_cloud(path(name), full).ok());
    const auto loaded = load_cloud(path(name));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_TRUE(test_util::same_points(full, loaded->cloud)) << name;
  }
}

TEST_F(CloudFile, DetectionIgnoresTheFileName) {
  write(path("actually_ply.ppm"), format_ply_cloud(cloud_, PlyEncoding::Ascii));
  const auto loaded = load_cloud(path("actually_ply.ppm"));
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->format, CloudFormat::Ply);
}

TEST_F(CloudFile, LoadErrorsNameThePath) {
  EXPECT_TRUE(fails_with(load_cloud(path("missing.ppm")), {path("missing.ppm") + ": "}));
  write(path("empty.ppm"), "");
  EXPECT_TRUE(fails_with(load_cloud(path("empty.ppm")), {path("empty.ppm") + ": empty file"}));
  write(path("picture.ppm"), "P3\n2 2\n255\n");
  EXPECT_TRUE(fails_with(load_cloud(path("picture.ppm")),
                         {path("picture.ppm") + ": not a point cloud file", "'P3'"}));
  std::string broken = format_thesis_cloud(cloud_);
  broken.resize(broken.size() - 1);
  write(path("broken.ppm"), broken);
  EXPECT_TRUE(fails_with(load_cloud(path("broken.ppm")),
                         {path("broken.ppm") + ": byte offset ", "image truncated"}));
}

TEST_F(CloudFile, SaveRefusesWhatCouldNotBeReadBack) {
  EXPECT_TRUE(
      fails_with(save_cloud(path("x.xyz"), cloud_), {"x.xyz: unknown cloud file extension"}));
  PointCloud bad = cloud_;
  bad.points[3].row = bad.points[0].row;
  bad.points[3].col = bad.points[0].col;
  EXPECT_TRUE(fails_with(save_cloud(path("dup.ppm"), bad), {"dup.ppm: ", "already has point 1"}));
  EXPECT_FALSE(fs::exists(path("dup.ppm")));
  bad = cloud_;
  bad.time = "two words";
  EXPECT_TRUE(fails_with(save_cloud(path("t.ply"), bad), {"t.ply: ", "not a single token"}));
  bad = cloud_;
  bad.width = 20001;
  EXPECT_TRUE(
      fails_with(save_cloud(path("w.ply"), bad), {"w.ply: ", "outside the supported limits"}));
  EXPECT_TRUE(fails_with(save_cloud(path("no_such_dir/c.ppm"), cloud_), {"no_such_dir/c.ppm"}));
}

TEST(FuzzSeeds, AreValidClouds) {
  // The seed corpus must parse, or the fuzzers start from rejected inputs.
  const fs::path seeds = fs::path(NADIR_SOURCE_DIR) / "tests/fuzz/seeds";
  int count = 0;
  for (const char* target : {"fuzz_thesis_reader", "fuzz_ply_reader"}) {
    for (const auto& entry : fs::directory_iterator(seeds / target)) {
      const auto loaded = load_cloud(entry.path().string());
      EXPECT_TRUE(loaded.ok()) << loaded.error().message;
      if (loaded.ok()) {
        EXPECT_EQ(loaded->format, std::string(target) == "fuzz_ply_reader" ? CloudFormat::Ply
                                                                           : CloudFormat::Thesis);
      }
      ++count;
    }
  }
  EXPECT_GE(count, 6);
}

}  // namespace
}  // namespace nadir
