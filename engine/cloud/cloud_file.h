// Loading and saving point cloud files in any supported format: the format
// is detected from the content on load and chosen by extension on save.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "engine/cloud/point_cloud.h"
#include "engine/common/expected.h"

namespace nadir {

enum class CloudFormat { Thesis, Ply };

std::string_view cloud_format_name(CloudFormat format);  // "thesis-ppm", "ply"

// By the first bytes ("P6" / "ply"), never by the file name.
std::optional<CloudFormat> detect_cloud_format(std::string_view bytes);

struct LoadedCloud {
  PointCloud cloud;
  CloudFormat format;
};

// Reads the file, detects its format and parses it; errors name the path.
Expected<LoadedCloud> load_cloud(const std::string& path);

// .ppm -> thesis format; .ply -> binary little-endian PLY (ASCII if
// ply_ascii). Checks the cloud first (sizes, time token, one point a pixel,
// points inside the image) so that whatever is written reads back; writes
// atomically.
Status save_cloud(const std::string& path, const PointCloud& cloud, bool ply_ascii = false);

}  // namespace nadir
