// Where mission archives live by default: $XDG_DATA_HOME/nadir/missions.db,
// else ~/.local/share/nadir/missions.db.
#pragma once

#include <string>

#include "engine/common/expected.h"

namespace nadir::cli {

std::string default_archive_path();
// Creates the directory that will hold `file_path` if it is missing.
Status ensure_parent_directory(const std::string& file_path);
// Checked before SQLite opens the path (which would block on a FIFO): an
// archive to read must be a regular file; one to record into may also be new.
Status check_archive_to_read(const std::string& path);
Status check_archive_to_write(const std::string& path);

}  // namespace nadir::cli
