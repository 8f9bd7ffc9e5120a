// Where mission archives live by default: $XDG_DATA_HOME/nadir/missions.db,
// else ~/.local/share/nadir/missions.db.
#pragma once

#include <string>

#include "engine/common/expected.h"

namespace nadir::cli {

std::string default_archive_path();
// Creates the directory that will hold `file_path` if it is missing.
Status ensure_parent_directory(const std::string& file_path);

}  // namespace nadir::cli
