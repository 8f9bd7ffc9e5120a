// Reader and writer for PLY clouds. The reader understands the whole PLY
// header grammar (all scalar types, list properties, any elements) so that it
// can skip what it does not need, and checks every count against the file
// length before it allocates.
#include "engine/cloud/ply_format.h"

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "engine/cloud/format_support.h"
#include "engine/cloud/ply_header.h"

namespace nadir {
namespace {

using cloud_io::quote;

using ply_detail::Element;
using ply_detail::Field;
using ply_detail::info;
using ply_detail::is_integer;
using ply_detail::PlyHeader;
using ply_detail::PlyType;
using ply_detail::Property;

template <typename T>
T load_le(const char* p) {
  std::array<unsigned char, sizeof(T)> b;
  std::memcpy(b.data(), p, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b.begin(), b.end());
  return std::bit_cast<T>(b);
}

template <typename T>
void store_le(char* p, T value) {
  auto b = std::bit_cast<std::array<unsigned char, sizeof(T)>>(value);
  if constexpr (std::endian::native == std::endian::big) std::reverse(b.begin(), b.end());
  std::memcpy(p, b.data(), sizeof(T));
}

double load_value(const char* p, PlyType t) {
  switch (t) {
    case PlyType::Int8:
      return load_le<std::int8_t>(p);
    case PlyType::UInt8:
      return load_le<std::uint8_t>(p);
    case PlyType::Int16:
      return load_le<std::int16_t>(p);
    case PlyType::UInt16:
      return load_le<std::uint16_t>(p);
    case PlyType::Int32:
      return load_le<std::int32_t>(p);
    case PlyType::UInt32:
      return load_le<std::uint32_t>(p);
    case PlyType::Float32:
      return load_le<float>(p);
    case PlyType::Float64:
      return load_le<double>(p);
  }
  return 0;
}

std::string number_text(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

// Parses an ASCII token as a value of type t; empty on success, else why not.
std::string parse_ascii_value(std::string_view token, PlyType t, double& v) {
  const char* end = token.data() + token.size();
  if (is_integer(t)) {
    long long x = 0;
    const auto r = std::from_chars(token.data(), end, x);
    if (r.ptr != end || r.ec == std::errc::invalid_argument)
      return "expected an integer (" + std::string(info(t).name) + "), found " + quote(token);
    if (r.ec != std::errc() || double(x) < info(t).min || double(x) > info(t).max)
      return "value " + quote(token) + " does not fit type " + std::string(info(t).name);
    v = double(x);
    return {};
  }
  std::from_chars_result r;
  if (t == PlyType::Float32) {
    // Parsed as float directly: going through double could round twice.
    float f = 0;
    r = cloud_io::parse_float(token.data(), end, f);
    v = f;
  } else {
    r = std::from_chars(token.data(), end, v);
  }
  if (r.ptr != end || r.ec == std::errc::invalid_argument)
    return "expected a number (" + std::string(info(t).name) + "), found " + quote(token);
  if (r.ec != std::errc())
    return "value " + quote(token) + " is out of range for type " + std::string(info(t).name);
  return {};
}

// Puts one property value into the point; false if the value cannot be
// one (field_problem() then says why). Hot: no strings on success.
inline bool store_field(Field f, double v, CloudPoint& p) {
  switch (f) {
    case Field::None:
      return true;
    case Field::X:
    case Field::Y:
    case Field::Z:
    case Field::Disparity: {
      // Also false for NaN; infinities exceed the float maximum.
      if (!(std::fabs(v) <= double(std::numeric_limits<float>::max()))) return false;
      const float fv = float(v);
      (f == Field::X ? p.x_m : f == Field::Y ? p.y_m : f == Field::Z ? p.z_m : p.disparity_px) = fv;
      return true;
    }
    case Field::Red:
    case Field::Green:
    case Field::Blue: {
      if (!(v >= 0 && v <= 255) || v != double(int(v))) return false;
      (f == Field::Red ? p.r : f == Field::Green ? p.g : p.b) = std::uint8_t(v);
      return true;
    }
    case Field::Row:
    case Field::Col: {
      if (!(v >= 0 && v < cloud_io::kMaxImageSidePx) || v != double(int(v))) return false;
      (f == Field::Row ? p.row : p.col) = std::uint16_t(v);
      return true;
    }
  }
  return true;
}

// Why store_field() refused v (error path only).
std::string field_problem(Field f, double v) {
  switch (f) {
    case Field::X:
    case Field::Y:
    case Field::Z:
    case Field::Disparity:
      if (!std::isfinite(v)) return "value is not finite (" + number_text(v) + ")";
      return "value " + number_text(v) + " is out of float range";
    case Field::Red:
    case Field::Green:
    case Field::Blue:
      return "colour must be an integer 0-255, found " + number_text(v);
    case Field::Row:
    case Field::Col:
      return std::string("pixel ") + (f == Field::Row ? "row i" : "column j") +
             " must be an integer in 0-" + std::to_string(cloud_io::kMaxImageSidePx - 1) +
             ", found " + number_text(v);
    case Field::None:
      break;
  }
  return "invalid value";
}

// The vertex layout Nadir writes: float x y z, uchar red green blue, ushort
// i j, float disparity.
constexpr std::size_t kNadirVertexBytes = 4 * 3 + 3 + 2 * 2 + 4;

bool is_nadir_layout(const Element& e) {
  static constexpr std::pair<Field, PlyType> kLayout[] = {
      {Field::X, PlyType::Float32},        {Field::Y, PlyType::Float32},
      {Field::Z, PlyType::Float32},        {Field::Red, PlyType::UInt8},
      {Field::Green, PlyType::UInt8},      {Field::Blue, PlyType::UInt8},
      {Field::Row, PlyType::UInt16},       {Field::Col, PlyType::UInt16},
      {Field::Disparity, PlyType::Float32}};
  if (e.properties.size() != std::size(kLayout)) return false;
  for (std::size_t k = 0; k < std::size(kLayout); ++k) {
    const Property& p = e.properties[k];
    if (p.is_list || p.field != kLayout[k].first || p.type != kLayout[k].second) return false;
  }
  return true;
}

// Nadir's own layout in one tight loop: the same values and checks as the
// general loop (floats finite, pixel indices under the limit). False at the
// first vertex it would refuse, leaving the explanation to the general loop.
bool read_nadir_vertices(const char* d, std::size_t count, CloudPoints& out) {
  // resize() costs one memset of memory parse() reserved; push_back() would
  // cost more, its end pointer going through memory at every vertex.
  out.resize(count);
  CloudPoint* p = out.data();
  int ok = 1;
  for (std::size_t k = 0; k < count; ++k, d += kNadirVertexBytes) {
    CloudPoint& v = p[k];
    v.x_m = load_le<float>(d);
    v.y_m = load_le<float>(d + 4);
    v.z_m = load_le<float>(d + 8);
    v.r = std::uint8_t(d[12]);
    v.g = std::uint8_t(d[13]);
    v.b = std::uint8_t(d[14]);
    v.row = load_le<std::uint16_t>(d + 15);
    v.col = load_le<std::uint16_t>(d + 17);
    v.disparity_px = load_le<float>(d + 19);
    constexpr float kMax = std::numeric_limits<float>::max();
    // int, not bool: one test per vertex, no branch per value.
    ok &= int(std::abs(v.x_m) <= kMax) & int(std::abs(v.y_m) <= kMax) &
          int(std::abs(v.z_m) <= kMax) & int(std::abs(v.disparity_px) <= kMax) &
          int(v.row < cloud_io::kMaxImageSidePx) & int(v.col < cloud_io::kMaxImageSidePx);
  }
  return ok != 0;
}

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
  std::optional<Error> check_counts();
  std::optional<Error> read_ascii_body();
  std::optional<Error> read_binary_body();
  std::string instance_label(const Element& e, std::uint64_t k) const {
    return std::string(e.name == "vertex" ? "vertex " : "element '" + e.name + "' instance ") +
           std::to_string(k + 1) + " of " + std::to_string(e.count);
  }
  void place_without_indices(CloudPoint& p, std::uint64_t k) const {
    if (!h_.has_indices && h_.width > 0) {
      p.row = std::uint16_t(k / std::uint64_t(h_.width));
      p.col = std::uint16_t(k % std::uint64_t(h_.width));
    }
  }

  std::string_view bytes_;
  std::string_view name_;
  cloud_io::LineReader lines_;

  PlyHeader h_;
  std::size_t vertex_first_line_ = 0;        // ASCII: line of vertex 1
  std::size_t vertex_offset_ = 0;            // binary: byte offset of vertex 1
  std::vector<std::size_t> vertex_offsets_;  // binary with list properties
  CloudPoints points_;
};

std::optional<Error> Parser::check_counts() {
  // An ASCII file needs no newline after its last line, hence the +1.
  std::uint64_t budget = bytes_.size() - h_.body_offset + (h_.binary ? 0 : 1);
  for (const Element& e : h_.elements) {
    const std::size_t min_bytes = e.min_bytes(h_.binary);
    if (min_bytes == 0) {
      if (e.count > 0)
        return at_line(e.line, "element " + quote(e.name) + " has instances but no properties");
      continue;
    }
    if (e.count > budget / min_bytes)
      return at_line(e.line, "element " + quote(e.name) + " declares " + std::to_string(e.count) +
                                 " instances, more than the " +
                                 std::to_string(bytes_.size() - h_.body_offset) +
                                 " bytes after the header can hold");
    budget -= e.count * min_bytes;
  }
  return std::nullopt;
}

std::optional<Error> Parser::read_ascii_body() {
  std::string_view line;
  std::string problem;
  for (std::size_t e = 0; e < h_.elements.size(); ++e) {
    const Element& el = h_.elements[e];
    if (e == h_.vertex) vertex_first_line_ = lines_.line_number() + 1;
    for (std::uint64_t k = 0; k < el.count; ++k) {
      if (!lines_.next(line))
        return at_line(lines_.line_number() + 1,
                       "expected " + instance_label(el, k) + ", found end of file");
      const std::size_t n = lines_.line_number();
      std::size_t pos = 0;
      std::size_t found = 0, list_items = 0;
      bool short_line = false;
      CloudPoint p;
      for (const Property& prop : el.properties) {
        std::size_t items = 1;
        if (prop.is_list) {
          const std::string_view token = cloud_io::next_token(line, pos);
          short_line = token.empty();
          if (short_line) break;
          ++found;
          double count = 0;
          problem = parse_ascii_value(token, prop.count_type, count);
          if (!problem.empty())
            return at_line(n,
                           instance_label(el, k) + ", list " + quote(prop.name) + ": " + problem);
          if (count < 0)
            return at_line(n, instance_label(el, k) + ", list " + quote(prop.name) +
                                  ": negative length " + number_text(count));
          items = std::size_t(count);
          list_items += items;
        }
        for (std::size_t item = 0; item < items; ++item) {
          const std::string_view token = cloud_io::next_token(line, pos);
          short_line = token.empty();
          if (short_line) break;
          ++found;
          double v = 0;
          problem = parse_ascii_value(token, prop.type, v);
          if (problem.empty() && e == h_.vertex && !store_field(prop.field, v, p))
            problem = field_problem(prop.field, v);
          if (!problem.empty())
            return at_line(
                n, instance_label(el, k) + ", property " + quote(prop.name) + ": " + problem);
        }
        if (short_line) break;
      }
      // Lists not reached count as empty: the best estimate of what was due.
      const std::size_t expected = el.properties.size() + list_items;
      if (short_line || !cloud_io::next_token(line, pos).empty())
        return at_line(n, instance_label(el, k) + ": expected " + std::to_string(expected) +
                              " numbers, found " + std::to_string(cloud_io::count_tokens(line)));
      if (e == h_.vertex) {
        place_without_indices(p, k);
        points_.push_back(p);
      }
    }
  }
  while (lines_.next(line)) {
    if (cloud_io::count_tokens(line) != 0)
      return at_line(lines_.line_number(),
                     "unexpected data after the last element: " + quote(line));
  }
  return std::nullopt;
}

std::optional<Error> Parser::read_binary_body() {
  std::size_t pos = h_.body_offset;
  std::string problem;
  for (std::size_t e = 0; e < h_.elements.size(); ++e) {
    const Element& el = h_.elements[e];
    const bool is_vertex = e == h_.vertex;
    // Variable-size vertices: remember where each starts, for messages.
    const bool record_offsets = is_vertex && !el.fixed_size();
    if (is_vertex) {
      vertex_offset_ = pos;
      if (record_offsets) vertex_offsets_.reserve(std::size_t(el.count));
      if (is_nadir_layout(el) && el.count <= (bytes_.size() - pos) / kNadirVertexBytes) {
        if (read_nadir_vertices(bytes_.data() + pos, std::size_t(el.count), points_)) {
          pos += std::size_t(el.count) * kNadirVertexBytes;
          continue;
        }
        points_.clear();  // a value it does not take: the loop below finds and names it
      }
    } else if (el.fixed_size()) {
      // Skipped whole: its size is known, and check_counts() bounded it.
      const std::uint64_t bytes = el.count * el.min_bytes(true);
      if (bytes > bytes_.size() - pos)
        return at_offset(bytes_.size(), "file ends inside element " + quote(el.name) + ": " +
                                            std::to_string(bytes) + " bytes needed, " +
                                            std::to_string(bytes_.size() - pos) + " left");
      pos += std::size_t(bytes);
      continue;
    }
    for (std::uint64_t k = 0; k < el.count; ++k) {
      if (record_offsets) vertex_offsets_.push_back(pos);
      CloudPoint p;
      for (const Property& prop : el.properties) {
        std::uint64_t items = 1;
        if (prop.is_list) {
          const std::size_t size = info(prop.count_type).size;
          if (size > bytes_.size() - pos)
            return at_offset(pos, "file ends inside " + instance_label(el, k) + " (list " +
                                      quote(prop.name) + ")");
          const double count = load_value(bytes_.data() + pos, prop.count_type);
          if (count < 0)
            return at_offset(pos, instance_label(el, k) + ", list " + quote(prop.name) +
                                      ": negative length " + number_text(count));
          pos += size;
          items = std::uint64_t(count);
          const std::uint64_t bytes = items * info(prop.type).size;
          if (bytes > bytes_.size() - pos)
            return at_offset(pos, "file ends inside " + instance_label(el, k) + " (list " +
                                      quote(prop.name) + " of " + std::to_string(items) +
                                      " items)");
          pos += std::size_t(bytes);  // list items are never point fields
          continue;
        }
        const std::size_t size = info(prop.type).size;
        if (size > bytes_.size() - pos)
          return at_offset(pos, "file ends inside " + instance_label(el, k) + " (property " +
                                    quote(prop.name) + ")");
        if (is_vertex && prop.field != Field::None) {
          const double v = load_value(bytes_.data() + pos, prop.type);
          if (!store_field(prop.field, v, p))
            return at_offset(pos, instance_label(el, k) + ", property " + quote(prop.name) + ": " +
                                      field_problem(prop.field, v));
        }
        pos += size;
      }
      if (is_vertex) {
        place_without_indices(p, k);
        points_.push_back(p);
      }
    }
  }
  if (pos != bytes_.size())
    return at_offset(pos, std::to_string(bytes_.size() - pos) +
                              " bytes of trailing garbage after the last element");
  return std::nullopt;
}

Expected<PointCloud> Parser::parse() {
  if (bytes_.empty())
    return Error{std::string(name_) + ": empty file, expected a PLY cloud ('ply')"};
  if (auto error = ply_detail::read_ply_header(lines_, name_, h_)) return *error;
  vertex_first_line_ = h_.first_body_line;
  if (auto error = check_counts()) return *error;
  points_.reserve(std::size_t(h_.elements[h_.vertex].count));
  if (auto error = h_.binary ? read_binary_body() : read_ascii_body()) return *error;

  PointCloud cloud;
  cloud.time = std::move(h_.time);
  if (h_.has_size) {
    cloud.width = h_.width;
    cloud.height = h_.height;
  } else {
    int max_row = -1, max_col = -1;
    for (const CloudPoint& p : points_) {
      max_row = std::max(max_row, int(p.row));
      max_col = std::max(max_col, int(p.col));
    }
    cloud.width = max_col + 1;
    cloud.height = max_row + 1;
    if (std::uint64_t(cloud.width) * std::uint64_t(cloud.height) > cloud_io::kMaxImagePixels)
      return at_line(h_.elements[h_.vertex].line,
                     "image size " + std::to_string(cloud.width) + " x " +
                         std::to_string(cloud.height) + " (from the largest i and j) exceeds " +
                         std::to_string(cloud_io::kMaxImagePixels) + " pixels");
  }
  cloud.points = std::move(points_);
  // The colour image is drawn in the pass that checks the pixels.
  if (const auto problem =
          cloud_io::find_pixel_problem(cloud, h_.has_colour ? &cloud.image : nullptr)) {
    const std::string what = cloud_io::describe_pixel_problem(cloud, *problem, "vertex");
    if (!h_.binary) return at_line(vertex_first_line_ + problem->index, what);
    const Element& v = h_.elements[h_.vertex];
    const std::size_t offset = v.fixed_size() ? vertex_offset_ + problem->index * v.min_bytes(true)
                                              : vertex_offsets_[problem->index];
    return at_offset(offset, what);
  }
  return cloud;
}

}  // namespace

Expected<PointCloud> parse_ply_cloud(std::string_view bytes, std::string_view source_name) {
  return Parser(bytes, source_name).parse();
}

std::string format_ply_cloud(const PointCloud& cloud, PlyEncoding encoding) {
  const bool binary = encoding == PlyEncoding::BinaryLittleEndian;
  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment nadir image_size ";
  cloud_io::append_uint(out, std::uint64_t(std::max(cloud.width, 0)));
  out += ' ';
  cloud_io::append_uint(out, std::uint64_t(std::max(cloud.height, 0)));
  if (!cloud.time.empty()) {
    out += "\ncomment nadir time ";
    out += cloud_io::time_token_for_writing(cloud.time);
  }
  out += "\nelement vertex ";
  cloud_io::append_uint(out, cloud.points.size());
  out +=
      "\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\n"
      "property ushort i\nproperty ushort j\nproperty float disparity\nend_header\n";
  if (binary) {
    constexpr std::size_t kRecordBytes = 4 * 3 + 3 + 2 * 2 + 4;
    std::size_t at = out.size();
    out.resize(at + cloud.points.size() * kRecordBytes);
    for (const CloudPoint& p : cloud.points) {
      char* d = out.data() + at;
      store_le(d, p.x_m);
      store_le(d + 4, p.y_m);
      store_le(d + 8, p.z_m);
      d[12] = char(p.r);
      d[13] = char(p.g);
      d[14] = char(p.b);
      store_le(d + 15, p.row);
      store_le(d + 17, p.col);
      store_le(d + 19, p.disparity_px);
      at += kRecordBytes;
    }
    return out;
  }
  out.reserve(out.size() + cloud.points.size() * 64);
  for (const CloudPoint& p : cloud.points) {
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
  return out;
}

}  // namespace nadir
