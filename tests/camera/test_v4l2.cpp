// V4L2 without hardware: format negotiation over offered formats, YUYV /
// MJPEG / GREY buffers (synthesised the way a UVC camera delivers them)
// converted to BGR, and the error paths of opening something that is not a
// camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "engine/camera/v4l2_camera.h"
#include "engine/camera/v4l2_format.h"
#include "engine/image/image_io.h"

namespace nadir {
namespace {

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(V4l2Format, FourccNames) {
  EXPECT_EQ(fourcc_name(kFourccYuyv), "YUYV");
  EXPECT_EQ(fourcc_name(kFourccMjpeg), "MJPG");
  EXPECT_EQ(fourcc_name(make_fourcc('H', '2', '6', '4')), "H264");
  EXPECT_EQ(fourcc_name(0x00000001u), "????");
  EXPECT_TRUE(is_supported_fourcc(kFourccGrey));
  EXPECT_FALSE(is_supported_fourcc(make_fourcc('H', '2', '6', '4')));
}

// What a typical UVC webcam offers: YUYV at every size, MJPEG at most.
std::vector<V4l2FormatOffer> webcam_offers() {
  const std::uint32_t h264 = make_fourcc('H', '2', '6', '4');
  return {{kFourccYuyv, 640, 480},  {kFourccYuyv, 1280, 720},  {kFourccYuyv, 1920, 1080},
          {kFourccMjpeg, 640, 480}, {kFourccMjpeg, 1280, 720}, {h264, 1280, 720},
          {h264, 1920, 1080}};
}

TEST(V4l2Format, PrefersMjpegAtTheRequestedSize) {
  V4l2FormatRequest req;
  req.width = 1280;
  req.height = 720;
  auto c = choose_format(webcam_offers(), req, "/dev/video0");
  ASSERT_TRUE(c.ok()) << c.error().message;
  EXPECT_EQ(c->fourcc, kFourccMjpeg);
  EXPECT_EQ(c->width, 1280);
  EXPECT_EQ(c->height, 720);
  EXPECT_TRUE(c->exact_size);
}

TEST(V4l2Format, ExactSizeBeatsFormatPreference) {
  // 1920x1080 only in YUYV (and H.264, which Nadir does not decode).
  V4l2FormatRequest req;
  req.width = 1920;
  req.height = 1080;
  auto c = choose_format(webcam_offers(), req, "/dev/video0");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->fourcc, kFourccYuyv);
  EXPECT_TRUE(c->exact_size);
}

TEST(V4l2Format, PreferenceOrderIsTheCallers) {
  V4l2FormatRequest req;
  req.width = 640;
  req.height = 480;
  req.preference = {kFourccYuyv, kFourccMjpeg};
  auto c = choose_format(webcam_offers(), req, "/dev/video0");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->fourcc, kFourccYuyv);
}

TEST(V4l2Format, NearestSizeWhenTheRequestIsNotOffered) {
  V4l2FormatRequest req;
  req.width = 1024;
  req.height = 768;  // |dw|+|dh|: 640x480 -> 672, 1280x720 -> 304, 1920x1080 -> 1208
  auto c = choose_format(webcam_offers(), req, "/dev/video0");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->width, 1280);
  EXPECT_EQ(c->height, 720);
  EXPECT_EQ(c->fourcc, kFourccMjpeg);
  EXPECT_FALSE(c->exact_size);
}

TEST(V4l2Format, UnsupportedFormatsAreListedInTheError) {
  const std::uint32_t h264 = make_fourcc('H', '2', '6', '4');
  auto c = choose_format({{h264, 1280, 720}}, {}, "/dev/video2");
  ASSERT_FALSE(c.ok());
  EXPECT_TRUE(contains(c.error().message, "/dev/video2")) << c.error().message;
  EXPECT_TRUE(contains(c.error().message, "H264 1280x720")) << c.error().message;
  auto none = choose_format({}, {}, "/dev/video2");
  ASSERT_FALSE(none.ok());
  EXPECT_TRUE(contains(none.error().message, "nothing")) << none.error().message;
}

