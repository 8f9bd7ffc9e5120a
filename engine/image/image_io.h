// Image files and blobs (PNG and JPEG) through libpng and libjpeg-turbo
// directly: OpenCV's imgcodecs would load GDAL, GDCM and a dozen other codec
// libraries into every binary. The header is checked before any pixel is
// decoded (a megapixel cap bounds memory), a truncated image is an error, and
// decoder warnings are returned, never printed.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>
#include <span>
#include <string>
#include <vector>

#include "engine/common/expected.h"

namespace nadir {

// What the decoded cv::Mat holds: 8 bits a channel, except GrayKeepDepth,
// grey with a 16-bit PNG's 16 bits kept (CV_16U; ground-truth disparity
// maps store sub-pixel values in them), 8 bits for any other file.
enum class ImageColor { Bgr, Gray, GrayKeepDepth };

struct ImageLimits {
  // 40 MP: twice the largest camera in the thesis' sizing table (2300x1725 =
  // 4 MP) ten times over, and 120 MB decoded as BGR.
  double max_megapixels = 40;
  std::uint64_t max_file_bytes = 256ull << 20;
};

struct ImageHeader {
  std::string format;  // "PNG" or "JPEG"
  int width = 0, height = 0;
};

struct DecodedImage {
  cv::Mat image;
  std::vector<std::string> warnings;  // the decoder's, for the caller to report or drop
};

// `what` names the source in messages ("left.png", "capture 2 blob").
Expected<ImageHeader> probe_image(std::span<const std::uint8_t> bytes, const std::string& what);
Expected<DecodedImage> decode_image(std::span<const std::uint8_t> bytes, ImageColor color,
                                    const std::string& what, const ImageLimits& limits = {});
// Reads a regular file (a FIFO or device is refused at once) and decodes it.
Expected<DecodedImage> read_image(const std::string& path, ImageColor color,
                                  const ImageLimits& limits = {});

// 8-bit gray, BGR or BGRA (16-bit gray too for PNG). Fast settings: frames
// are encoded while a mission runs.
Expected<std::vector<std::uint8_t>> encode_png(const cv::Mat& image);
Expected<std::vector<std::uint8_t>> encode_jpeg(const cv::Mat& image, int quality = 90);
// encode_png + an atomic write (never over a device or a FIFO).
Status write_png(const std::string& path, const cv::Mat& image);

// .png, .jpg, .jpeg (any case): the files decode_image reads.
bool has_image_extension(const std::string& path);

}  // namespace nadir
