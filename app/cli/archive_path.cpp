// Default archive location and its directory.
#include "app/cli/archive_path.h"

#include <cstdlib>
#include <filesystem>

#include "engine/common/input_file.h"

namespace nadir::cli {

std::string default_archive_path() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  const char* home = std::getenv("HOME");
  std::filesystem::path base = xdg && *xdg     ? std::filesystem::path(xdg)
                               : home && *home ? std::filesystem::path(home) / ".local/share"
                                               : std::filesystem::path(".");
  return (base / "nadir" / "missions.db").string();
}

Status ensure_parent_directory(const std::string& file_path) {
  const std::filesystem::path parent = std::filesystem::path(file_path).parent_path();
  if (parent.empty()) return Ok{};
  std::error_code ec;
  std::filesystem::create_directories(parent, ec);
  if (ec) return Error{parent.string() + ": cannot create directory: " + ec.message()};
  return Ok{};
}

Status check_archive_to_read(const std::string& path) { return require_regular_file(path); }

Status check_archive_to_write(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return Ok{};
  return require_regular_file(path);
}

}  // namespace nadir::cli
