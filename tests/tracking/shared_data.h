// Where the tests find the shared real data (/work/shared/data): the
// NADIR_SHARED_DIR environment variable, then beside the source tree.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace nadir::testing {

// The folder holding "apriltag-swarmathon/", or "" when none is found.
inline std::string shared_data_dir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("NADIR_SHARED_DIR")) {
    candidates.emplace_back(fs::path(env) / "data");
    candidates.emplace_back(env);
  }
  candidates.emplace_back(fs::path(NADIR_SOURCE_DIR) / ".." / "shared" / "data");
  candidates.emplace_back("/work/shared/data");
  for (const fs::path& p : candidates) {
    std::error_code ec;
    if (fs::is_directory(p / "apriltag-swarmathon", ec)) return p.lexically_normal().string();
  }
  return "";
}

}  // namespace nadir::testing