// One YUYV macropixel (Y0 U Y1 V) per pair of pixels, BT.601 limited range.
std::vector<std::uint8_t> yuyv_buffer(int width, int height, std::size_t stride, std::uint8_t y0,
                                      std::uint8_t u, std::uint8_t y1, std::uint8_t v) {
  std::vector<std::uint8_t> buf(stride * height, 0xEE);  // padding: garbage
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; c += 2) {
      std::uint8_t* p = &buf[r * stride + c * 2];
      p[0] = y0, p[1] = u, p[2] = y1, p[3] = v;
    }
  return buf;
}

TEST(V4l2Convert, YuyvHandComputedColours) {
  // BT.601, limited range: R = 1.164 (Y-16) + 1.596 (V-128),
  // G = 1.164 (Y-16) - 0.391 (U-128) - 0.813 (V-128), B = 1.164 (Y-16) + 2.018 (U-128).
  struct Case {
    std::uint8_t y, u, v;
    cv::Vec3b bgr;
  };
  const Case cases[] = {
      {16, 128, 128, {0, 0, 0}},         // black
      {235, 128, 128, {255, 255, 255}},  // white
      {126, 128, 128, {128, 128, 128}},  // 1.164 * 110 = 128
      {81, 90, 240, {0, 0, 255}},        // red: R = 75.7 + 178.8, G = 75.7 + 14.9 - 91.0, B < 0
      {145, 54, 34, {0, 255, 0}},        // green
      {41, 240, 110, {255, 0, 0}},       // blue
  };
  for (const Case& k : cases) {
    const auto buf = yuyv_buffer(4, 2, 8, k.y, k.u, k.y, k.v);
    auto bgr = convert_buffer(kFourccYuyv, 4, 2, buf.data(), buf.size());
    ASSERT_TRUE(bgr.ok()) << bgr.error().message;
    ASSERT_EQ(bgr->type(), CV_8UC3);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(bgr->at<cv::Vec3b>(1, 3)[ch], k.bgr[ch], 3)
          << "Y " << int(k.y) << " U " << int(k.u) << " V " << int(k.v) << " channel " << ch;
  }
}

TEST(V4l2Convert, YuyvPixelsOfAPairKeepTheirOwnLuma) {
  const auto buf = yuyv_buffer(2, 1, 4, 16, 128, 235, 128);
  auto bgr = convert_buffer(kFourccYuyv, 2, 1, buf.data(), buf.size());
  ASSERT_TRUE(bgr.ok());
  EXPECT_LE(bgr->at<cv::Vec3b>(0, 0)[1], 2);
  EXPECT_GE(bgr->at<cv::Vec3b>(0, 1)[1], 253);
}

TEST(V4l2Convert, YuyvWithPaddedRows) {
  // A driver reporting bytesperline 1344 for 640 px rows: the padding is
  // not part of the image.
  const int w = 640, h = 4;
  const std::size_t stride = 1344;
  auto buf = yuyv_buffer(w, h, stride, 126, 128, 126, 128);
  auto bgr = convert_buffer(kFourccYuyv, w, h, buf.data(), buf.size(), stride);
  ASSERT_TRUE(bgr.ok()) << bgr.error().message;
  const cv::Scalar mean = cv::mean(*bgr);
  EXPECT_NEAR(mean[0], 128, 1);
  EXPECT_NEAR(mean[2], 128, 1);
  // The last row needs only its pixels, not its padding.
  auto tight = convert_buffer(kFourccYuyv, w, h, buf.data(), stride * (h - 1) + w * 2, stride);
  EXPECT_TRUE(tight.ok());
}

