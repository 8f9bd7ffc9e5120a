// The PLY header, read in phases: the magic line, one keyword line at a time
// (format, comment, element, property), then what the vertex element's
// properties mean and whether the cloud's sizes hold together.
#include "engine/cloud/ply_header.h"

#include <utility>

namespace nadir::ply_detail {
namespace {

using cloud_io::quote;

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

std::optional<PlyType> type_from_name(std::string_view name) {
  for (const TypeInfo& t : kTypes)
    if (name == t.name || name == t.alias) return t.type;
  return std::nullopt;
}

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

// The header lines between the magic and end_header, one at a time.
class HeaderReader {
 public:
  HeaderReader(std::string_view name, PlyHeader& h) : name_(name), h_(h) {}

  Error at_line(std::size_t line, const std::string& what) const {
    return Error{std::string(name_) + ": line " + std::to_string(line) + ": " + what};
  }
  // One keyword line; `done` when it was end_header.
  std::optional<Error> line(std::size_t n, std::string_view text, bool& done);
  bool has_format() const { return has_format_; }
  std::size_t size_line() const { return size_line_; }

 private:
  std::optional<Error> format(std::size_t n, std::string_view text,
                              const std::vector<std::string_view>& args);
  std::optional<Error> comment(std::size_t n, std::string_view text,
                               const std::vector<std::string_view>& args);
  std::optional<Error> property(std::size_t n, std::string_view text,
                                const std::vector<std::string_view>& args);

