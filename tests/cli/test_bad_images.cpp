// Issue 13, items 7, 11 and 12 for images: the header is checked against the
// megapixel cap before any pixel is decoded, a truncated PNG or JPEG is an
// error, and decoder warnings never reach stderr.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "engine/image/image_io.h"
#include "tests/cli/bad_input_test.h"

namespace nadir {
namespace {

using testing::CliRun;
using testing::count_lines;

class BadImages : public testing::BadInputTest {
 protected:
  static cv::Mat pattern(int w, int h) {
    cv::Mat m(h, w, CV_8UC3);
    for (int i = 0; i < h; ++i)
      for (int j = 0; j < w; ++j) m.at<cv::Vec3b>(i, j) = cv::Vec3b(i * 7, j * 3, (i ^ j) & 255);
    return m;
  }
  static std::vector<std::uint8_t> png(int w = 64, int h = 48) {
    return encode_png(pattern(w, h)).value();
  }
  static std::vector<std::uint8_t> jpeg(int w = 64, int h = 48) {
    return encode_jpeg(pattern(w, h), 90).value();
  }
  void expect_refused(const CliRun& r, const std::string& what, const std::string& why) {
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(count_lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
};

// Item 7: a 389 KB PNG declaring 20000x20000 once took 53 s and 4.5 GB.
TEST_F(BadImages, HeaderOverTheMegapixelCapIsRefusedBeforeDecoding) {
  const std::string big = write_bytes("big.png", testing::png_with_size(png(), 20000, 20000));
  expect_refused(run_limited("track " + big), "big.png",
                 "20000x20000 pixels (400.0 MP), over the limit of 40 MP");
  const std::string calib =
      std::string(NADIR_SOURCE_DIR) + "/assets/calibration/sim_stereo_640x480.yaml";
  expect_refused(run_limited("stereo " + big + " " + big + " --calib " + calib), "big.png",
                 "over the limit");
  // Zero and absurd sizes are header errors, not OpenCV assertions.
  const std::string zero = write_bytes("zero.png", testing::png_with_size(png(), 0, 48));
  const CliRun r = run_limited("track " + zero);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("zero.png: not a readable PNG image"), std::string::npos) << r.err;
}

// Item 11: a truncated image is an error, however much of it is missing.
TEST_F(BadImages, TruncatedPngAndJpegAreErrors) {
  for (const auto& [name, bytes] : {std::pair{std::string("cut.png"), png(320, 240)},
                                    {std::string("cut.jpg"), jpeg(320, 240)}}) {
    for (double keep : {0.2, 0.6, 0.97}) {
      std::vector<std::uint8_t> cut(bytes.begin(),
                                    bytes.begin() + std::ptrdiff_t(double(bytes.size()) * keep));
      const std::string path = write_bytes(name, cut);
      expect_refused(run_limited("track " + path), name, "truncated");
    }
    // The last bytes only (the end marker): still refused.
    std::vector<std::uint8_t> cut(bytes.begin(), bytes.end() - 2);
    expect_refused(run_limited("track " + write_bytes(name, cut)), name, "not a readable");
  }
  expect_refused(run_limited("track " + write_bytes("empty.png", {})), "empty.png", "empty file");
  expect_refused(run_limited("track " + write_bytes("text.png", {'h', 'i', '\n'})), "text.png",
                 "not a PNG or JPEG image");
}

// Item 12: libpng and libjpeg warnings are captured, not printed; the image
// still decodes.
TEST_F(BadImages, DecoderWarningsStayOffStderr) {
  const std::string warned_png = write_bytes("warned.png", testing::png_with_bad_text_chunk(png()));
  auto decoded = read_image(warned_png, ImageColor::Gray);
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  EXPECT_FALSE(decoded->warnings.empty()) << "the bad tEXt CRC was not noticed";
  CliRun r = run_limited("track " + warned_png);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;

  // Junk after the first segment (APP0): "Corrupt JPEG data: 3 extraneous
  // bytes before marker".
  std::vector<std::uint8_t> j = jpeg();
  ASSERT_EQ(j[2], 0xFF);
  const std::size_t next_marker = 4 + ((std::size_t(j[4]) << 8) | j[5]);
  const std::uint8_t junk[] = {0x00, 0x11, 0x22};
  j.insert(j.begin() + std::ptrdiff_t(next_marker), std::begin(junk), std::end(junk));
  const std::string warned_jpg = write_bytes("warned.jpg", j);
  auto jd = read_image(warned_jpg, ImageColor::Bgr);
  ASSERT_TRUE(jd.ok()) << jd.error().message;
  EXPECT_FALSE(jd->warnings.empty());
  r = run_limited("track " + warned_jpg);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
}

}  // namespace
}  // namespace nadir
