// PLY clouds: round trips in both encodings, foreign files (other types,
// unknown properties, extra elements), organisation rules, malformations.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "engine/cloud/ply_format.h"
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

// Little-endian bytes of a value, for hand-built binary files.
template <typename T>
std::string le(T value) {
  static_assert(std::endian::native == std::endian::little, "tests assume a little-endian host");
  std::string s(sizeof(T), '\0');
  std::memcpy(s.data(), &value, sizeof(T));
  return s;
}

class PlyRoundTrip : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(PlyRoundTrip, IsExactWithHoles) {
  const PointCloud cloud = small_cloud_with_holes();
  ASSERT_LT(cloud.points.size(), 40u * 30u);
  const auto back = parse_ply_cloud(format_ply_cloud(cloud, GetParam()), "mem.ply");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(test_util::same_points(cloud, *back));
  EXPECT_EQ(back->width, 40);
  EXPECT_EQ(back->height, 30);
  EXPECT_EQ(back->time, "1262304000");
  // PLY keeps no image: it is rebuilt from the point colours, black in holes.
  ASSERT_EQ(back->image.width, 40);
  ASSERT_EQ(back->image.height, 30);
  ImageBytes expected(40 * 30 * 3, 0);
  for (const CloudPoint& p : cloud.points) {
    const std::size_t at = (std::size_t(p.row) * 40 + p.col) * 3;
    expected[at] = p.r;
    expected[at + 1] = p.g;
    expected[at + 2] = p.b;
  }
  EXPECT_EQ(back->image.rgb, expected);
}

TEST_P(PlyRoundTrip, FloatsAreBitExact) {
  PointCloud cloud;
  cloud.width = 128;
  cloud.height = 64;
  std::mt19937 rng(11);
  std::vector<float> special = {-0.0f, std::numeric_limits<float>::denorm_min(),
                                std::numeric_limits<float>::max(), 0.1f, 1e-30f};
  for (int k = 0; k < 128 * 64; ++k) {
    float v[4];
    for (float& f : v) {
      do f = std::bit_cast<float>(std::uint32_t(rng()));
      while (!std::isfinite(f));
    }
    if (std::size_t(k) < special.size()) v[0] = special[std::size_t(k)];
    CloudPoint p;
    p.x_m = v[0];
    p.y_m = v[1];
    p.z_m = v[2];
    p.disparity_px = v[3];
    p.row = std::uint16_t(k / 128);
    p.col = std::uint16_t(k % 128);
    cloud.points.push_back(p);
  }
  const auto back = parse_ply_cloud(format_ply_cloud(cloud, GetParam()), "f.ply");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_TRUE(test_util::same_points(cloud, *back));
  EXPECT_EQ(back->time, "");
}

INSTANTIATE_TEST_SUITE_P(BothEncodings, PlyRoundTrip,
                         ::testing::Values(PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian));

TEST(PlyFormat, WritesTheDocumentedHeader) {
  PointCloud cloud;
  cloud.width = 3;
  cloud.height = 2;
  cloud.time = "42";
  cloud.points.push_back({.x_m = 1, .y_m = 2, .z_m = 3, .disparity_px = 4, .row = 1, .col = 2});
  EXPECT_EQ(format_ply_cloud(cloud, PlyEncoding::Ascii),
            "ply\nformat ascii 1.0\ncomment nadir image_size 3 2\ncomment nadir time 42\n"
            "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\n"
            "property ushort i\nproperty ushort j\nproperty float disparity\nend_header\n"
            "1 2 3 0 0 0 1 2 4\n");
}

// A file from another tool: double coordinates, int indices, a normal and an
// alpha we ignore, a face element with a list, no size comment.
const char* kForeignAsciiPly =
    "ply\r\n"
    "format ascii 1.0\r\n"
    "comment made by another tool\r\n"
    "obj_info whatever\r\n"
    "element vertex 3\r\n"
    "property double x\r\n"
    "property double y\r\n"
    "property double z\r\n"
    "property float nx\r\n"
    "property int8 i\r\n"
    "property int32 j\r\n"
    "property uint8 red\r\n"
    "property uchar green\r\n"
    "property uchar blue\r\n"
    "property uchar alpha\r\n"
    "element face 2\r\n"
    "property list uchar int vertex_indices\r\n"
    "property float quality\r\n"
    "end_header\r\n"
    "0.5 0.25 2 0.1 0 0 10 20 30 255\r\n"
    "1 1 2 0.1 2 4 40 50 60 255\r\n"
    "1.5 1 2 0.1 1 1 70 80 90 255\r\n"
    "3 0 1 2 0.5\r\n"
    "0 1.5\r\n";