  std::string_view name_;
  PlyHeader& h_;
  bool has_format_ = false;
  std::size_t size_line_ = 0;  // the image_size comment's line
};

std::optional<Error> HeaderReader::line(std::size_t n, std::string_view text, bool& done) {
  std::size_t pos = 0;
  const std::string_view keyword = cloud_io::next_token(text, pos);
  std::vector<std::string_view> args;
  for (std::string_view t = cloud_io::next_token(text, pos); !t.empty();
       t = cloud_io::next_token(text, pos))
    args.push_back(t);
  if (keyword == "end_header" && args.empty()) {
    if (!has_format_) return at_line(n, "expected a 'format' line before 'end_header'");
    done = true;
    return std::nullopt;
  }
  if (keyword == "format") return format(n, text, args);
  if (keyword == "comment") return comment(n, text, args);
  if (keyword == "obj_info") return std::nullopt;  // free text, like a comment
  if (keyword == "element") {
    std::uint64_t count = 0;
    if (args.size() != 2 || !cloud_io::parse_uint64(args[1], count))
      return at_line(n, "expected 'element <name> <count>', found " + quote(text));
    h_.elements.push_back(Element{std::string(args[0]), count, n, {}});
    return std::nullopt;
  }
  if (keyword == "property") return property(n, text, args);
  return at_line(n,
                 "expected a PLY header line (format, comment, element, property, "
                 "end_header), found " +
                     quote(text));
}

std::optional<Error> HeaderReader::format(std::size_t n, std::string_view text,
                                          const std::vector<std::string_view>& args) {
  if (has_format_) return at_line(n, "a second 'format' line");
  if (args.size() != 2) return at_line(n, "expected 'format <encoding> 1.0', found " + quote(text));
  if (args[0] == "binary_big_endian")
    return at_line(n,
                   "big-endian binary PLY is not supported; convert it to "
                   "binary_little_endian or ascii");
  if (args[0] != "ascii" && args[0] != "binary_little_endian")
    return at_line(n, "expected format 'ascii' or 'binary_little_endian', found " + quote(args[0]));
  if (args[1] != "1.0") return at_line(n, "expected PLY version '1.0', found " + quote(args[1]));
  h_.binary = args[0] == "binary_little_endian";
  has_format_ = true;
  return std::nullopt;
}

std::optional<Error> HeaderReader::comment(std::size_t n, std::string_view text,
                                           const std::vector<std::string_view>& args) {
  if (args.size() >= 2 && args[0] == "nadir" && args[1] == "image_size") {
    long long w = 0, h = 0;
    if (args.size() != 4 || !cloud_io::parse_int(args[2], w) || !cloud_io::parse_int(args[3], h))
      return at_line(n,
                     "expected 'comment nadir image_size <width> <height>', found " + quote(text));
    if (w < 0 || h < 0 || w > cloud_io::kMaxImageSidePx || h > cloud_io::kMaxImageSidePx ||
        std::uint64_t(w) * std::uint64_t(h) > cloud_io::kMaxImagePixels)
      return at_line(n, "image size " + std::to_string(w) + " x " + std::to_string(h) +
                            " is outside the limits (0-" +
                            std::to_string(cloud_io::kMaxImageSidePx) + " a side, " +
                            std::to_string(cloud_io::kMaxImagePixels) + " pixels)");
    h_.has_size = true;
    h_.width = int(w);
    h_.height = int(h);
    size_line_ = n;
  } else if (args.size() >= 2 && args[0] == "nadir" && args[1] == "time") {
    if (args.size() != 3)
      return at_line(n, "expected 'comment nadir time <timestamp>', found " + quote(text));
    if (!cloud_io::is_valid_time_token(args[2]))
      return at_line(n, "timestamp " + quote(args[2]) + " contains control characters");
    h_.time = std::string(args[2]);
  }
  return std::nullopt;
}

std::optional<Error> HeaderReader::property(std::size_t n, std::string_view text,
                                            const std::vector<std::string_view>& args) {
  if (h_.elements.empty()) return at_line(n, "'property' before any 'element'");
  Property prop;
  if (!args.empty() && args[0] == "list") {
    const auto count_type = args.size() == 4 ? type_from_name(args[1]) : std::nullopt;
    const auto item_type = args.size() == 4 ? type_from_name(args[2]) : std::nullopt;
    if (!count_type || !item_type || !is_integer(*count_type))
      return at_line(n,
                     "expected 'property list <integer type> <type> <name>', found " + quote(text));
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
                         quote(text));
    prop.type = *type;
    prop.name = std::string(args[1]);
  }
  for (const Property& other : h_.elements.back().properties)
    if (other.name == prop.name)
      return at_line(n, "property " + quote(prop.name) + " declared twice");
  h_.elements.back().properties.push_back(std::move(prop));
  return std::nullopt;
}

// Which point fields the vertex properties fill; x, y, z are required and
// the pixel indices come as a pair.
std::optional<Error> resolve_vertex_fields(const HeaderReader& r, std::size_t last_line,
                                           PlyHeader& h) {
  h.vertex = h.elements.size();
  for (std::size_t e = 0; e < h.elements.size(); ++e)
    if (h.elements[e].name == "vertex") {
      h.vertex = e;
      break;
    }
  if (h.vertex == h.elements.size())
    return r.at_line(last_line, "no 'element vertex' in the header");
  Element& vertex = h.elements[h.vertex];
  bool seen[10] = {};
  for (Property& p : vertex.properties) {
    p.field = field_from_name(p.name);
    if (p.field == Field::None) continue;
    if (p.is_list)
      return r.at_line(vertex.line, "vertex property " + quote(p.name) + " must not be a list");
    seen[std::size_t(p.field)] = true;
  }
  for (Field f : {Field::X, Field::Y, Field::Z}) {
    if (!seen[std::size_t(f)])
      return r.at_line(vertex.line, std::string("vertex has no property '") +
                                        (f == Field::X   ? "x"
                                         : f == Field::Y ? "y"
                                                         : "z") +
                                        "'");
  }
  if (seen[std::size_t(Field::Row)] != seen[std::size_t(Field::Col)])
    return r.at_line(vertex.line,
                     "vertex has only one of the pixel indices i (row) and j (column); need both");
  h.has_indices = seen[std::size_t(Field::Row)];
  h.has_colour = seen[std::size_t(Field::Red)] || seen[std::size_t(Field::Green)] ||
                 seen[std::size_t(Field::Blue)];
  return std::nullopt;
}

// The vertex count against the limits and the image size.
std::optional<Error> check_vertex_count(const HeaderReader& r, const PlyHeader& h) {
  const Element& vertex = h.elements[h.vertex];
  if (vertex.count > cloud_io::kMaxImagePixels)
    return r.at_line(vertex.line, "vertex count " + std::to_string(vertex.count) +
                                      " exceeds the limit of " +
                                      std::to_string(cloud_io::kMaxImagePixels));
  const std::uint64_t pixels = std::uint64_t(h.width) * std::uint64_t(h.height);
  if (!h.has_indices && (!h.has_size || vertex.count != pixels))
    return r.at_line(vertex.line,
                     "no pixel indices i/j; Nadir needs an organised cloud (vertex properties i "
                     "and j, or 'comment nadir image_size W H' with exactly W*H vertices in "
                     "row-major order)");
  if (h.has_size && vertex.count > pixels)
    return r.at_line(vertex.line, std::to_string(vertex.count) + " vertices but the image (line " +
                                      std::to_string(r.size_line()) + ") has only " +
                                      std::to_string(pixels) + " pixels");
  return std::nullopt;
}

}  // namespace

const TypeInfo& info(PlyType t) { return kTypes[std::size_t(t)]; }

std::size_t Element::min_bytes(bool binary) const {
  if (!binary) return 2 * properties.size();  // a digit and a separator each
  std::size_t n = 0;
  for (const Property& p : properties) n += info(p.is_list ? p.count_type : p.type).size;
  return n;
}

bool Element::fixed_size() const {
  for (const Property& p : properties)
    if (p.is_list) return false;
  return true;
}

std::optional<Error> read_ply_header(cloud_io::LineReader& lines, std::string_view source_name,
                                     PlyHeader& header) {
  HeaderReader reader(source_name, header);
  std::string_view line;
  lines.next(line);
  std::string_view magic = line;
  if (!magic.empty() && magic.back() == '\r') magic.remove_suffix(1);
  if (magic != "ply") return reader.at_line(1, "expected 'ply', found " + quote(line));
  for (bool done = false; !done;) {
    if (!lines.next(line))
      return reader.at_line(lines.line_number() + 1, "expected 'end_header', found end of file");
    if (auto error = reader.line(lines.line_number(), line, done)) return error;
  }
  header.body_offset = lines.offset();
  header.first_body_line = lines.line_number() + 1;
  if (auto error = resolve_vertex_fields(reader, lines.line_number(), header)) return error;
  return check_vertex_count(reader, header);
}

}  // namespace nadir::ply_detail
