// PLY point clouds (ASCII and binary little-endian) for exchange with other
// tools; pixel indices i/j keep the cloud organised.
#pragma once

#include <string>
#include <string_view>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"

namespace nadir {

enum class PlyEncoding { Ascii, BinaryLittleEndian };

// Strict reader. Needs vertex x, y, z; reads red/green/blue, i (row), j
// (column) and disparity when present, ignores other properties and skips
// other elements. Size from "comment nadir image_size W H", else from the
// largest i/j. Without i/j only a dense row-major cloud (N == W*H with the
// size comment) is accepted. cloud.image is rebuilt from the point colours.
// Errors read "<source_name>: line L: ..." (header, ASCII body) or
// "<source_name>: byte offset B: ..." (binary body).
Expected<PointCloud> parse_ply_cloud(std::string_view bytes, std::string_view source_name);

// Writes float x y z, uchar red green blue, ushort i j, float disparity,
// plus "comment nadir image_size W H" and "comment nadir time T". Floats
// round-trip bit for bit in both encodings. The image itself is not stored.
std::string format_ply_cloud(const PointCloud& cloud, PlyEncoding encoding);

}  // namespace nadir
