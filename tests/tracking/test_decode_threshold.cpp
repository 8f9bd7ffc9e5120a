// The experiment behind the default family: the smallest rendered tag (with
// blur and noise) each family still decodes, in pixels across the detection
// edge and across the whole printed tag.
#include <gtest/gtest.h>

#include <cstdio>

#include "engine/tracking/tag_detector.h"
#include "engine/tracking/tag_family.h"
#include "tests/tracking/synthetic_tag_frame.h"

namespace nadir {
namespace {

constexpr int kTrials = 8;

// Fraction of trials decoded with the right id at this detection edge.
double decode_rate(TagDetector& detector, const std::string& family, double edge_px,
                   const testing::FrameNoise& noise, uint64_t seed) {
  cv::RNG rng(seed);
  int ok = 0;
  for (int t = 0; t < kTrials; ++t) {
    const cv::Point2d centre(60.0 + rng.uniform(0.0, 1.0), 60.0 + rng.uniform(0.0, 1.0));
    const TagCorners c = testing::square_tag_corners(centre, edge_px, rng.uniform(0.0, 90.0));
    const cv::Mat frame = testing::tag_frame({120, 120}, family, 7, c, noise, seed * 131 + t);
    auto found = detector.detect(frame);
    if (found.ok() && !found->empty() && found->front().id == 7) ++ok;
  }
  return double(ok) / kTrials;
}

// Smallest detection edge (0.5 px steps, from 30 px down) decoded in at
// least 90% of the trials at it and at every size above it.
double min_decodable_edge_px(TagDetector& detector, const std::string& family,
                             const testing::FrameNoise& noise = {}) {
  double smallest = -1.0;
  for (double edge = 26.0; edge >= 3.0; edge -= 1.0) {
    if (decode_rate(detector, family, edge, noise, static_cast<uint64_t>(edge * 10)) < 0.9) break;
    smallest = edge;
  }
  return smallest;
}

// Detectors with one thread: the frames are tiny, thread start-up dominates.
TagDetector make_detector(const std::string& family, float decimate) {
  TagDetectorParams p = decimate > 1 ? TagDetectorParams{} : TagDetectorParams::for_stills(family);
  p.family = family;
  p.threads = 1;
  return std::move(TagDetector::create(p).value());
}

TEST(DecodeThreshold, DefaultFamilyDecodesTheSmallestPrintedTag) {
  struct Row {
    std::string family;
    double edge_d1, edge_d2;
    TagFamilyInfo info;
  };
  std::vector<Row> rows;
  for (const std::string family : {"tag36h11", "tagStandard41h12"}) {
    auto info = tag_family_info(family);
    ASSERT_TRUE(info.ok());
    TagDetector d1 = make_detector(family, 1.0f);
    TagDetector d2 = make_detector(family, 2.0f);
    rows.push_back(
        {family, min_decodable_edge_px(d1, family), min_decodable_edge_px(d2, family), *info});
  }
  std::printf("blur 0.6 px, noise 3 grey levels, 90%% of %d trials at every size above\n", kTrials);
  std::printf("family            decimate  detection edge px  px/cell  whole tag px (cells)\n");
  for (const Row& r : rows) {
    for (int dec : {1, 2}) {
      const double edge = dec == 1 ? r.edge_d1 : r.edge_d2;
      const double cell = edge / r.info.border_width_cells;
      std::printf("%-17s %8d  %17.1f  %7.2f  %6.1f (%d)\n", r.family.c_str(), dec, edge, cell,
                  cell * r.info.total_width_cells, r.info.total_width_cells);
    }
  }
  ASSERT_GT(rows[0].edge_d1, 0);
  ASSERT_GT(rows[1].edge_d1, 0);
  // tagStandard41h12 decodes at a smaller detection edge, but its detection
  // square is only 5 of its 9 cells: for the same printed tag on the robot,
  // tag36h11 (8 of 10 cells, white ring included) decodes at a smaller whole
  // tag, hence farther away. That is the default.
  const auto whole = [](const Row& r) {
    return r.edge_d1 / r.info.border_width_cells * r.info.total_width_cells;
  };
  EXPECT_LE(rows[1].edge_d1, rows[0].edge_d1);
  EXPECT_LT(whole(rows[0]), whole(rows[1]));
  EXPECT_EQ(TagDetectorParams{}.family, "tag36h11");
  EXPECT_NEAR(rows[0].edge_d1, kMinDecodeDetectionEdgePx, 1.0);
}

}  // namespace
}  // namespace nadir

namespace nadir {
namespace {
// The experiment over blur (run with --gtest_also_run_disabled_tests): where
// the ranking of the families flips.
TEST(DecodeThreshold, DISABLED_BlurSweep) {
  for (double blur : {0.3, 0.6, 1.0, 1.5, 2.0}) {
    for (const std::string family : {"tag36h11", "tagStandard41h12"}) {
      TagDetector d1 = make_detector(family, 1.0f);
      auto info = tag_family_info(family);
      const double e = min_decodable_edge_px(d1, family, {blur, 3.0});
      std::printf("blur %.1f px  %-17s detection edge %4.0f px  whole tag %5.1f px\n", blur,
                  family.c_str(), e, e / info->border_width_cells * info->total_width_cells);
    }
  }
}
}  // namespace
}  // namespace nadir
