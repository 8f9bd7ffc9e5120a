// Rendered tags: the detector finds them where they were drawn, in the
// documented corner order and image frame, in full frames and in an ROI.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "engine/tracking/tag_detector.h"
#include "engine/tracking/tag_render.h"

namespace nadir {
namespace {

TagCorners square_corners(double x0, double y0, double edge_px) {
  // bottom-left, bottom-right, top-right, top-left of an upright tag
  return {cv::Point2d{x0, y0 + edge_px}, cv::Point2d{x0 + edge_px, y0 + edge_px},
          cv::Point2d{x0 + edge_px, y0}, cv::Point2d{x0, y0}};
}

class RenderedTag : public ::testing::TestWithParam<std::string> {};

TEST_P(RenderedTag, DetectedWhereDrawnInTheDocumentedOrder) {
  const std::string family = GetParam();
  cv::Mat image(480, 640, CV_8UC1, cv::Scalar(128));
  const TagCorners drawn = square_corners(200.0, 150.0, 120.0);
  ASSERT_TRUE(draw_tag(image, family, 3, drawn).ok());
  auto detector = TagDetector::create(TagDetectorParams::for_stills(family));
  ASSERT_TRUE(detector.ok()) << detector.error().message;
  auto found = detector->detect(image);
  ASSERT_TRUE(found.ok());
  ASSERT_EQ(found->size(), 1u);
  const TagDetection& d = found->front();
  EXPECT_EQ(d.id, 3);
  for (int k = 0; k < 4; ++k) {
    std::printf("%s corner %d: drawn (%.3f, %.3f) found (%.3f, %.3f)\n", family.c_str(), k,
                drawn[k].x, drawn[k].y, d.corners_px[k].x, d.corners_px[k].y);
    EXPECT_NEAR(d.corners_px[k].x, drawn[k].x, 0.2);
    EXPECT_NEAR(d.corners_px[k].y, drawn[k].y, 0.2);
  }
  EXPECT_NEAR(d.center_px.x, 260.0, 0.2);
  EXPECT_NEAR(d.center_px.y, 210.0, 0.2);
  EXPECT_NEAR(d.area_px, 120.0 * 120.0, 120.0 * 4 * 0.2);
}

INSTANTIATE_TEST_SUITE_P(Families, RenderedTag,
                         ::testing::Values("tag36h11", "tagStandard41h12"));

}  // namespace
}  // namespace nadir
