// engine/image: PNG and JPEG round trips, grey conversion as OpenCV does it
// (BT.601), the header probe and the megapixel cap, regular files only.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "engine/image/image_io.h"

namespace nadir {
namespace {

cv::Mat pattern(int w, int h) {
  cv::Mat m(h, w, CV_8UC3);
  for (int i = 0; i < h; ++i)
    for (int j = 0; j < w; ++j) m.at<cv::Vec3b>(i, j) = cv::Vec3b(i * 5, j * 3, (i * j) & 255);
  return m;
}

TEST(ImageIo, PngRoundTripIsExactInBgrAndGrey) {
  const cv::Mat bgr = pattern(37, 23);
  auto png = encode_png(bgr);
  ASSERT_TRUE(png.ok()) << png.error().message;
  auto back = decode_image(*png, ImageColor::Bgr, "mem");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(cv::norm(back->image, bgr, cv::NORM_INF), 0);
  EXPECT_TRUE(back->warnings.empty());

  // Grey from colour: 0.299 R + 0.587 G + 0.114 B, as cv::imread did.
  auto grey = decode_image(*png, ImageColor::Gray, "mem");
  ASSERT_TRUE(grey.ok());
  ASSERT_EQ(grey->image.type(), CV_8UC1);
  for (int i = 0; i < bgr.rows; i += 5)
    for (int j = 0; j < bgr.cols; j += 7) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(i, j);
      const double y = 0.299 * p[2] + 0.587 * p[1] + 0.114 * p[0];
      EXPECT_NEAR(grey->image.at<std::uint8_t>(i, j), y, 1.0) << i << "," << j;
    }

  cv::Mat g(10, 12, CV_8UC1);
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.cols; ++j) g.at<std::uint8_t>(i, j) = std::uint8_t(i * 20 + j);
  auto gpng = encode_png(g);
  ASSERT_TRUE(gpng.ok());
  auto gb = decode_image(*gpng, ImageColor::Bgr, "mem");
  ASSERT_TRUE(gb.ok());
  EXPECT_EQ(gb->image.type(), CV_8UC3);
  EXPECT_EQ(gb->image.at<cv::Vec3b>(3, 4), cv::Vec3b(64, 64, 64));
}

TEST(ImageIo, JpegRoundTripIsClose) {
  // Smooth, with a different ramp per channel: a swapped channel order or a
  // wrong colour conversion shows as a large error.
  cv::Mat bgr(48, 64, CV_8UC3);
  for (int i = 0; i < bgr.rows; ++i)
    for (int j = 0; j < bgr.cols; ++j) bgr.at<cv::Vec3b>(i, j) = cv::Vec3b(j * 4, i * 5, 200);
  auto jpg = encode_jpeg(bgr, 95);
  ASSERT_TRUE(jpg.ok()) << jpg.error().message;
  auto header = probe_image(*jpg, "mem");
  ASSERT_TRUE(header.ok());
  EXPECT_EQ(header->format, "JPEG");
  EXPECT_EQ(header->width, 64);
  EXPECT_EQ(header->height, 48);
  auto back = decode_image(*jpg, ImageColor::Bgr, "mem");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_LT(cv::norm(back->image, bgr, cv::NORM_L1) / double(bgr.total() * 3), 3.0);
}

// Found by the fuzzer: a 537-byte PNG whose text chunk claims 1.96 GB made
// libpng allocate it. A chunk longer than the bytes left is refused first.
TEST(ImageIo, AChunkLongerThanTheFileIsRefusedWithoutAllocatingIt) {
  std::ifstream in(std::string(NADIR_SOURCE_DIR) +
                       "/tests/fuzz/seeds/fuzz_image_decoder/text_chunk_claims_2gb.png",
                   std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 537u);
  const auto image = decode_image(bytes, ImageColor::Bgr, "bomb.png");
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.error().message.find("claims"), std::string::npos) << image.error().message;
}