TEST(PlyFormat, ReadsForeignAsciiFileAndInfersTheSize) {
  const auto c = parse_ply_cloud(kForeignAsciiPly, "foreign.ply");
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->points.size(), 3u);
  EXPECT_EQ(c->width, 5);   // largest j + 1
  EXPECT_EQ(c->height, 3);  // largest i + 1
  EXPECT_EQ(c->points[1].x_m, 1.0f);
  EXPECT_EQ(c->points[1].row, 2);
  EXPECT_EQ(c->points[1].col, 4);
  EXPECT_EQ(c->points[1].g, 50);
  EXPECT_EQ(c->points[1].disparity_px, 0.0f);  // no disparity property
  EXPECT_EQ(c->image.width, 5);
  EXPECT_EQ(c->image.rgb.at((2 * 5 + 4) * 3 + 2), 60);
  EXPECT_EQ(c->image.rgb.at(3), 0);  // no point there: black
}

std::string foreign_binary_ply(std::string_view format = "binary_little_endian") {
  std::string s = "ply\nformat " + std::string(format) +
                  " 1.0\n"
                  "element header_info 1\nproperty short version\n"
                  "element vertex 2\nproperty double x\nproperty double y\nproperty double z\n"
                  "property list uchar float extra\nproperty uint16 i\nproperty uint j\n"
                  "property float disparity\n"
                  "element face 1\nproperty list uchar int vertex_indices\n"
                  "end_header\n";
  s += le<std::int16_t>(3);
  s += le(0.5) + le(-0.5) + le(2.0) + le<std::uint8_t>(2) + le(1.0f) + le(2.0f) +
       le<std::uint16_t>(0) + le<std::uint32_t>(1) + le(12.5f);
  s += le(1.0) + le(1.0) + le(1.0) + le<std::uint8_t>(0) + le<std::uint16_t>(1) +
       le<std::uint32_t>(0) + le(13.0f);
  s += le<std::uint8_t>(3) + le<std::int32_t>(0) + le<std::int32_t>(1) + le<std::int32_t>(0);
  return s;
}

TEST(PlyFormat, ReadsForeignBinaryFileSkippingListsAndElements) {
  const auto c = parse_ply_cloud(foreign_binary_ply(), "b.ply");
  ASSERT_TRUE(c.ok()) << c.error().message;
  ASSERT_EQ(c->points.size(), 2u);
  EXPECT_EQ(c->points[0].y_m, -0.5f);
  EXPECT_EQ(c->points[0].col, 1);
  EXPECT_EQ(c->points[0].disparity_px, 12.5f);
  EXPECT_EQ(c->points[1].row, 1);
  EXPECT_EQ(c->points[1].disparity_px, 13.0f);
  EXPECT_EQ(c->width, 2);
  EXPECT_EQ(c->height, 2);
  EXPECT_TRUE(c->image.empty());  // no colours, no image
}

TEST(PlyFormat, DenseCloudWithoutIndicesIsRowMajor) {
  const auto c = parse_ply_cloud(
      "ply\nformat ascii 1.0\ncomment nadir image_size 3 2\nelement vertex 6\n"
      "property float x\nproperty float y\nproperty float z\nend_header\n"
      "0 0 1\n1 0 1\n2 0 1\n0 1 1\n1 1 1\n2 1 1\n",
      "dense.ply");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->points[4].row, 1);
  EXPECT_EQ(c->points[4].col, 1);
  EXPECT_EQ(c->points[5].col, 2);
}

TEST(PlyFormat, EmptyCloud) {
  const auto c =
      parse_ply_cloud(format_ply_cloud(PointCloud{}, PlyEncoding::BinaryLittleEndian), "e.ply");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_TRUE(c->points.empty());
}

// --- malformations --------------------------------------------------------

const std::string kHeader =
    "ply\nformat ascii 1.0\ncomment nadir image_size 4 3\nelement vertex 2\n"
    "property float x\nproperty float y\nproperty float z\nproperty uchar red\n"
    "property uchar green\nproperty uchar blue\nproperty int i\nproperty int j\n"
    "property float disparity\nend_header\n";  // 14 lines
// Long enough that a missing second vertex is not already caught by the
// "count cannot fit in the bytes left" check.
const std::string kLine1 = "0.5000000000 0.5000000000 1.0000000000 10 20 30 0 0 5\n";
const std::string kLine2 = "0.5 0.5 1 10 20 30 1 1 5\n";

TEST(PlyFormatRejects, EmptyFile) {
  EXPECT_TRUE(fails_with(parse_ply_cloud("", "p.ply"), {"p.ply: ", "empty file"}));
}

TEST(PlyFormatRejects, WrongMagic) {
  EXPECT_TRUE(fails_with(parse_ply_cloud("plyx\n", "p.ply"),
                         {"p.ply: line 1: ", "expected 'ply', found 'plyx'"}));
}

