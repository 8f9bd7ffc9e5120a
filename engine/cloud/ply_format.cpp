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

namespace nadir {
namespace {

using cloud_io::quote;

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct TypeInfo {
  PlyType type;
  std::string_view name;
  std::string_view alias;
  std::size_t size;
  double min, max;  // for the integer types
};

constexpr TypeInfo kTypes[] = {
    {PlyType::Int8, "char", "int8", 1, -128, 127},
    {PlyType::UInt8, "uchar", "uint8", 1, 0, 255},
    {PlyType::Int16, "short", "int16", 2, -32768, 32767},
    {PlyType::UInt16, "ushort", "uint16", 2, 0, 65535},
    {PlyType::Int32, "int", "int32", 4, -2147483648.0, 2147483647.0},
    {PlyType::UInt32, "uint", "uint32", 4, 0, 4294967295.0},
    {PlyType::Float32, "float", "float32", 4, 0, 0},
    {PlyType::Float64, "double", "float64", 8, 0, 0},
};

const TypeInfo& info(PlyType t) { return kTypes[std::size_t(t)]; }
bool is_integer(PlyType t) { return t < PlyType::Float32; }

std::optional<PlyType> type_from_name(std::string_view name) {
  for (const TypeInfo& t : kTypes)
    if (name == t.name || name == t.alias) return t.type;
  return std::nullopt;
}

// Which point field a vertex property fills.
enum class Field : std::uint8_t { None, X, Y, Z, Red, Green, Blue, Row, Col, Disparity };

Field field_from_name(std::string_view name) {
  if (name == "x") return Field::X;
  if (name == "y") return Field::Y;
  if (name == "z") return Field::Z;
  if (name == "red") return Field::Red;
  if (name == "green") return Field::Green;
  if (name == "blue") return Field::Blue;
  if (name == "i") return Field::Row;
  if (name == "j") return Field::Col;
  if (name == "disparity") return Field::Disparity;
  return Field::None;
}

struct Property {
  std::string name;
  PlyType type = PlyType::Float32;
  bool is_list = false;
  PlyType count_type = PlyType::UInt8;
  Field field = Field::None;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;  // header line that declared it
  std::vector<Property> properties;

  // The fewest bytes one instance can take, to bound counts by file size.
  std::size_t min_bytes(bool binary) const {
    if (!binary) return 2 * properties.size();  // a digit and a separator each
    std::size_t n = 0;
    for (const Property& p : properties) n += info(p.is_list ? p.count_type : p.type).size;
    return n;
  }
  bool fixed_size() const {
    for (const Property& p : properties)
      if (p.is_list) return false;
    return true;
  }
};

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
  std::optional<Error> parse_header();
  std::optional<Error> check_counts();
  std::optional<Error> read_ascii_body();
  std::optional<Error> read_binary_body();
  std::string instance_label(const Element& e, std::uint64_t k) const {
    return std::string(e.name == "vertex" ? "vertex " : "element '" + e.name + "' instance ") +
           std::to_string(k + 1) + " of " + std::to_string(e.count);
  }
  void place_without_indices(CloudPoint& p, std::uint64_t k) const {
    if (!has_indices_ && width_ > 0) {
      p.row = std::uint16_t(k / std::uint64_t(width_));
      p.col = std::uint16_t(k % std::uint64_t(width_));
    }
  }

  std::string_view bytes_;
  std::string_view name_;
  cloud_io::LineReader lines_;

