// V4L2 format choice and buffer conversion (OpenCV's cvtColor, engine/image's JPEG).
#include "engine/camera/v4l2_format.h"

#include <algorithm>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

#include "engine/image/image_io.h"

namespace nadir {

std::string fourcc_name(std::uint32_t fourcc) {
  std::string s(4, '?');
  for (int i = 0; i < 4; ++i) {
    const char c = char((fourcc >> (8 * i)) & 0xff);
    if (c >= 32 && c < 127) s[i] = c;
  }
  return s;
}

bool is_supported_fourcc(std::uint32_t f) {
  return f == kFourccYuyv || f == kFourccMjpeg || f == kFourccJpeg || f == kFourccGrey;
}

Expected<V4l2FormatChoice> choose_format(const std::vector<V4l2FormatOffer>& offers,
                                         const V4l2FormatRequest& request,
                                         const std::string& device) {
  auto rank = [&](std::uint32_t f) {
    const auto it = std::find(request.preference.begin(), request.preference.end(), f);
    if (it != request.preference.end()) return int(it - request.preference.begin());
    return is_supported_fourcc(f) ? int(request.preference.size())
                                  : -1;  // decodable, not preferred
  };
  const V4l2FormatOffer* best = nullptr;
  long best_cost = 0;
  int best_rank = 0;
  for (const V4l2FormatOffer& o : offers) {
    const int r = rank(o.fourcc);
    if (r < 0 || o.width <= 0 || o.height <= 0) continue;
    const long cost =
        std::labs(long(o.width) - request.width) + std::labs(long(o.height) - request.height);
    if (!best || cost < best_cost || (cost == best_cost && r < best_rank)) {
      best = &o;
      best_cost = cost;
      best_rank = r;
    }
  }
  if (!best) {
    std::string list;
    for (const V4l2FormatOffer& o : offers)
      list += (list.empty() ? "" : ", ") + fourcc_name(o.fourcc) + " " + std::to_string(o.width) +
              "x" + std::to_string(o.height);
    return Error{device +
                 ": unsupported pixel formats (Nadir decodes MJPG, YUYV, GREY); it offers: " +
                 (list.empty() ? std::string("nothing") : list)};
  }
  return V4l2FormatChoice{best->fourcc, best->width, best->height, best_cost == 0};
}

Expected<cv::Mat> convert_buffer(std::uint32_t fourcc, int width, int height,
                                 const std::uint8_t* data, std::size_t bytes,
                                 std::size_t bytes_per_line) {
  if (width <= 0 || height <= 0 || !data) return Error{"frame conversion: empty buffer or size"};
  const std::string what =
      fourcc_name(fourcc) + " " + std::to_string(width) + "x" + std::to_string(height);
  cv::Mat bgr;
  if (fourcc == kFourccYuyv || fourcc == kFourccGrey) {
    const std::size_t bpp = fourcc == kFourccYuyv ? 2 : 1;
    const std::size_t stride = bytes_per_line ? bytes_per_line : std::size_t(width) * bpp;
    if (stride < std::size_t(width) * bpp ||
        bytes < stride * std::size_t(height - 1) + std::size_t(width) * bpp)
      return Error{"frame conversion: " + what + " buffer too short (" + std::to_string(bytes) +
                   " bytes)"};
    const cv::Mat raw(height, width, bpp == 2 ? CV_8UC2 : CV_8UC1, const_cast<std::uint8_t*>(data),
                      stride);
    cv::cvtColor(raw, bgr, bpp == 2 ? cv::COLOR_YUV2BGR_YUYV : cv::COLOR_GRAY2BGR);
    return bgr;
  }
  if (fourcc == kFourccMjpeg || fourcc == kFourccJpeg) {
    if (bytes < 4 || data[0] != 0xFF || data[1] != 0xD8)
      return Error{"frame conversion: " + what + ": not a JPEG frame (corrupt or truncated)"};
    auto decoded = decode_image({data, bytes}, ImageColor::Bgr, "frame conversion: " + what);
    if (!decoded) return decoded.error();
    bgr = decoded->image;
    if (bgr.cols != width || bgr.rows != height)
      return Error{"frame conversion: " + what + ": the JPEG is " + std::to_string(bgr.cols) + "x" +
                   std::to_string(bgr.rows)};
    return bgr;
  }
  return Error{"frame conversion: unsupported pixel format " + fourcc_name(fourcc)};
}

}  // namespace nadir
