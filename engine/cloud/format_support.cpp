// Helpers shared by the thesis-PPM and PLY cloud readers and writers.
#include "engine/cloud/format_support.h"

#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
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

namespace {

// Powers of ten that are exact doubles.
constexpr double kExactPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                  1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                  1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

constexpr std::uint64_t kPow10[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};

// The run of decimal digits at the start of the 8 bytes at p: how many (0-8)
// and their value. Eight characters at a time (SWAR): bytes XOR '0' are the
// digit values for digits and >= 10 for anything else.
int eight_digits(const char* p, std::uint64_t& value) {
  std::uint64_t x;
  std::memcpy(&x, p, 8);
  x ^= 0x3030303030303030ull;
  const std::uint64_t non_digit =
      (((x & 0x7f7f7f7f7f7f7f7full) + 0x7676767676767676ull) | x) & 0x8080808080808080ull;
  const int n = non_digit ? std::countr_zero(non_digit) / 8 : 8;
  if (n == 0) return 0;
  x <<= 8 * (8 - n);  // drop what follows; the zero bytes become leading zeros
  x = x * 10 + (x >> 8);
  x = (((x & 0x000000ff000000ffull) * (100 + (1000000ull << 32))) +
       (((x >> 16) & 0x000000ff000000ffull) * (1 + (10000ull << 32)))) >>
      32;
  value = x & 0xffffffffull;
  return n;
}

// Appends the digits at p to mantissa (mantissa * 10^n + digits) and counts
// them; returns the first non-digit. Past 19 digits the mantissa is garbage
// and the caller refuses the number anyway. Fractions (typically 7-9
// digits) go eight at a time; short runs one by one.
const char* scan_digits(const char* p, const char* e, std::uint64_t& mantissa, int& digits,
                        bool swar) {
  if constexpr (std::endian::native == std::endian::little) {
    if (swar && e - p >= 8) {
      std::uint64_t v = 0;
      const int n = eight_digits(p, v);
      mantissa = mantissa * kPow10[n] + v;
      digits += n;
      p += n;
      if (n < 8) return p;
    }
  }
  for (; p < e && unsigned(*p - '0') < 10; ++p, ++digits)
    mantissa = mantissa * 10 + std::uint64_t(*p - '0');
  return p;
}

// Clinger's fast path for "[-]digits[.digits]" (what our writers produce
// for ordinary values): with the digits as an integer M <= 2^53 and at most
// 22 of them after the point, M / 10^p is one correctly rounded division.
// Returns nullptr when the text needs the general parser.
const char* parse_simple_decimal(const char* s, const char* e, double& value) {
  const char* p = s;
  const bool negative = p < e && *p == '-';
  if (negative) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction_digits = 0;
  const char* const digits_start = p;
  p = scan_digits(p, e, mantissa, digits, false);
  if (p < e && *p == '.') {
    ++p;
    const int before = digits;
    p = scan_digits(p, e, mantissa, digits, true);
    fraction_digits = digits - before;
  }
  if (digits == 0 || digits > 19 || fraction_digits > 22 || mantissa > (1ull << 53) ||
      p == digits_start)
    return nullptr;
  if (p < e && (*p == 'e' || *p == 'E')) return nullptr;  // exponent: general parser
  const double magnitude = double(mantissa) / kExactPow10[fraction_digits];
  value = negative ? -magnitude : magnitude;
  return p;
}

}  // namespace

namespace {

// A float keeps 24 of the double's 53 significand bits; narrowing d rounds
// like the direct float parse unless the 29 dropped bits are exactly one
// half, or d is outside the normal float range.
bool narrows_like_float_parse(double d) {
  const double magnitude = std::fabs(d);
  const std::uint64_t dropped = std::bit_cast<std::uint64_t>(d) & ((1ull << 29) - 1);
  return d == 0 ||
         (magnitude >= double(std::numeric_limits<float>::min()) &&
          magnitude <= double(std::numeric_limits<float>::max()) && dropped != (1ull << 28));
}

}  // namespace

const char* parse_simple_float(const char* first, const char* last, float& value) {
  double d = 0;
  const char* p = parse_simple_decimal(first, last, d);
  if (!p || !narrows_like_float_parse(d)) return nullptr;
  value = float(d);
  return p;
}

std::from_chars_result parse_float(const char* first, const char* last, float& value) {
  if (const char* p = parse_simple_float(first, last, value)) return {p, std::errc()};
  double d = 0;
  const std::from_chars_result r = std::from_chars(first, last, d);
  if (r.ec == std::errc() && narrows_like_float_parse(d)) {
    value = float(d);
    return r;
  }
  return std::from_chars(first, last, value);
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

std::optional<PixelProblem> find_pixel_problem(const PointCloud& cloud, RgbImage* image) {
  if (!size_in_limits(cloud.width, cloud.height))
    return cloud.points.empty() ? std::nullopt : std::optional(PixelProblem{0, false, 0});
  const std::size_t w = std::size_t(cloud.width), h = std::size_t(cloud.height);
  std::uint8_t* rgb = nullptr;
  if (image) {
    image->width = cloud.width;
    image->height = cloud.height;
    image->rgb.assign(w * h * 3, 0);
    rgb = image->rgb.data();
  }
  if (cloud.points.empty()) return std::nullopt;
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
    if (rgb) {
      rgb[3 * pixel] = p.r;
      rgb[3 * pixel + 1] = p.g;
      rgb[3 * pixel + 2] = p.b;
    }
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

namespace {
bool is_time_byte(char c) {
  const unsigned char u = static_cast<unsigned char>(c);
  return u > 0x20 && u != 0x7f;  // UTF-8 and other high bytes pass through
}
}  // namespace

bool is_valid_time_token(std::string_view time) {
  if (time.empty()) return false;
  for (char c : time)
    if (!is_time_byte(c)) return false;
  return true;
}

std::string time_token_for_writing(std::string_view time) {
  if (time.empty()) return "0";
  std::string token(time);
  for (char& c : token)
    if (!is_time_byte(c)) c = '_';
  return token;
}

Status check_cloud_for_writing(const PointCloud& cloud, std::string_view what) {
  const std::string name(what);
  if (!size_in_limits(cloud.width, cloud.height))
    return Error{name + ": cloud size " + std::to_string(cloud.width) + " x " +
                 std::to_string(cloud.height) + " is outside the supported limits (at most " +
                 std::to_string(kMaxImageSidePx) + " a side, " + std::to_string(kMaxImagePixels) +
                 " pixels)"};
  if (!cloud.time.empty() && !is_valid_time_token(cloud.time))
    return Error{name + ": cloud time " + quote(cloud.time) +
                 " is not a single token (no blanks or control characters allowed)"};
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