TEST(PlyFormatRejects, BigEndian) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(foreign_binary_ply("binary_big_endian"), "p.ply"),
                         {"p.ply: line 2: ", "big-endian binary PLY is not supported"}));
}

TEST(PlyFormatRejects, BadHeaderLines) {
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nelement vertex 1\n", "p.ply"),
                         {"p.ply: line 4: ", "expected 'end_header', found end of file"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 2.0\n", "p.ply"),
                         {"p.ply: line 2: ", "version"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nproperty float x\n", "p.ply"),
                         {"p.ply: line 3: ", "'property' before any 'element'"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nelement vertex 1\n"
                                         "property float128 x\n",
                                         "p.ply"),
                         {"p.ply: line 4: ", "expected 'property <type> <name>'"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nfrobnicate\n", "p.ply"),
                         {"p.ply: line 3: ", "'frobnicate'"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nelement vertex 0\n"
                                         "property float x\nproperty float y\nend_header\n",
                                         "p.ply"),
                         {"p.ply: line 3: ", "vertex has no property 'z'"}));
}

TEST(PlyFormatRejects, NoPixelIndices) {
  EXPECT_TRUE(
      fails_with(parse_ply_cloud("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                 "property float y\nproperty float z\nend_header\n1 2 3\n",
                                 "p.ply"),
                 {"p.ply: line 3: ", "no pixel indices i/j; Nadir needs an organised cloud"}));
  EXPECT_TRUE(fails_with(  // with a size, but not W*H vertices
      parse_ply_cloud("ply\nformat ascii 1.0\ncomment nadir image_size 2 2\nelement vertex 1\n"
                      "property float x\nproperty float y\nproperty float z\nend_header\n1 2 3\n",
                      "p.ply"),
      {"p.ply: line 4: ", "no pixel indices i/j"}));
}

TEST(PlyFormatRejects, TruncatedBinaryBody) {
  const std::string file = foreign_binary_ply();
  EXPECT_TRUE(fails_with(parse_ply_cloud(file.substr(0, file.size() - 20), "p.ply"),
                         {"p.ply: byte offset ", "file ends inside"}));
}

TEST(PlyFormatRejects, FewerVerticesThanDeclared) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1, "p.ply"),
                         {"p.ply: line 16: ", "expected vertex 2 of 2, found end of file"}));
}

TEST(PlyFormatRejects, MoreVerticesThanDeclared) {
  EXPECT_TRUE(
      fails_with(parse_ply_cloud(kHeader + kLine1 + kLine2 + "1 1 1 1 1 1 2 2 5\n", "p.ply"),
                 {"p.ply: line 17: ", "unexpected data after the last element"}));
}

TEST(PlyFormatRejects, NonNumericToken) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 abc 1 10 20 30 1 1 5\n", "p.ply"),
                         {"p.ply: line 16: ", "vertex 2 of 2, property 'y'", "found 'abc'"}));
}

TEST(PlyFormatRejects, WrongNumberOfFields) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 0.5 1 10 20 30 1\n", "p.ply"),
                         {"p.ply: line 16: ", "expected 9 numbers, found 7"}));
  EXPECT_TRUE(
      fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 0.5 1 10 20 30 1 1 5 6\n", "p.ply"),
                 {"p.ply: line 16: ", "expected 9 numbers, found 10"}));
}

TEST(PlyFormatRejects, NanAndInfinity) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + "nan 0.5 1 10 20 30 1 1 5\n", "p.ply"),
                         {"p.ply: line 16: ", "property 'x'", "not finite"}));
  std::string binary = format_ply_cloud(small_cloud_with_holes(), PlyEncoding::BinaryLittleEndian);
  const std::size_t body = binary.find("end_header\n") + 11;
  const std::string inf = le(std::numeric_limits<float>::infinity());
  binary.replace(body + 23 + 4, 4, inf);  // vertex 2, y
  EXPECT_TRUE(fails_with(parse_ply_cloud(binary, "p.ply"),
                         {("p.ply: byte offset " + std::to_string(body + 27) + ": ").c_str(),
                          "vertex 2 of", "property 'y'", "not finite"}));
}

TEST(PlyFormatRejects, ColourOutsideByteRange) {
  EXPECT_TRUE(
      fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 0.5 1 10 300 30 1 1 5\n", "p.ply"),
                 {"p.ply: line 16: ", "property 'green'", "'300' does not fit type uchar"}));
  std::string header = kHeader;
  header.replace(header.find("uchar blue"), 5, "short");
  EXPECT_TRUE(fails_with(parse_ply_cloud(header + kLine1 + "0.5 0.5 1 10 20 -3 1 1 5\n", "p.ply"),
                         {"p.ply: line 16: ", "property 'blue'", "0-255, found -3"}));
}