  bool binary_ = false;
  std::vector<Element> elements_;
  std::size_t vertex_ = 0;  // index of the vertex element
  bool has_size_ = false;
  int width_ = 0, height_ = 0;
  std::string time_;
  bool has_indices_ = false;
  bool has_colour_ = false;
  std::size_t body_offset_ = 0;
  std::size_t vertex_first_line_ = 0;        // ASCII: line of vertex 1
  std::size_t vertex_offset_ = 0;            // binary: byte offset of vertex 1
  std::vector<std::size_t> vertex_offsets_;  // binary with list properties
  std::vector<CloudPoint> points_;
};

std::optional<Error> Parser::parse_header() {
  std::string_view line;
  lines_.next(line);
  {
    std::string_view magic = line;
    if (!magic.empty() && magic.back() == '\r') magic.remove_suffix(1);
    if (magic != "ply") return at_line(1, "expected 'ply', found " + quote(line));
  }
  bool has_format = false;
  std::size_t size_line = 0;
  for (;;) {
    if (!lines_.next(line))
      return at_line(lines_.line_number() + 1, "expected 'end_header', found end of file");
    const std::size_t n = lines_.line_number();
    std::size_t pos = 0;
    const std::string_view keyword = cloud_io::next_token(line, pos);
    std::vector<std::string_view> args;
    for (std::string_view t = cloud_io::next_token(line, pos); !t.empty();
         t = cloud_io::next_token(line, pos))
      args.push_back(t);

    if (keyword == "end_header" && args.empty()) {
      if (!has_format) return at_line(n, "expected a 'format' line before 'end_header'");
      break;
    }
    if (keyword == "format") {
      if (has_format) return at_line(n, "a second 'format' line");
      if (args.size() != 2)
        return at_line(n, "expected 'format <encoding> 1.0', found " + quote(line));
      if (args[0] == "binary_big_endian")
        return at_line(n,
                       "big-endian binary PLY is not supported; convert it to "
                       "binary_little_endian or ascii");
      if (args[0] != "ascii" && args[0] != "binary_little_endian")
        return at_line(
            n, "expected format 'ascii' or 'binary_little_endian', found " + quote(args[0]));
      if (args[1] != "1.0")
        return at_line(n, "expected PLY version '1.0', found " + quote(args[1]));
      binary_ = args[0] == "binary_little_endian";
      has_format = true;
    } else if (keyword == "comment") {
      if (args.size() >= 2 && args[0] == "nadir" && args[1] == "image_size") {
        long long w = 0, h = 0;
        if (args.size() != 4 || !cloud_io::parse_int(args[2], w) ||
            !cloud_io::parse_int(args[3], h))
          return at_line(
              n, "expected 'comment nadir image_size <width> <height>', found " + quote(line));
        if (w < 0 || h < 0 || w > cloud_io::kMaxImageSidePx || h > cloud_io::kMaxImageSidePx ||
            std::uint64_t(w) * std::uint64_t(h) > cloud_io::kMaxImagePixels)
          return at_line(n, "image size " + std::to_string(w) + " x " + std::to_string(h) +
                                " is outside the limits (0-" +
                                std::to_string(cloud_io::kMaxImageSidePx) + " a side, " +
                                std::to_string(cloud_io::kMaxImagePixels) + " pixels)");
        has_size_ = true;
        width_ = int(w);
        height_ = int(h);
        size_line = n;
      } else if (args.size() >= 2 && args[0] == "nadir" && args[1] == "time") {
        if (args.size() != 3)
          return at_line(n, "expected 'comment nadir time <timestamp>', found " + quote(line));
        if (!cloud_io::is_valid_time_token(args[2]))
          return at_line(n, "timestamp " + quote(args[2]) + " contains control characters");
        time_ = std::string(args[2]);
      }
    } else if (keyword == "obj_info") {
      // Free text, like a comment.
    } else if (keyword == "element") {
      std::uint64_t count = 0;
      if (args.size() != 2 || !cloud_io::parse_uint64(args[1], count))
        return at_line(n, "expected 'element <name> <count>', found " + quote(line));
      elements_.push_back(Element{std::string(args[0]), count, n, {}});
    } else if (keyword == "property") {
      if (elements_.empty()) return at_line(n, "'property' before any 'element'");
      Property prop;
      if (!args.empty() && args[0] == "list") {
        const auto count_type = args.size() == 4 ? type_from_name(args[1]) : std::nullopt;
        const auto item_type = args.size() == 4 ? type_from_name(args[2]) : std::nullopt;
        if (!count_type || !item_type || !is_integer(*count_type))
          return at_line(
              n, "expected 'property list <integer type> <type> <name>', found " + quote(line));
        prop.is_list = true;
        prop.count_type = *count_type;
        prop.type = *item_type;
        prop.name = std::string(args[3]);
      } else {
        const auto type = args.size() == 2 ? type_from_name(args[0]) : std::nullopt;
        if (!type)
          return at_line(n,
                         "expected 'property <type> <name>' with type char, uchar, short, "
                         "ushort, int, uint, float or double, found " +
                             quote(line));
        prop.type = *type;
        prop.name = std::string(args[1]);
      }
      for (const Property& other : elements_.back().properties)
        if (other.name == prop.name)
          return at_line(n, "property " + quote(prop.name) + " declared twice");
      elements_.back().properties.push_back(std::move(prop));
    } else {
      return at_line(n,
                     "expected a PLY header line (format, comment, element, property, "
                     "end_header), found " +
                         quote(line));
    }
  }
  body_offset_ = lines_.offset();
  vertex_first_line_ = lines_.line_number() + 1;

  // The vertex element and what its properties mean.
  vertex_ = elements_.size();
  for (std::size_t e = 0; e < elements_.size(); ++e)
    if (elements_[e].name == "vertex") {
      vertex_ = e;
      break;
    }
  if (vertex_ == elements_.size())
    return at_line(lines_.line_number(), "no 'element vertex' in the header");
  Element& vertex = elements_[vertex_];
  bool seen[10] = {};
  for (Property& p : vertex.properties) {
    p.field = field_from_name(p.name);
    if (p.field == Field::None) continue;
    if (p.is_list)
      return at_line(vertex.line, "vertex property " + quote(p.name) + " must not be a list");
    seen[std::size_t(p.field)] = true;
  }
  for (Field f : {Field::X, Field::Y, Field::Z}) {
    if (!seen[std::size_t(f)])
      return at_line(vertex.line, std::string("vertex has no property '") +
                                      (f == Field::X   ? "x"
                                       : f == Field::Y ? "y"
                                                       : "z") +
                                      "'");
  }
  if (seen[std::size_t(Field::Row)] != seen[std::size_t(Field::Col)])
    return at_line(vertex.line,
                   "vertex has only one of the pixel indices i (row) and j (column); need both");
  has_indices_ = seen[std::size_t(Field::Row)];
  has_colour_ = seen[std::size_t(Field::Red)] || seen[std::size_t(Field::Green)] ||
                seen[std::size_t(Field::Blue)];
  if (vertex.count > cloud_io::kMaxImagePixels)
    return at_line(vertex.line, "vertex count " + std::to_string(vertex.count) +
                                    " exceeds the limit of " +
                                    std::to_string(cloud_io::kMaxImagePixels));
  const std::uint64_t pixels = std::uint64_t(width_) * std::uint64_t(height_);
  if (!has_indices_ && (!has_size_ || vertex.count != pixels))
    return at_line(vertex.line,
                   "no pixel indices i/j; Nadir needs an organised cloud (vertex properties i "
                   "and j, or 'comment nadir image_size W H' with exactly W*H vertices in "
                   "row-major order)");
  if (has_size_ && vertex.count > pixels)
    return at_line(vertex.line, std::to_string(vertex.count) + " vertices but the image (line " +
                                    std::to_string(size_line) + ") has only " +
                                    std::to_string(pixels) + " pixels");
  return std::nullopt;
}

std::optional<Error> Parser::check_counts() {
  // An ASCII file needs no newline after its last line, hence the +1.
  std::uint64_t budget = bytes_.size() - body_offset_ + (binary_ ? 0 : 1);
  for (const Element& e : elements_) {
    const std::size_t min_bytes = e.min_bytes(binary_);
    if (min_bytes == 0) {
      if (e.count > 0)
        return at_line(e.line, "element " + quote(e.name) + " has instances but no properties");
      continue;
    }
    if (e.count > budget / min_bytes)
      return at_line(e.line, "element " + quote(e.name) + " declares " + std::to_string(e.count) +
                                 " instances, more than the " +
                                 std::to_string(bytes_.size() - body_offset_) +
                                 " bytes after the header can hold");
    budget -= e.count * min_bytes;
  }
  return std::nullopt;
}

std::optional<Error> Parser::read_ascii_body() {
  std::string_view line;
  std::string problem;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    if (e == vertex_) vertex_first_line_ = lines_.line_number() + 1;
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
          if (problem.empty() && e == vertex_ && !store_field(prop.field, v, p))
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
      if (e == vertex_) {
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
  std::size_t pos = body_offset_;
  std::string problem;
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const Element& el = elements_[e];
    const bool is_vertex = e == vertex_;
    // Variable-size vertices: remember where each starts, for messages.
    const bool record_offsets = is_vertex && !el.fixed_size();
    if (is_vertex) {
      vertex_offset_ = pos;
      if (record_offsets) vertex_offsets_.reserve(std::size_t(el.count));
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
  if (auto error = parse_header()) return *error;
  if (auto error = check_counts()) return *error;
  points_.reserve(std::size_t(elements_[vertex_].count));
  if (auto error = binary_ ? read_binary_body() : read_ascii_body()) return *error;

  PointCloud cloud;
  cloud.time = std::move(time_);
  if (has_size_) {
    cloud.width = width_;
    cloud.height = height_;
  } else {
    int max_row = -1, max_col = -1;
    for (const CloudPoint& p : points_) {
      max_row = std::max(max_row, int(p.row));
      max_col = std::max(max_col, int(p.col));
    }
    cloud.width = max_col + 1;
    cloud.height = max_row + 1;
    if (std::uint64_t(cloud.width) * std::uint64_t(cloud.height) > cloud_io::kMaxImagePixels)
      return at_line(elements_[vertex_].line,
                     "image size " + std::to_string(cloud.width) + " x " +
                         std::to_string(cloud.height) + " (from the largest i and j) exceeds " +
                         std::to_string(cloud_io::kMaxImagePixels) + " pixels");
  }
  cloud.points = std::move(points_);
  if (const auto problem = cloud_io::find_pixel_problem(cloud)) {
    const std::string what = cloud_io::describe_pixel_problem(cloud, *problem, "vertex");
    if (!binary_) return at_line(vertex_first_line_ + problem->index, what);
    const Element& v = elements_[vertex_];
    const std::size_t offset = v.fixed_size() ? vertex_offset_ + problem->index * v.min_bytes(true)
                                              : vertex_offsets_[problem->index];
    return at_offset(offset, what);
  }
  if (has_colour_) cloud.image = cloud_io::image_from_point_colours(cloud);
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
