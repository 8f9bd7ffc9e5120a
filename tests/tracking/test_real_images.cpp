// The AprilTag library's own real test photos: Nadir's still-image defaults
// find every expected tag36h11 detection with corners within 1 px.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "engine/common/stopwatch.h"
#include "engine/image/image_io.h"
#include "engine/tracking/tag_detector.h"
#include "tests/tracking/shared_data.h"

namespace nadir {
namespace {

struct Expected_ {
  int id;
  TagCorners corners;
  cv::Point2d center() const {
    cv::Point2d c;
    for (const cv::Point2d& p : corners) c += p * 0.25;
    return c;
  }
};

// "id, (x0 y0), (x1 y1), (x2 y2), (x3 y3)" per line.
std::vector<Expected_> read_expected(const std::string& path) {
  std::vector<Expected_> out;
  std::ifstream in(path);
  std::string line;
  const std::regex number(R"([-+]?[0-9]*\.?[0-9]+)");
  while (std::getline(in, line)) {
    std::vector<double> v;
    for (auto it = std::sregex_iterator(line.begin(), line.end(), number);
         it != std::sregex_iterator(); ++it)
      v.push_back(std::stod(it->str()));
    if (v.size() != 9) continue;
    Expected_ e{static_cast<int>(v[0]), {}};
    for (int k = 0; k < 4; ++k) e.corners[k] = {v[1 + 2 * k], v[2 + 2 * k]};
    out.push_back(e);
  }
  return out;
}

struct Score {
  int expected = 0, matched = 0, within_1px = 0, detected = 0;
  double corner_error_sum_px = 0.0, max_corner_error_px = 0.0, time_ms = 0.0;
};

Score score_image(TagDetector& detector, const std::string& stem, int repeats) {
  Score s;
  auto decoded = read_image(stem + ".jpg", ImageColor::Gray);
  EXPECT_TRUE(decoded.ok()) << (decoded ? stem : decoded.error().message);
  const cv::Mat image = decoded ? decoded->image : cv::Mat();
  const std::vector<Expected_> expected = read_expected(stem + ".txt");
  EXPECT_FALSE(expected.empty()) << stem;
  std::vector<TagDetection> found;
  Stopwatch clock;
  for (int r = 0; r < repeats; ++r) {
    auto result = detector.detect(image);
    EXPECT_TRUE(result.ok());
    if (result.ok()) found = *result;
  }
  s.time_ms = clock.elapsed_ms() / repeats;
  s.expected = static_cast<int>(expected.size());
  s.detected = static_cast<int>(found.size());
  std::vector<bool> used(found.size(), false);
  for (const Expected_& e : expected) {
    // Same id, nearest centre not already taken.
    int best = -1;
    double best_d = 1e18;
    for (std::size_t i = 0; i < found.size(); ++i) {
      if (used[i] || found[i].id != e.id) continue;
      const double d = cv::norm(found[i].center_px - e.center());
      if (d < best_d) best_d = d, best = static_cast<int>(i);
    }
    if (best < 0 || best_d > 5.0) continue;
    used[best] = true;
    ++s.matched;
    double worst = 0.0;
    for (int k = 0; k < 4; ++k) {
      const double err = cv::norm(found[best].corners_px[k] - e.corners[k]);
      s.corner_error_sum_px += err;
      worst = std::max(worst, err);
    }
    s.max_corner_error_px = std::max(s.max_corner_error_px, worst);
    if (worst <= 1.0) ++s.within_1px;
  }
  return s;
}

const char* kPhotos[] = {"33369213973_9d9bb4cc96_c", "34085369442_304b6bafd9_c",
                         "34139872896_defdb2f8d9_c"};

Score run_all(const TagDetectorParams& params, const char* label, int repeats) {
  const std::string dir = testing::shared_data_dir() + "/apriltag-swarmathon/";
  auto detector = TagDetector::create(params);
  EXPECT_TRUE(detector.ok());
  Score total;
  for (const char* photo : kPhotos) {
    const Score s = score_image(*detector, dir + photo, repeats);
    std::printf(
        "[%s] %s: expected %d, detected %d, matched %d, corners within 1 px %d, mean corner "
        "error %.3f px, max %.3f px, %.1f ms/frame\n",
        label, photo, s.expected, s.detected, s.matched, s.within_1px,
        s.matched ? s.corner_error_sum_px / (4 * s.matched) : 0.0, s.max_corner_error_px,
        s.time_ms);
    total.expected += s.expected, total.matched += s.matched, total.within_1px += s.within_1px;
    total.detected += s.detected, total.corner_error_sum_px += s.corner_error_sum_px;
    total.max_corner_error_px = std::max(total.max_corner_error_px, s.max_corner_error_px);
    total.time_ms += s.time_ms / 3.0;
  }
  std::printf(
      "[%s] all: recall %d/%d = %.3f, within 1 px %d, mean corner error %.3f px, max %.3f px, "
      "%.1f ms/frame (799x533)\n",
      label, total.matched, total.expected, double(total.matched) / total.expected,
      total.within_1px, total.corner_error_sum_px / (4 * std::max(1, total.matched)),
      total.max_corner_error_px, total.time_ms);
  return total;
}

class RealImages : public ::testing::Test {
 protected:
  void SetUp() override {
    if (testing::shared_data_dir().empty())
      GTEST_SKIP() << "shared data not found (set NADIR_SHARED_DIR)";
  }
};

TEST_F(RealImages, StillDefaultsFindEveryExpectedTagWithin1Px) {
  const Score s = run_all(TagDetectorParams::for_stills("tag36h11"), "stills", 3);
  EXPECT_EQ(s.matched, s.expected);
  EXPECT_EQ(s.within_1px, s.expected);
}

// For the record: the same photos with the video defaults (decimation 2,
// refined edges) and the library's defaults; recall only reported.
TEST_F(RealImages, VideoAndLibraryDefaultsForComparison) {
  TagDetectorParams video;
  video.family = "tag36h11";
  const Score v = run_all(video, "video-defaults", 3);
  const Score l = run_all(TagDetectorParams::library_defaults("tag36h11"), "library-defaults", 3);
  TagDetectorParams refined = TagDetectorParams::for_stills("tag36h11");
  refined.refine_edges = true;
  const Score r = run_all(refined, "stills+refine_edges", 1);
  EXPECT_GT(v.matched, 0);
  EXPECT_GT(l.matched, 0);
  EXPECT_GT(r.matched, 0);
}

}  // namespace
}  // namespace nadir
