// The thesis' point cloud file: a binary PPM (P6) whose comment lines carry
// the points ("# x y z r g b i j d"), followed by the reference image.
#pragma once

#include <string>
#include <string_view>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"

namespace nadir {

// Strict reader. Errors read "<source_name>: line L: ..." (header and point
// lines) or "<source_name>: byte offset B: ..." (image bytes). The stored
// image becomes cloud.image; cloud.time is the #time= token verbatim.
Expected<PointCloud> parse_thesis_cloud(std::string_view bytes, std::string_view source_name);

// Writes what the thesis' Cloud::Open reads: floats in their shortest exact
// form (they read back bit for bit), colours and pixel indices as integers.
// The image is cloud.image if its size matches the cloud, else the point
// colours (black where no point). An empty time is written as "0". The cloud
// should satisfy PointCloud's invariants (save_cloud checks them).
// The thesis stored integer disparities; fractional ones are written exactly
// too, which Nadir reads back but the thesis' own reader would not.
std::string format_thesis_cloud(const PointCloud& cloud);

}  // namespace nadir
