// Reader and writer for the thesis' PPM point cloud files. The reader is the
// hot path for loading captures: one pass, std::from_chars, no allocation per
// line, and every malformation reported with its line or byte offset.
#include "engine/cloud/thesis_format.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <utility>

#include "engine/cloud/format_support.h"

namespace nadir {
namespace {

using cloud_io::is_blank;
using cloud_io::quote;

// "# 0 0 0 0 0 0 0 0 0\n": no point line is shorter, so a point count that
// needs more bytes than the file has left is rejected before reserving.
constexpr std::size_t kMinPointLineBytes = 20;
constexpr int kPointFields = 9;
constexpr const char* kFieldNames[kPointFields] = {"x", "y", "z", "r", "g", "b", "i", "j", "d"};
constexpr const char* kPointLayout = "'# x y z r g b i j d'";

class Parser {
 public:
  Parser(std::string_view bytes, std::string_view source_name)
      : bytes_(bytes), name_(source_name), lines_(bytes) {}

  Expected<PointCloud> parse();

 private:
  Error at_line(std::size_t line, const std::string& what) const {
    return Error{std::string(name_) + ": line " + std::to_string(line) + ": " + what};
  }
  Error at_offset(std::size_t offset, const std::string& what) const {
    return Error{std::string(name_) + ": byte offset " + std::to_string(offset) + ": " + what};
  }
  // Parses one point line; on failure returns the problem (without location).
  bool parse_point(std::string_view line, CloudPoint& p, std::string& problem) const;