// Found by the fuzzer in a later CI run: the file ends after the chunk's
// length and type, before its CRC, which libpng reads enough of to allocate.
TEST(ImageIo, AChunkHeaderAtTheFilesEndIsRefusedWithoutAllocatingIt) {
  std::ifstream in(std::string(NADIR_SOURCE_DIR) +
                       "/tests/fuzz/seeds/fuzz_image_decoder/text_chunk_without_crc_claims_2gb.png",
                   std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), 134u);
  const auto image = decode_image(bytes, ImageColor::Bgr, "bomb.png");
  ASSERT_FALSE(image.ok());
  EXPECT_NE(image.error().message.find("chunk 'tEXt' at byte 124 claims 1966080037 bytes"),
            std::string::npos)
      << image.error().message;
}

TEST(ImageIo, TheCapIsCheckedOnTheHeader) {
  auto png = encode_png(pattern(100, 100));
  ASSERT_TRUE(png.ok());
  ImageLimits tight;
  tight.max_megapixels = 0.005;  // 5000 pixels; the image has 10000
  auto refused = decode_image(*png, ImageColor::Bgr, "x.png", tight);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("x.png: not a readable PNG image: the header declares "
                                         "100x100 pixels (0.0 MP), over the limit of 0 MP"),
            std::string::npos)
      << refused.error().message;
  EXPECT_TRUE(decode_image(*png, ImageColor::Bgr, "x.png").ok());
}

TEST(ImageIo, SixteenBitGreyPngKeepsItsValues) {
  cv::Mat depth(4, 5, CV_16UC1);
  for (int i = 0; i < depth.rows; ++i)
    for (int j = 0; j < depth.cols; ++j)
      depth.at<std::uint16_t>(i, j) = std::uint16_t(i * 4000 + j);
  auto png = encode_png(depth);
  ASSERT_TRUE(png.ok()) << png.error().message;
  // Decoded to 8 bits (the high byte), as imread without ANYDEPTH did.
  auto back = decode_image(*png, ImageColor::Gray, "mem");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->image.at<std::uint8_t>(3, 0), 12000 >> 8);
  EXPECT_FALSE(encode_png(cv::Mat(2, 2, CV_32FC1)).ok());
  // GrayKeepDepth keeps all 16 bits (sub-pixel ground-truth disparities).
  auto wide = decode_image(*png, ImageColor::GrayKeepDepth, "mem");
  ASSERT_TRUE(wide.ok()) << wide.error().message;
  ASSERT_EQ(wide->image.type(), CV_16UC1);
  EXPECT_EQ(cv::norm(wide->image, depth, cv::NORM_INF), 0);
  // ... and reads an 8-bit file, PNG or JPEG, as 8-bit grey.
  const cv::Mat grey(6, 8, CV_8UC1, cv::Scalar(77));
  for (auto encoded : {encode_png(grey), encode_jpeg(grey)}) {
    ASSERT_TRUE(encoded.ok());
    auto narrow = decode_image(*encoded, ImageColor::GrayKeepDepth, "mem");
    ASSERT_TRUE(narrow.ok()) << narrow.error().message;
    EXPECT_EQ(narrow->image.type(), CV_8UC1);
    EXPECT_NEAR(narrow->image.at<std::uint8_t>(2, 3), 77, 1);
  }
}

TEST(ImageIo, OnlyRegularFilesAreRead) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("nadir-image-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string fifo = (dir / "pipe.png").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto r = read_image(fifo, ImageColor::Bgr);  // would block forever if opened for reading
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("is a FIFO"), std::string::npos) << r.error().message;
  auto d = read_image(dir.string(), ImageColor::Bgr);
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("is a directory"), std::string::npos);
  EXPECT_FALSE(write_png(fifo, pattern(4, 4)).ok());  // never renamed over the FIFO
  struct stat st {};
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  const std::string file = (dir / "ok.png").string();
  ASSERT_TRUE(write_png(file, pattern(8, 6)).ok());
  auto ok = read_image(file, ImageColor::Bgr);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ(ok->image.cols, 8);
  std::filesystem::remove_all(dir);
}

TEST(ImageIo, ImageExtensions) {
  EXPECT_TRUE(has_image_extension("a/b.PNG"));
  EXPECT_TRUE(has_image_extension("x.jpeg"));
  EXPECT_FALSE(has_image_extension("cloud.ppm"));
}

}  // namespace
}  // namespace nadir
