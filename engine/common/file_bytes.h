// Reading and writing whole files as bytes, with errors that name the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/common/expected.h"
#include "engine/common/scratch_memory.h"

namespace nadir {

// A whole file's bytes, read once into memory that is never zero-filled
// (huge pages for a large file). Measured on a 6 MB binary PLY in a fresh
// process: read + parse 3.4 ms, against 4.6 ms parsing a MAP_POPULATE
// mapping of the page cache (its 4 KiB pages cost the parse TLB misses) and
// 13 ms with a zero-filled std::string. Move-only; view() lives as long as
// the FileBytes.
class FileBytes {
 public:
  std::string_view view() const { return {buffer_.data(), size_}; }

 private:
  friend Expected<FileBytes> load_file_bytes(const std::string& path, std::uint64_t max_bytes);
  ScratchArray<char> buffer_;
  std::size_t size_ = 0;
};

// Refuses files larger than max_bytes (a guard against absurd inputs).
Expected<FileBytes> load_file_bytes(const std::string& path, std::uint64_t max_bytes = 1ull << 31);

// A copy in a string, for small files (parameters, calibrations, scenes).
Expected<std::string> read_file_bytes(const std::string& path,
                                      std::uint64_t max_bytes = 1ull << 31);

// Writes to path + ".tmp" and renames, so a failed write never leaves a
// half-written file under the final name.
Status write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace nadir