  std::string_view bytes_;
  std::string_view name_;
  cloud_io::LineReader lines_;
};

std::string field_label(int field) {
  return std::string(kFieldNames[field]) + " (field " + std::to_string(field + 1) + ")";
}

std::string_view token_at(const char* s, const char* e) {
  const char* t = s;
  while (t < e && !is_blank(*t)) ++t;
  return std::string_view(s, std::size_t(t - s));
}

// The line as Nadir and the thesis write it -- "# x y z r g b i j d", single
// spaces, plain decimals, colours 0-255, pixels in range -- in one pass.
// False for anything else, which parse_point then reads (and explains).
bool parse_point_fast(std::string_view line, CloudPoint& p) {
  const char* s = line.data();
  const char* const e = s + line.size();
  if (e - s < 3 || s[1] != ' ') return false;
  s += 2;
  float reals[4];
  unsigned ints[5];
  for (int field = 0; field < kPointFields; ++field) {
    if (field > 0) {
      if (s == e || *s != ' ') return false;
      ++s;
    }
    if (field < 3 || field == 8) {
      s = cloud_io::parse_simple_float(s, e, reals[field < 3 ? field : 3]);
      if (!s) return false;
    } else {
      const char* const start = s;
      unsigned v = 0;
      for (; s < e && unsigned(*s - '0') < 10 && s - start < 5; ++s)
        v = v * 10 + unsigned(*s - '0');
      if (s == start || (s < e && unsigned(*s - '0') < 10)) return false;
      ints[field - 3] = v;
    }
  }
  if (s != e) return false;
  if ((ints[0] | ints[1] | ints[2]) > 255) return false;
  if (ints[3] >= unsigned(cloud_io::kMaxImageSidePx) ||
      ints[4] >= unsigned(cloud_io::kMaxImageSidePx))
    return false;
  p.x_m = reals[0];
  p.y_m = reals[1];
  p.z_m = reals[2];
  p.disparity_px = reals[3];
  p.r = std::uint8_t(ints[0]);
  p.g = std::uint8_t(ints[1]);
  p.b = std::uint8_t(ints[2]);
  p.row = std::uint16_t(ints[3]);
  p.col = std::uint16_t(ints[4]);
  return true;
}

bool Parser::parse_point(std::string_view line, CloudPoint& p, std::string& problem) const {
  const char* s = line.data() + 1;  // after '#'
  const char* const e = line.data() + line.size();
  if (s == e || !is_blank(*s)) {
    problem = "expected a point line " + std::string(kPointLayout) + ", found " + quote(line);
    return false;
  }
  float reals[4];     // x y z d
  long long ints[5];  // r g b i j
  for (int field = 0; field < kPointFields; ++field) {
    while (s < e && is_blank(*s)) ++s;
    if (s == e) {
      problem = "expected 9 numbers (x y z r g b i j d), found " + std::to_string(field);
      return false;
    }
    const bool is_real = field < 3 || field == 8;
    std::from_chars_result result;
    if (is_real) {
      float& v = reals[field < 3 ? field : 3];
      result = cloud_io::parse_float(s, e, v);
      if (result.ec == std::errc() && !std::isfinite(v)) {
        problem = field_label(field) + " is not finite: " + quote(token_at(s, e));
        return false;
      }
    } else {
      result = std::from_chars(s, e, ints[field - 3]);
    }
    const bool whole_token = result.ptr != s && (result.ptr == e || is_blank(*result.ptr));
    if (!whole_token || result.ec == std::errc::invalid_argument) {
      problem = "expected " + std::string(is_real ? "a number" : "an integer") + " for " +
                field_label(field) + ", found " + quote(token_at(s, e));
      return false;
    }
    if (result.ec == std::errc::result_out_of_range) {
      problem = field_label(field) + " is out of range: " + quote(token_at(s, e));
      return false;
    }
    s = result.ptr;
  }
  while (s < e && is_blank(*s)) ++s;
  if (s != e) {
    problem = "expected 9 numbers (x y z r g b i j d), found " +
              std::to_string(cloud_io::count_tokens(line) - 1);
    return false;
  }
  for (int c = 0; c < 3; ++c) {
    if (ints[c] < 0 || ints[c] > 255) {
      problem = "colour " + field_label(c + 3) + " must be 0-255, found " + std::to_string(ints[c]);
      return false;
    }
  }
  for (int k = 3; k < 5; ++k) {
    if (ints[k] < 0 || ints[k] >= cloud_io::kMaxImageSidePx) {
      problem = "pixel " + std::string(k == 3 ? "row " : "column ") + field_label(k + 3) +
                " must be in 0-" + std::to_string(cloud_io::kMaxImageSidePx - 1) + ", found " +
                std::to_string(ints[k]);
      return false;
    }
  }
  p.x_m = reals[0];
  p.y_m = reals[1];
  p.z_m = reals[2];
  p.disparity_px = reals[3];
  p.r = std::uint8_t(ints[0]);
  p.g = std::uint8_t(ints[1]);
  p.b = std::uint8_t(ints[2]);
  p.row = std::uint16_t(ints[3]);
  p.col = std::uint16_t(ints[4]);
  return true;
}

Expected<PointCloud> Parser::parse() {
  if (bytes_.empty())
    return Error{std::string(name_) + ": empty file, expected a thesis point cloud ('P6')"};
  std::string_view line;
  lines_.next(line);
  if (line != "P6") return at_line(1, "expected 'P6' (thesis point cloud), found " + quote(line));

  PointCloud cloud;
  // "#time= <t>": kept verbatim, it names the capture.
  if (!lines_.next(line)) return at_line(2, "expected '#time= <timestamp>', found end of file");
  {
    std::size_t pos = 0;
    const std::string_view key = cloud_io::next_token(line, pos);
    const std::string_view value = cloud_io::next_token(line, pos);
    const std::string_view extra = cloud_io::next_token(line, pos);
    if (key != "#time=" || value.empty() || !extra.empty())
      return at_line(
          2, "expected '#time= <timestamp>' with one timestamp token, found " + quote(line));
    if (!cloud_io::is_valid_time_token(value))
      return at_line(2, "timestamp " + quote(value) + " contains control characters");
    cloud.time = std::string(value);
  }
  std::uint64_t count = 0;
  if (!lines_.next(line)) return at_line(3, "expected '#pointcount= <N>', found end of file");
  {
    std::size_t pos = 0;
    const std::string_view key = cloud_io::next_token(line, pos);
    const std::string_view value = cloud_io::next_token(line, pos);
    const std::string_view extra = cloud_io::next_token(line, pos);
    if (key != "#pointcount=" || value.empty() || !extra.empty())
      return at_line(3, "expected '#pointcount= <N>', found " + quote(line));
    if (!cloud_io::parse_uint64(value, count))
      return at_line(3,
                     "expected the point count as a non-negative integer, found " + quote(value));
    if (count > cloud_io::kMaxImagePixels)
      return at_line(3, "point count " + std::to_string(count) + " exceeds the limit of " +
                            std::to_string(cloud_io::kMaxImagePixels));
    const std::size_t remaining = bytes_.size() - lines_.offset();
    if (count > remaining / kMinPointLineBytes)
      return at_line(3, "point count " + std::to_string(count) + " cannot fit in the remaining " +
                            std::to_string(remaining) +
                            " bytes of the file (a point line takes at least " +
                            std::to_string(kMinPointLineBytes) + ")");
  }

  // Huge pages for the point array (7 MB at 640x480), asked for before the
  // first touch: fresh 4 KiB pages would cost more than parsing into them.
  cloud.points.reserve(std::size_t(count));
  cloud.points.resize(std::size_t(count));
  std::string problem;
  for (std::size_t k = 0; k < count; ++k) {
    if (!lines_.next(line))
      return at_line(lines_.line_number() + 1, "expected point " + std::to_string(k + 1) +
                                                   " of the " + std::to_string(count) +
                                                   " declared in line 3, found end of file");
    if (line.empty() || line[0] != '#')
      return at_line(lines_.line_number(), "the file declares " + std::to_string(count) +
                                               " points in line 3 but has " + std::to_string(k) +
                                               " point lines; expected " + kPointLayout +
                                               ", found " + quote(line));
    if (!parse_point_fast(line, cloud.points[k]) && !parse_point(line, cloud.points[k], problem))
      return at_line(lines_.line_number(), problem);
  }

  // "<width> <height>"
  if (!lines_.next(line))
    return at_line(lines_.line_number() + 1,
                   "expected the image size '<width> <height>', found end of file");
  const std::size_t size_line = lines_.line_number();
  if (!line.empty() && line[0] == '#')
    return at_line(size_line, "more point lines than the " + std::to_string(count) +
                                  " declared in line 3: " + quote(line));
  {
    std::size_t pos = 0;
    const std::string_view w = cloud_io::next_token(line, pos);
    const std::string_view h = cloud_io::next_token(line, pos);
    const std::string_view extra = cloud_io::next_token(line, pos);
    long long width = 0, height = 0;
    if (!cloud_io::parse_int(w, width) || !cloud_io::parse_int(h, height) || !extra.empty())
      return at_line(size_line, "expected the image size '<width> <height>', found " + quote(line));
    if (width < 0 || height < 0 || width > cloud_io::kMaxImageSidePx ||
        height > cloud_io::kMaxImageSidePx ||
        std::uint64_t(width) * std::uint64_t(height) > cloud_io::kMaxImagePixels)
      return at_line(size_line, "image size " + std::to_string(width) + " x " +
                                    std::to_string(height) + " is outside the limits (0-" +
                                    std::to_string(cloud_io::kMaxImageSidePx) + " a side, " +
                                    std::to_string(cloud_io::kMaxImagePixels) + " pixels)");
    cloud.width = int(width);
    cloud.height = int(height);
  }
  const std::uint64_t pixels = std::uint64_t(cloud.width) * std::uint64_t(cloud.height);
  if (count > pixels)
    return at_line(size_line, "the file declares " + std::to_string(count) +
                                  " points but the image has only " + std::to_string(pixels) +
                                  " pixels");

  // The max colour must be "255" alone: the thesis' reader skips exactly one
  // byte after it, so "255\r" or "255 " would shift the image.
  if (!lines_.next(line))
    return at_line(size_line + 1, "expected the max colour value '255', found end of file");
  if (line != "255")
    return at_line(lines_.line_number(),
                   "expected the max colour value '255' alone on its line, found " + quote(line));
  const std::size_t image_offset = lines_.offset();
  const std::size_t image_bytes = std::size_t(pixels) * 3;
  if (!lines_.last_had_newline() && image_bytes > 0)
    return at_offset(image_offset, "image truncated: expected a newline and " +
                                       std::to_string(image_bytes) + " image bytes, found none");
  const std::size_t remaining = bytes_.size() - image_offset;
  if (remaining < image_bytes)
    return at_offset(bytes_.size(), "image truncated: expected " + std::to_string(image_bytes) +
                                        " bytes (" + std::to_string(cloud.width) + " x " +
                                        std::to_string(cloud.height) + " x 3), found " +
                                        std::to_string(remaining));
  if (remaining > image_bytes)
    return at_offset(image_offset + image_bytes, std::to_string(remaining - image_bytes) +
                                                     " bytes of trailing garbage after the image");

  if (const auto problem_pixel = cloud_io::find_pixel_problem(cloud))
    return at_line(4 + problem_pixel->index,
                   cloud_io::describe_pixel_problem(cloud, *problem_pixel, "point"));

  cloud.image.width = cloud.width;
  cloud.image.height = cloud.height;
  cloud.image.rgb.assign(reinterpret_cast<const std::uint8_t*>(bytes_.data()) + image_offset,
                         reinterpret_cast<const std::uint8_t*>(bytes_.data()) + bytes_.size());
  return cloud;
}

}  // namespace

Expected<PointCloud> parse_thesis_cloud(std::string_view bytes, std::string_view source_name) {
  return Parser(bytes, source_name).parse();
}

std::string format_thesis_cloud(const PointCloud& cloud) {
  const RgbImage image = cloud_io::image_for_writing(cloud);
  std::string out;
  out.reserve(64 + cloud.points.size() * 72 + image.rgb.size());
  out += "P6\n#time= ";
  out += cloud_io::time_token_for_writing(cloud.time);
  out += "\n#pointcount= ";
  cloud_io::append_uint(out, cloud.points.size());
  out += '\n';
  for (const CloudPoint& p : cloud.points) {
    out += "# ";
    cloud_io::append_float(out, p.x_m);
    out += ' ';
    cloud_io::append_float(out, p.y_m);
    out += ' ';
    cloud_io::append_float(out, p.z_m);
    out += ' ';
    cloud_io::append_uint(out, p.r);
    out += ' ';
    cloud_io::append_uint(out, p.g);
    out += ' ';
    cloud_io::append_uint(out, p.b);
    out += ' ';
    cloud_io::append_uint(out, p.row);
    out += ' ';
    cloud_io::append_uint(out, p.col);
    out += ' ';
    cloud_io::append_float(out, p.disparity_px);
    out += '\n';
  }
  // The size line always matches the image bytes that follow, so the file
  // reads back even when the cloud had no usable image.
  cloud_io::append_uint(out, std::uint64_t(image.width));
  out += ' ';
  cloud_io::append_uint(out, std::uint64_t(image.height));
  out += "\n255\n";
  out.append(reinterpret_cast<const char*>(image.rgb.data()), image.rgb.size());
  return out;
}

}  // namespace nadir
