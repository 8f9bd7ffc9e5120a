// Internal to the PLY reader: the header grammar (scalar types, list
// properties, any elements) and what the vertex element's properties mean
// to a point cloud. Not part of the public API.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/cloud/format_support.h"
#include "engine/common/expected.h"

namespace nadir::ply_detail {

enum class PlyType : std::uint8_t { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

struct TypeInfo {
  PlyType type;
  std::string_view name;
  std::string_view alias;
  std::size_t size;
  double min, max;  // for the integer types
};

const TypeInfo& info(PlyType t);
inline bool is_integer(PlyType t) { return t < PlyType::Float32; }

// Which point field a vertex property fills.
enum class Field : std::uint8_t { None, X, Y, Z, Red, Green, Blue, Row, Col, Disparity };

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
  std::size_t min_bytes(bool binary) const;
  bool fixed_size() const;
};

struct PlyHeader {
  bool binary = false;
  std::vector<Element> elements;
  std::size_t vertex = 0;  // index of the vertex element
  bool has_size = false;   // "comment nadir image_size W H"
  int width = 0, height = 0;
  std::string time;  // "comment nadir time T"
  bool has_indices = false;
  bool has_colour = false;
  std::size_t body_offset = 0;      // first byte after end_header
  std::size_t first_body_line = 0;  // line number of the first body line
};

// Reads the header from `lines` (positioned at the start of the file) and
// checks it; `lines` is left at the first body line. Errors read
// "<source_name>: line L: ...".
std::optional<Error> read_ply_header(cloud_io::LineReader& lines, std::string_view source_name,
                                     PlyHeader& header);

}  // namespace nadir::ply_detail