TEST(V4l2Convert, YuyvRoundTripOfAnImage) {
  // A BGR test card -> YUYV (as the camera would send it) -> BGR.
  cv::Mat card(48, 64, CV_8UC3);
  for (int r = 0; r < card.rows; ++r)
    for (int c = 0; c < card.cols; ++c)
      card.at<cv::Vec3b>(r, c) = cv::Vec3b(uchar(40 + 2 * c), uchar(60 + 3 * r), uchar(100));
  cv::Mat yuv;
  cv::cvtColor(card, yuv, cv::COLOR_BGR2YCrCb);  // BT.601, full range: Y, Cr, Cb
  std::vector<std::uint8_t> buf(card.cols * card.rows * 2);
  for (int r = 0; r < card.rows; ++r)
    for (int c = 0; c < card.cols; c += 2) {
      const cv::Vec3b a = yuv.at<cv::Vec3b>(r, c), b = yuv.at<cv::Vec3b>(r, c + 1);
      // Limited range: Y 16..235, chroma 16..240.
      auto ly = [](int y) { return std::uint8_t(16 + y * 219 / 255); };
      auto lc = [](int ch) { return std::uint8_t(128 + (ch - 128) * 224 / 255); };
      std::uint8_t* p = &buf[(r * card.cols + c) * 2];
      p[0] = ly(a[0]);
      p[1] = lc((a[2] + b[2]) / 2);  // U = Cb, shared by the pair
      p[2] = ly(b[0]);
      p[3] = lc((a[1] + b[1]) / 2);  // V = Cr
    }
  auto bgr = convert_buffer(kFourccYuyv, card.cols, card.rows, buf.data(), buf.size());
  ASSERT_TRUE(bgr.ok());
  cv::Mat diff;
  cv::absdiff(*bgr, card, diff);
  const cv::Scalar mean = cv::mean(diff);
  for (int ch = 0; ch < 3; ++ch) EXPECT_LT(mean[ch], 3.0) << ch;
}

TEST(V4l2Convert, ShortBuffersAreErrorsNotCrashes) {
  const auto buf = yuyv_buffer(640, 480, 1280, 100, 128, 100, 128);
  auto r = convert_buffer(kFourccYuyv, 640, 480, buf.data(), buf.size() / 2);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.error().message, "too short")) << r.error().message;
  EXPECT_FALSE(convert_buffer(kFourccYuyv, 640, 480, buf.data(), buf.size(), 100).ok())
      << "bytes_per_line smaller than a row";
  EXPECT_FALSE(convert_buffer(kFourccYuyv, 0, 480, buf.data(), buf.size()).ok());
  EXPECT_FALSE(convert_buffer(kFourccYuyv, 640, 480, nullptr, buf.size()).ok());
  auto h264 = convert_buffer(make_fourcc('H', '2', '6', '4'), 640, 480, buf.data(), buf.size());
  ASSERT_FALSE(h264.ok());
  EXPECT_TRUE(contains(h264.error().message, "H264")) << h264.error().message;
}

TEST(V4l2Convert, Grey) {
  std::vector<std::uint8_t> buf(8 * 2);
  for (std::size_t i = 0; i < buf.size(); ++i) buf[i] = std::uint8_t(i * 10);
  auto bgr = convert_buffer(kFourccGrey, 8, 2, buf.data(), buf.size());
  ASSERT_TRUE(bgr.ok());
  EXPECT_EQ(bgr->at<cv::Vec3b>(1, 7), cv::Vec3b(150, 150, 150));
}

cv::Mat gradient_card(int w, int h) {
  cv::Mat card(h, w, CV_8UC3);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c)
      card.at<cv::Vec3b>(r, c) =
          cv::Vec3b(uchar(255 * c / w), uchar(255 * r / h), uchar(128 + 60 * std::sin(c / 12.0)));
  return card;
}

std::vector<std::uint8_t> jpeg_of(const cv::Mat& bgr) {
  auto bytes = encode_jpeg(bgr, 92);
  EXPECT_TRUE(bytes.ok());
  return bytes ? *bytes : std::vector<std::uint8_t>{};
}

