// Locating Nadir's data directory (assets/: scenes, calibration files) at run
// time, from the build tree, an install, or an explicit override.
#pragma once

#include <string>

namespace nadir {

// The first existing directory of: $NADIR_ASSET_DIR; <exe dir>/../../assets
// (build/bin/ -> source tree); <exe dir>/../assets; <exe dir>/../share/nadir/assets;
// the source tree this file was compiled from. Empty when none exists.
std::string nadir_asset_dir();

}  // namespace nadir
