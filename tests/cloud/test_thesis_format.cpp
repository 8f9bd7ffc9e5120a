// The thesis PPM cloud format: exact round trips, the thesis' field order,
// and one test per malformation the strict reader must reject.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "engine/cloud/thesis_format.h"
#include "tests/cloud/cloud_test_util.h"
#include "tests/support/synthetic_cloud.h"

namespace nadir {
namespace {

using test_util::fails_with;

PointCloud small_cloud_with_holes() {
  testing::SyntheticScene s;
  s.width = 40;
  s.height = 30;
  s.hole_fraction = 0.2;
  s.hole_blob_px = 3;
  s.z_noise_m = 0.01;
  PointCloud c = testing::make_synthetic_cloud(s);
  c.time = "1262304000";
  return c;
}

// A 4 x 3 file with the given point lines; the count line says `declared`
// (default: the number of lines).
std::string thesis_file(const std::vector<std::string>& point_lines, std::string size = "4 3",
                        std::size_t image_bytes = 36, long declared = -1) {
  std::string s = "P6\n#time= 1234\n#pointcount= " +
                  std::to_string(declared < 0 ? long(point_lines.size()) : declared) + "\n";
  for (const std::string& l : point_lines) s += l + "\n";
  s += size + "\n255\n" + std::string(image_bytes, '\x7f');
  return s;
}

// The first line is long enough that a missing second one is not already
// caught by the "count cannot fit in the bytes left" check.
const std::vector<std::string> kTwoPoints = {"# 0.5000000000 -0.2500000000 1.5 10 20 30 1 2 48",
                                             "# 0.1 0.2 1.4 40 50 60 2 3 47.5"};

TEST(ThesisFormat, RoundTripIsExactWithHoles) {
  const PointCloud cloud = small_cloud_with_holes();
  ASSERT_LT(cloud.points.size(), 40u * 30u);  // there are holes
  const auto back = parse_thesis_cloud(format_thesis_cloud(cloud), "mem.ppm");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(test_util::same_points(cloud, *back));
  EXPECT_EQ(back->width, 40);
  EXPECT_EQ(back->height, 30);
  EXPECT_EQ(back->time, "1262304000");
  EXPECT_EQ(back->image.width, 40);
  EXPECT_EQ(back->image.height, 30);
  EXPECT_EQ(back->image.rgb, cloud.image.rgb);  // the stored image, not the point colours
}

TEST(ThesisFormat, DenseVgaCloudRoundTrips) {
  const PointCloud cloud = testing::make_synthetic_cloud({});
  const auto back = parse_thesis_cloud(format_thesis_cloud(cloud), "vga.ppm");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(test_util::same_points(cloud, *back));
  EXPECT_EQ(back->image.rgb, cloud.image.rgb);
}

TEST(ThesisFormat, FloatsRoundTripBitExactly) {
  PointCloud cloud;
  cloud.width = 256;
  cloud.height = 64;
  cloud.time = "t";
  std::vector<float> values = {0.0f,
                               -0.0f,
                               0.1f,
                               -1.5e-7f,
                               std::numeric_limits<float>::denorm_min(),
                               std::numeric_limits<float>::min(),
                               std::numeric_limits<float>::max(),
                               -std::numeric_limits<float>::max(),
                               16777217.0f,
                               3.14159265f};
  std::mt19937 rng(7);
  while (values.size() < 256 * 64) {  // random bit patterns, finite ones only
    const float f = std::bit_cast<float>(std::uint32_t(rng()));
    if (std::isfinite(f)) values.push_back(f);
  }
  for (std::size_t k = 0; k < values.size(); ++k) {
    CloudPoint p;
    p.x_m = values[k];
    p.y_m = values[(k + 1) % values.size()];
    p.z_m = values[(k + 2) % values.size()];
    p.disparity_px = values[(k + 3) % values.size()];
    p.row = std::uint16_t(k / 256);
    p.col = std::uint16_t(k % 256);
    cloud.points.push_back(p);
  }
  const auto back = parse_thesis_cloud(format_thesis_cloud(cloud), "floats.ppm");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(test_util::same_points(cloud, *back));
}

TEST(ThesisFormat, FieldOrderIsTheThesisOperatorOrder) {
  // operator<< writes x y z r g b i j d; Cloud::Open reads the same order.
  const auto c = parse_thesis_cloud(thesis_file({"# 1.5 -2 3 10 20 30 2 3 40"}), "a.ppm");
  ASSERT_TRUE(c.ok()) << c.error().message;
  const CloudPoint& p = c->points.at(0);
  EXPECT_EQ(p.x_m, 1.5f);
  EXPECT_EQ(p.y_m, -2.0f);
  EXPECT_EQ(p.z_m, 3.0f);
  EXPECT_EQ(p.r, 10);
  EXPECT_EQ(p.g, 20);
  EXPECT_EQ(p.b, 30);
  EXPECT_EQ(p.row, 2);
  EXPECT_EQ(p.col, 3);
  EXPECT_EQ(p.disparity_px, 40.0f);
  EXPECT_EQ(c->time, "1234");
  EXPECT_EQ(c->width, 4);
  EXPECT_EQ(c->height, 3);
}

TEST(ThesisFormat, WriterEmitsExactlyTheThesisLayout) {
  PointCloud cloud;
  cloud.width = 2;
  cloud.height = 1;
  cloud.time = "1262304000";
  CloudPoint p;
  p.x_m = 0.25f;
  p.y_m = -1.0f;
  p.z_m = 1.5f;
  p.r = 1;
  p.g = 2;
  p.b = 3;
  p.row = 0;
  p.col = 1;
  p.disparity_px = 37;
  cloud.points.push_back(p);
  // No image: the writer stores the point colours, black elsewhere.
  const std::string expected =
      "P6\n#time= 1262304000\n#pointcount= 1\n# 0.25 -1 1.5 1 2 3 0 1 37\n2 1\n255\n" +
      std::string("\0\0\0\x01\x02\x03", 6);
  EXPECT_EQ(format_thesis_cloud(cloud), expected);
}

TEST(ThesisFormat, EmptyTimeIsWrittenAsZero) {
  PointCloud cloud;
  const auto back = parse_thesis_cloud(format_thesis_cloud(cloud), "e.ppm");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->time, "0");
  EXPECT_TRUE(back->points.empty());
}

TEST(ThesisFormat, ToleratesExtraBlanksBetweenNumbers) {
  const auto c = parse_thesis_cloud(thesis_file({"#  1\t2  3 4 5 6 0 0 7  "}), "a.ppm");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->points.at(0).disparity_px, 7.0f);
}