// UVC cameras send MJPEG frames without Huffman tables (DHT segments): the
// decoder must supply the standard ones. This strips them.
std::vector<std::uint8_t> without_dht(const std::vector<std::uint8_t>& jpeg) {
  std::vector<std::uint8_t> out(jpeg.begin(), jpeg.begin() + 2);  // SOI
  std::size_t i = 2;
  while (i + 4 <= jpeg.size() && jpeg[i] == 0xFF) {
    const std::uint8_t marker = jpeg[i + 1];
    const std::size_t len = (std::size_t(jpeg[i + 2]) << 8) | jpeg[i + 3];
    if (marker == 0xDA) break;  // start of scan: the rest is entropy-coded data
    if (marker != 0xC4) out.insert(out.end(), jpeg.begin() + i, jpeg.begin() + i + 2 + len);
    i += 2 + len;
  }
  out.insert(out.end(), jpeg.begin() + i, jpeg.end());
  return out;
}

TEST(V4l2Convert, MjpegFrames) {
  const cv::Mat card = gradient_card(320, 240);
  const auto jpeg = jpeg_of(card);
  auto bgr = convert_buffer(kFourccMjpeg, 320, 240, jpeg.data(), jpeg.size());
  ASSERT_TRUE(bgr.ok()) << bgr.error().message;
  cv::Mat diff;
  cv::absdiff(*bgr, card, diff);
  for (int ch = 0; ch < 3; ++ch) EXPECT_LT(cv::mean(diff)[ch], 3.0) << ch;

  // The same frame as a UVC camera sends it (no DHT), with the driver's
  // zero padding after the end-of-image marker.
  auto uvc = without_dht(jpeg);
  ASSERT_LT(uvc.size(), jpeg.size()) << "the encoder wrote Huffman tables";
  uvc.resize(uvc.size() + 512, 0);
  auto decoded = convert_buffer(kFourccMjpeg, 320, 240, uvc.data(), uvc.size());
  ASSERT_TRUE(decoded.ok()) << decoded.error().message;
  cv::absdiff(*decoded, *bgr, diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0) << "same pixels with the standard tables";
}

TEST(V4l2Convert, BadMjpegFramesAreErrors) {
  const auto jpeg = jpeg_of(gradient_card(320, 240));
  auto wrong_size = convert_buffer(kFourccMjpeg, 640, 480, jpeg.data(), jpeg.size());
  ASSERT_FALSE(wrong_size.ok());
  EXPECT_TRUE(contains(wrong_size.error().message, "320x240")) << wrong_size.error().message;
  std::vector<std::uint8_t> garbage(4096, 0x55);
  auto not_jpeg = convert_buffer(kFourccMjpeg, 320, 240, garbage.data(), garbage.size());
  ASSERT_FALSE(not_jpeg.ok());
  EXPECT_TRUE(contains(not_jpeg.error().message, "not a JPEG")) << not_jpeg.error().message;
  // Only the headers survived (a USB transfer cut short).
  std::vector<std::uint8_t> headers(jpeg.begin(), jpeg.begin() + 200);
  EXPECT_FALSE(convert_buffer(kFourccMjpeg, 320, 240, headers.data(), headers.size()).ok());
}

TEST(V4l2Camera, MissingDeviceIsAClearError) {
  auto cam = V4l2Camera::open("/dev/video99");
  ASSERT_FALSE(cam.ok());
  EXPECT_EQ(cam.error().message.rfind("/dev/video99: no such device", 0), 0u)
      << cam.error().message;
}

TEST(V4l2Camera, SomethingThatIsNotACameraIsAClearError) {
  auto null_dev = V4l2Camera::open("/dev/null");
  ASSERT_FALSE(null_dev.ok());
  EXPECT_EQ(null_dev.error().message, "/dev/null: not a V4L2 device");

  const std::string file =
      (std::filesystem::temp_directory_path() / "nadir_not_a_camera.txt").string();
  std::ofstream(file) << "hello\n";
  auto regular = V4l2Camera::open(file);
  ASSERT_FALSE(regular.ok());
  EXPECT_TRUE(contains(regular.error().message, "not a V4L2 device")) << regular.error().message;
  std::filesystem::remove(file);

  auto dir = V4l2Camera::open("/");
  ASSERT_FALSE(dir.ok());
  EXPECT_TRUE(contains(dir.error().message, "/: ")) << dir.error().message;
}

}  // namespace
}  // namespace nadir
