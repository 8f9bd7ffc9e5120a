// Format detection and whole-file load/save for point clouds.
#include "engine/cloud/cloud_file.h"

#include <cctype>
#include <filesystem>

#include "engine/cloud/format_support.h"
#include "engine/cloud/ply_format.h"
#include "engine/cloud/thesis_format.h"
#include "engine/common/file_bytes.h"

namespace nadir {

std::string_view cloud_format_name(CloudFormat format) {
  switch (format) {
    case CloudFormat::Thesis:
      return "thesis-ppm";
    case CloudFormat::Ply:
      return "ply";
  }
  return "unknown";
}

std::optional<CloudFormat> detect_cloud_format(std::string_view bytes) {
  const auto followed_by_line_end = [&](std::size_t n) {
    return bytes.size() > n &&
           (bytes[n] == '\n' || (bytes[n] == '\r' && bytes.size() > n + 1 && bytes[n + 1] == '\n'));
  };
  if (bytes.starts_with("P6") && followed_by_line_end(2)) return CloudFormat::Thesis;
  if (bytes.starts_with("ply") && followed_by_line_end(3)) return CloudFormat::Ply;
  return std::nullopt;
}

Expected<LoadedCloud> load_cloud(const std::string& path) {
  // One read into memory never zero-filled: a zero-filled copy of a 17 MB
  // file cost more than parsing it.
  Expected<FileBytes> file = load_file_bytes(path);
  if (!file) return file.error();
  const std::string_view bytes = file->view();
  const std::optional<CloudFormat> format = detect_cloud_format(bytes);
  if (!format) {
    if (bytes.empty()) return Error{path + ": empty file, expected a point cloud"};
    return Error{path +
                 ": not a point cloud file: expected a thesis PPM ('P6') or a PLY ('ply') "
                 "first line, found " +
                 cloud_io::quote(bytes.substr(0, bytes.find('\n')))};
  }
  Expected<PointCloud> cloud = *format == CloudFormat::Thesis ? parse_thesis_cloud(bytes, path)
                                                              : parse_ply_cloud(bytes, path);
  if (!cloud) return cloud.error();
  return LoadedCloud{std::move(cloud).value(), *format};
}

Status save_cloud(const std::string& path, const PointCloud& cloud, bool ply_ascii) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (extension != ".ppm" && extension != ".ply")
    return Error{path + ": unknown cloud file extension " + cloud_io::quote(extension) +
                 ", expected .ppm (thesis format) or .ply"};
  if (Status ok = cloud_io::check_cloud_for_writing(cloud, path); !ok) return ok;
  const std::string bytes =
      extension == ".ppm" ? format_thesis_cloud(cloud)
                          : format_ply_cloud(cloud, ply_ascii ? PlyEncoding::Ascii
                                                              : PlyEncoding::BinaryLittleEndian);
  return write_file_atomically(path, bytes);
}

}  // namespace nadir