// --- malformations: each names the file, the place and the problem --------

TEST(ThesisFormatRejects, EmptyFile) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud("", "c.ppm"), {"c.ppm: ", "empty file"}));
}

TEST(ThesisFormatRejects, WrongMagic) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P3\n#time= 1\n", "c.ppm"),
                         {"c.ppm: line 1: ", "expected 'P6'", "found 'P3'"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6 \n", "c.ppm"), {"c.ppm: line 1: ", "'P6'"}));
}

TEST(ThesisFormatRejects, MissingOrBadTimeLine) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n", "c.ppm"), {"c.ppm: line 2: ", "#time="}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time= 1 2\n", "c.ppm"),
                         {"c.ppm: line 2: ", "one timestamp token"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time=\n", "c.ppm"), {"c.ppm: line 2: "}));
  // Found by fuzzing: a NUL inside the token would not survive a write.
  EXPECT_TRUE(fails_with(parse_thesis_cloud(std::string("P6\n#time= 0\0\0\n", 14), "c.ppm"),
                         {"c.ppm: line 2: ", "control characters"}));
}

TEST(ThesisFormatRejects, BadPointCountLine) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time= 1\n#pointcount= -3\n", "c.ppm"),
                         {"c.ppm: line 3: ", "non-negative integer", "'-3'"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time= 1\n#points= 3\n", "c.ppm"),
                         {"c.ppm: line 3: ", "#pointcount="}));
}

