// Helpers shared by the thesis-PPM and PLY cloud readers and writers.
#include "engine/cloud/format_support.h"

#include <charconv>
#include <cstring>
#include <vector>

namespace nadir::cloud_io {

bool LineReader::next(std::string_view& line) {
  if (pos_ >= bytes_.size()) return false;
  const char* begin = bytes_.data() + pos_;
  const std::size_t rest = bytes_.size() - pos_;
  const void* newline = std::memchr(begin, '\n', rest);
  const std::size_t length =
      newline ? std::size_t(static_cast<const char*>(newline) - begin) : rest;
  last_had_newline_ = newline != nullptr;
  pos_ += length + (newline ? 1 : 0);
  ++line_number_;
  line = std::string_view(begin, length);
  return true;
}

std::string_view next_token(std::string_view line, std::size_t& pos) {
  while (pos < line.size() && is_blank(line[pos])) ++pos;
  const std::size_t start = pos;
  while (pos < line.size() && !is_blank(line[pos])) ++pos;
  return line.substr(start, pos - start);
}

std::size_t count_tokens(std::string_view line) {
  std::size_t pos = 0, n = 0;
  while (!next_token(line, pos).empty()) ++n;
  return n;
}

bool parse_uint64(std::string_view token, std::uint64_t& value) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return !token.empty() && ec == std::errc() && ptr == end;
}

bool parse_int(std::string_view token, long long& value) {
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, value);
  return !token.empty() && ec == std::errc() && ptr == end;
}

std::string quote(std::string_view text) {
  constexpr std::size_t kMaxShown = 40;
  std::string out = "'";
  const std::size_t shown = std::min(text.size(), kMaxShown);
  for (std::size_t k = 0; k < shown; ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += char(c);
    } else {
      static constexpr char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  out += text.size() > kMaxShown ? "'..." : "'";
  return out;
}

namespace {

bool size_in_limits(int width, int height) {
  return width >= 0 && height >= 0 && width <= kMaxImageSidePx && height <= kMaxImageSidePx &&
         std::uint64_t(width) * std::uint64_t(height) <= kMaxImagePixels;
}

}  // namespace

std::optional<PixelProblem> find_pixel_problem(const PointCloud& cloud) {
  if (cloud.points.empty()) return std::nullopt;
  if (!size_in_limits(cloud.width, cloud.height)) return PixelProblem{0, false, 0};
  const std::size_t w = std::size_t(cloud.width), h = std::size_t(cloud.height);
  // One bit a pixel: at most 12.5 MB at the size limit.
  std::vector<std::uint64_t> used((w * h + 63) / 64, 0);
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    if (p.row >= h || p.col >= w) return PixelProblem{k, false, 0};
    const std::size_t pixel = std::size_t(p.row) * w + p.col;
    const std::uint64_t bit = std::uint64_t(1) << (pixel & 63);
    if (used[pixel >> 6] & bit) {
      std::size_t first = 0;  // only on the error path: a linear search is fine
      while (cloud.points[first].row != p.row || cloud.points[first].col != p.col) ++first;
      return PixelProblem{k, true, first};
    }
    used[pixel >> 6] |= bit;
  }
  return std::nullopt;
}

std::string describe_pixel_problem(const PointCloud& cloud, const PixelProblem& problem,
                                   std::string_view noun) {
  const CloudPoint& p = cloud.points[problem.index];
  const std::string where =
      "pixel (row " + std::to_string(p.row) + ", column " + std::to_string(p.col) + ")";
  const std::string n(noun);
  if (problem.duplicate)
    return n + " " + std::to_string(problem.index + 1) + " is on " + where +
           ", which already has " + n + " " + std::to_string(problem.first_index + 1);
  return n + " " + std::to_string(problem.index + 1) + " is on " + where + ", outside the " +
         std::to_string(cloud.width) + " x " + std::to_string(cloud.height) + " image";
}

RgbImage image_from_point_colours(const PointCloud& cloud) {
  RgbImage image;
  if (!size_in_limits(cloud.width, cloud.height)) return image;
  image.width = cloud.width;
  image.height = cloud.height;
  image.rgb.assign(std::size_t(cloud.width) * std::size_t(cloud.height) * 3, 0);
  for (const CloudPoint& p : cloud.points) {
    if (p.row >= cloud.height || p.col >= cloud.width) continue;
    const std::size_t at = (std::size_t(p.row) * std::size_t(cloud.width) + p.col) * 3;
    image.rgb[at] = p.r;
    image.rgb[at + 1] = p.g;
    image.rgb[at + 2] = p.b;
  }
  return image;
}

RgbImage image_for_writing(const PointCloud& cloud) {
  const RgbImage& im = cloud.image;
  if (im.width == cloud.width && im.height == cloud.height && size_in_limits(im.width, im.height) &&
      im.rgb.size() == std::size_t(im.width) * std::size_t(im.height) * 3)
    return im;
  return image_from_point_colours(cloud);
}

std::string time_token_for_writing(std::string_view time) {
  if (time.empty()) return "0";
  std::string token(time);
  for (char& c : token)
    if (is_blank(c) || c == '\n' || c == '\0') c = '_';
  return token;
}

Status check_cloud_for_writing(const PointCloud& cloud, std::string_view what) {
  const std::string name(what);
  if (!size_in_limits(cloud.width, cloud.height))
    return Error{name + ": cloud size " + std::to_string(cloud.width) + " x " +
                 std::to_string(cloud.height) + " is outside the supported limits (at most " +
                 std::to_string(kMaxImageSidePx) + " a side, " + std::to_string(kMaxImagePixels) +
                 " pixels)"};
  if (time_token_for_writing(cloud.time) != cloud.time && !cloud.time.empty())
    return Error{name + ": cloud time " + quote(cloud.time) +
                 " is not a single token (no blanks or newlines allowed)"};
  if (const auto problem = find_pixel_problem(cloud))
    return Error{name + ": " + describe_pixel_problem(cloud, *problem, "point")};
  return Ok{};
}

void append_float(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_uint(std::string& out, std::uint64_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

}  // namespace nadir::cloud_io
