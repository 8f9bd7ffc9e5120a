// Reading and writing whole files as bytes, with errors that name the file.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/common/expected.h"

namespace nadir {

// Refuses files larger than max_bytes (a guard against absurd inputs).
Expected<std::string> read_file_bytes(const std::string& path,
                                      std::uint64_t max_bytes = 1ull << 31);

// Writes to path + ".tmp" and renames, so a failed write never leaves a
// half-written file under the final name.
Status write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace nadir