TEST(ThesisFormatRejects, TruncatedImage) {
  EXPECT_TRUE(
      fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "4 3", 20), "c.ppm"),
                 {"c.ppm: byte offset ", "image truncated", "expected 36 bytes", "found 20"}));
}

TEST(ThesisFormatRejects, TruncatedInThePoints) {
  const std::string full = thesis_file(kTwoPoints);
  const std::string cut = full.substr(0, full.find("# 0.1"));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(cut, "c.ppm"),
                         {"c.ppm: line 5: ", "expected point 2 of the 2", "end of file"}));
}

TEST(ThesisFormatRejects, FewerPointLinesThanDeclared) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "4 3", 36, 3), "c.ppm"),
                         {"c.ppm: line 6: ", "declares 3 points", "has 2 point lines", "'4 3'"}));
}

TEST(ThesisFormatRejects, MorePointLinesThanDeclared) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "4 3", 36, 1), "c.ppm"),
                         {"c.ppm: line 5: ", "more point lines than the 1 declared"}));
}

TEST(ThesisFormatRejects, NonNumericToken) {
  EXPECT_TRUE(
      fails_with(parse_thesis_cloud(thesis_file({"# 0.5 abc 1.5 10 20 30 1 2 48"}), "c.ppm"),
                 {"c.ppm: line 4: ", "expected a number for y (field 2), found 'abc'"}));
  EXPECT_TRUE(
      fails_with(parse_thesis_cloud(thesis_file({"# 0.5 1 1.5 10 20 30 1.5 2 48"}), "c.ppm"),
                 {"c.ppm: line 4: ", "expected an integer for i (field 7), found '1.5'"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 0.5 1 1.5x 10 20 30 1 2 48"}), "c.ppm"),
                         {"c.ppm: line 4: ", "z (field 3)", "'1.5x'"}));
}

TEST(ThesisFormatRejects, WrongNumberOfFields) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 0.5 1 1.5 10 20 30 1"}), "c.ppm"),
                         {"c.ppm: line 4: ", "expected 9 numbers (x y z r g b i j d), found 7"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 0.5 1 1.5 10 20 30 1 2 3 4"}), "c.ppm"),
                         {"c.ppm: line 4: ", "expected 9 numbers", "found 10"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"#0.5 1 1.5 10 20 30 1 2 3"}), "c.ppm"),
                         {"c.ppm: line 4: ", "expected a point line"}));
}

TEST(ThesisFormatRejects, NanAndInfinity) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# nan 1 1.5 10 20 30 1 2 48"}), "c.ppm"),
                         {"c.ppm: line 4: ", "x (field 1) is not finite: 'nan'"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 1 1 1.5 10 20 30 1 2 -inf"}), "c.ppm"),
                         {"c.ppm: line 4: ", "d (field 9) is not finite"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 1 1e60 1.5 10 20 30 1 2 4"}), "c.ppm"),
                         {"c.ppm: line 4: ", "y (field 2) is out of range"}));
}

TEST(ThesisFormatRejects, ColourOutsideByteRange) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 1 1 1.5 10 256 30 1 2 48"}), "c.ppm"),
                         {"c.ppm: line 4: ", "g (field 5) must be 0-255, found 256"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 1 1 1.5 -1 2 30 1 2 48"}), "c.ppm"),
                         {"c.ppm: line 4: ", "r (field 4) must be 0-255, found -1"}));
}

TEST(ThesisFormatRejects, PixelOutsideTheImage) {
  EXPECT_TRUE(fails_with(
      parse_thesis_cloud(thesis_file({kTwoPoints[0], "# 1 1 1 1 1 1 3 0 5"}), "c.ppm"),
      {"c.ppm: line 5: ", "point 2 is on pixel (row 3, column 0), outside the 4 x 3 image"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({"# 1 1 1 1 1 1 0 -2 5"}), "c.ppm"),
                         {"c.ppm: line 4: ", "column j (field 8)", "found -2"}));
}

