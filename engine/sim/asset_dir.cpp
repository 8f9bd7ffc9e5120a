// nadir_asset_dir(): run-time lookup of the assets directory (see header).
#include "engine/sim/asset_dir.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

namespace nadir {

std::string nadir_asset_dir() {
  namespace fs = std::filesystem;
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("NADIR_ASSET_DIR"); env && *env) candidates.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    candidates.push_back(dir / ".." / ".." / "assets");
    candidates.push_back(dir / ".." / "assets");
    candidates.push_back(dir / ".." / "share" / "nadir" / "assets");
  }
  // This file lives in <source>/engine/sim/.
  candidates.push_back(fs::path(__FILE__).parent_path() / ".." / ".." / "assets");
  for (const fs::path& c : candidates) {
    if (fs::is_directory(c / "scenes", ec) || fs::is_directory(c / "calibration", ec))
      return fs::weakly_canonical(c, ec).string();
  }
  return {};
}

}  // namespace nadir