TEST(PlyFormatRejects, PixelOutsideTheImage) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 0.5 1 10 20 30 1 4 5\n", "p.ply"),
                         {"p.ply: line 16: ",
                          "vertex 2 is on pixel (row 1, column 4), outside "
                          "the 4 x 3 image"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + "0.5 0.5 1 10 20 30 -1 0 5\n", "p.ply"),
                         {"p.ply: line 16: ", "row i must be an integer"}));
}

TEST(PlyFormatRejects, TwoPointsOnOnePixel) {
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + kLine1, "p.ply"),
                         {"p.ply: line 16: ", "vertex 2", "already has vertex 1"}));
  PointCloud cloud = small_cloud_with_holes();
  cloud.points[5].row = cloud.points[2].row;
  cloud.points[5].col = cloud.points[2].col;
  const std::string binary = format_ply_cloud(cloud, PlyEncoding::BinaryLittleEndian);
  const std::size_t body = binary.find("end_header\n") + 11;
  EXPECT_TRUE(fails_with(parse_ply_cloud(binary, "p.ply"),
                         {("p.ply: byte offset " + std::to_string(body + 5 * 23) + ": ").c_str(),
                          "vertex 6", "already has vertex 3"}));
}

TEST(PlyFormatRejects, AbsurdSizes) {
  std::string header = kHeader;
  header.replace(header.find("4 3"), 3, "20001 3");
  EXPECT_TRUE(fails_with(parse_ply_cloud(header, "p.ply"),
                         {"p.ply: line 3: ", "20001 x 3 is outside the limits"}));
  header = kHeader;
  header.replace(header.find("4 3"), 3, "20000 20000");
  EXPECT_TRUE(
      fails_with(parse_ply_cloud(header, "p.ply"), {"p.ply: line 3: ", "outside the limits"}));
  header = kHeader;
  header.replace(header.find("vertex 2"), 8, "vertex 13");
  EXPECT_TRUE(fails_with(parse_ply_cloud(header, "p.ply"),
                         {"p.ply: line 4: ", "13 vertices but the image (line 3) has only 12"}));
  header = kHeader;
  header.replace(header.find("4 3"), 3, "2000 2000");
  header.replace(header.find("vertex 2"), 8, "vertex 1000000");
  EXPECT_TRUE(fails_with(parse_ply_cloud(header + kLine1, "p.ply"),
                         {"p.ply: line 4: ", "declares 1000000 instances", "can hold"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud("ply\nformat binary_little_endian 1.0\n"
                                         "element vertex 100000001\nend_header\n",
                                         "p.ply"),
                         {"p.ply: line 3: "}));
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + kLine2 + "element face 1\n", "p.ply"),
                         {"p.ply: line 17: "}));
}

TEST(PlyFormatRejects, InferredSizeTooLarge) {
  EXPECT_TRUE(fails_with(
      parse_ply_cloud("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\n"
                      "property float y\nproperty float z\nproperty int i\nproperty int j\n"
                      "end_header\n0 0 0 19999 0\n0 0 0 0 19999\n",
                      "p.ply"),
      {"p.ply: line 3: ", "20000 x 20000", "exceeds"}));
}

TEST(PlyFormatRejects, BinaryGarbageAndTrailingBytes) {
  std::string binary = format_ply_cloud(small_cloud_with_holes(), PlyEncoding::BinaryLittleEndian);
  EXPECT_TRUE(fails_with(parse_ply_cloud(binary + "xyz", "p.ply"),
                         {"p.ply: byte offset ", "3 bytes of trailing garbage"}));
  std::string ascii = kHeader + kLine1 + "\x01\x02\xff\n";
  EXPECT_TRUE(fails_with(parse_ply_cloud(ascii, "p.ply"), {"p.ply: line 16: ", "\\x01\\x02\\xff"}));
  EXPECT_TRUE(fails_with(parse_ply_cloud(kHeader + kLine1 + kLine2 + "junk\n", "p.ply"),
                         {"p.ply: line 17: ", "unexpected data after the last element: 'junk'"}));
  // Trailing blank lines in ASCII are harmless.
  EXPECT_TRUE(parse_ply_cloud(kHeader + kLine1 + kLine2 + "\n\n", "p.ply").ok());
}

TEST(PlyFormatRejects, EveryTruncationWithoutCrashing) {
  const PointCloud cloud = small_cloud_with_holes();
  for (PlyEncoding e : {PlyEncoding::Ascii, PlyEncoding::BinaryLittleEndian}) {
    const std::string file = format_ply_cloud(cloud, e);
    for (std::size_t cut = 0; cut + 30 < file.size(); cut += 89) {
      const auto r = parse_ply_cloud(std::string_view(file).substr(0, cut), "p.ply");
      // Cuts stop short of the last line, so the vertex count always fails.
      EXPECT_FALSE(r.ok()) << cut;
    }
  }
}

}  // namespace
}  // namespace nadir
