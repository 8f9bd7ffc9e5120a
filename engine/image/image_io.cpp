// image_io.h: format by signature, the shared size check, files.
#include "engine/image/image_io.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "engine/common/file_bytes.h"
#include "engine/common/input_file.h"
#include "engine/image/codecs.h"

namespace nadir {
namespace image_detail {

bool size_within_limits(long long width, long long height, const ImageLimits& limits,
                        std::string& error) {
  if (width <= 0 || height <= 0) {
    error =
        "the header declares " + std::to_string(width) + "x" + std::to_string(height) + " pixels";
    return false;
  }
  const double megapixels = double(width) * double(height) / 1e6;
  if (megapixels > limits.max_megapixels) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "the header declares %lldx%lld pixels (%.1f MP), over the limit of %.0f MP",
                  width, height, megapixels, limits.max_megapixels);
    error = text;
    return false;
  }
  return true;
}

}  // namespace image_detail

namespace {

Error unknown_format(const std::string& what, std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return Error{what + ": empty file, not an image"};
  return Error{what + ": not a PNG or JPEG image"};
}

}  // namespace

Expected<ImageHeader> probe_image(std::span<const std::uint8_t> bytes, const std::string& what) {
  if (image_detail::is_png(bytes)) return image_detail::probe_png(bytes, what);
  if (image_detail::is_jpeg(bytes)) return image_detail::probe_jpeg(bytes, what);
  return unknown_format(what, bytes);
}

Expected<DecodedImage> decode_image(std::span<const std::uint8_t> bytes, ImageColor color,
                                    const std::string& what, const ImageLimits& limits) {
  if (image_detail::is_png(bytes)) return image_detail::decode_png(bytes, color, what, limits);
  if (image_detail::is_jpeg(bytes)) return image_detail::decode_jpeg(bytes, color, what, limits);
  return unknown_format(what, bytes);
}

Expected<DecodedImage> read_image(const std::string& path, ImageColor color,
                                  const ImageLimits& limits) {
  auto file = InputFile::open(path);
  if (!file) return file.error();
  auto bytes = file->read_all(path, limits.max_file_bytes);
  if (!bytes) return bytes.error();
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes->data());
  return decode_image({data, bytes->size()}, color, path, limits);
}

Expected<std::vector<std::uint8_t>> encode_png(const cv::Mat& image) {
  return image_detail::encode_png(image);
}

Expected<std::vector<std::uint8_t>> encode_jpeg(const cv::Mat& image, int quality) {
  return image_detail::encode_jpeg(image, quality);
}

Status write_png(const std::string& path, const cv::Mat& image) {
  auto png = encode_png(image);
  if (!png) return Error{path + ": " + png.error().message};
  return write_file_atomically(
      path, std::string_view(reinterpret_cast<const char*>(png->data()), png->size()));
}

bool has_image_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

}  // namespace nadir