TEST(ThesisFormatRejects, TwoPointsOnOnePixel) {
  EXPECT_TRUE(fails_with(
      parse_thesis_cloud(thesis_file({kTwoPoints[0], kTwoPoints[1], "# 1 1 1 1 1 1 1 2 5"}),
                         "c.ppm"),
      {"c.ppm: line 6: ", "point 3 is on pixel (row 1, column 2), which already has point 1"}));
}

TEST(ThesisFormatRejects, AbsurdSizes) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({}, "20001 1", 0), "c.ppm"),
                         {"c.ppm: line 4: ", "20001 x 1 is outside the limits"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file({}, "20000 20000", 0), "c.ppm"),
                         {"c.ppm: line 4: ", "outside the limits"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "1 1", 3), "c.ppm"),
                         {"c.ppm: line 6: ", "declares 2 points but the image has only 1 pixels"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time= 1\n#pointcount= 1000000\n# 1 2\n", "c.ppm"),
                         {"c.ppm: line 3: ", "point count 1000000 cannot fit in the remaining"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud("P6\n#time= 1\n#pointcount= 100000001\n", "c.ppm"),
                         {"c.ppm: line 3: ", "exceeds the limit"}));
  EXPECT_TRUE(fails_with(
      parse_thesis_cloud("P6\n#time= 1\n#pointcount= 99999999999999999999999\n", "c.ppm"),
      {"c.ppm: line 3: ", "non-negative integer"}));
}

TEST(ThesisFormatRejects, MaxColourOtherThan255) {
  std::string file = thesis_file(kTwoPoints);
  file.replace(file.find("\n255\n"), 5, "\n65535\n");
  EXPECT_TRUE(fails_with(parse_thesis_cloud(file, "c.ppm"),
                         {"c.ppm: line 7: ", "max colour value '255'", "found '65535'"}));
  file = thesis_file(kTwoPoints);
  file.replace(file.find("\n255\n"), 5, "\n255\r\n");  // would shift the image by a byte
  EXPECT_TRUE(fails_with(parse_thesis_cloud(file, "c.ppm"), {"c.ppm: line 7: ", "'255\\x0d'"}));
}

TEST(ThesisFormatRejects, BinaryGarbage) {
  std::string garbage = "P6\n";
  std::mt19937 rng(3);
  for (int k = 0; k < 400; ++k) garbage += char(rng());
  EXPECT_TRUE(fails_with(parse_thesis_cloud(garbage, "c.ppm"), {"c.ppm: line 2: "}));
  std::string file = thesis_file(kTwoPoints);
  file[file.find("0.1")] = '\x01';
  EXPECT_TRUE(fails_with(parse_thesis_cloud(file, "c.ppm"), {"c.ppm: line 5: ", "\\x01"}));
}

TEST(ThesisFormatRejects, TrailingGarbage) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints) + "\n", "c.ppm"),
                         {"c.ppm: byte offset ", "1 bytes of trailing garbage after the image"}));
}

TEST(ThesisFormatRejects, BadImageSizeLine) {
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "4 x", 36), "c.ppm"),
                         {"c.ppm: line 6: ", "expected the image size '<width> <height>'"}));
  EXPECT_TRUE(fails_with(parse_thesis_cloud(thesis_file(kTwoPoints, "4 3 255", 36), "c.ppm"),
                         {"c.ppm: line 6: ", "'4 3 255'"}));
}

TEST(ThesisFormatRejects, EveryTruncationWithoutCrashing) {
  const std::string file = format_thesis_cloud(small_cloud_with_holes());
  // Cutting anywhere must fail cleanly (no partial cloud); sample the cuts.
  for (std::size_t cut = 0; cut < file.size(); cut += 97)
    EXPECT_FALSE(parse_thesis_cloud(std::string_view(file).substr(0, cut), "c.ppm").ok()) << cut;
}

}  // namespace
}  // namespace nadir
