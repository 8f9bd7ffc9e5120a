// The two codecs behind image_io.h (private to engine/image): each decodes
// after checking the header against the limits, and encodes 8-bit images.
#pragma once

#include "engine/image/image_io.h"

namespace nadir::image_detail {

// Fills `error` and returns false when the size breaks the limits.
bool size_within_limits(long long width, long long height, const ImageLimits& limits,
                        std::string& error);

bool is_png(std::span<const std::uint8_t> bytes);
bool is_jpeg(std::span<const std::uint8_t> bytes);

Expected<ImageHeader> probe_png(std::span<const std::uint8_t> bytes, const std::string& what);
Expected<DecodedImage> decode_png(std::span<const std::uint8_t> bytes, ImageColor color,
                                  const std::string& what, const ImageLimits& limits);
Expected<std::vector<std::uint8_t>> encode_png(const cv::Mat& image);

Expected<ImageHeader> probe_jpeg(std::span<const std::uint8_t> bytes, const std::string& what);
Expected<DecodedImage> decode_jpeg(std::span<const std::uint8_t> bytes, ImageColor color,
                                   const std::string& what, const ImageLimits& limits);
Expected<std::vector<std::uint8_t>> encode_jpeg(const cv::Mat& image, int quality);

}  // namespace nadir::image_detail
