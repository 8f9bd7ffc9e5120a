// Reading and writing whole files as bytes, with errors that name the file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "engine/common/expected.h"

namespace nadir {

// A whole file's bytes without a zero-filled copy: mapped read-only (the
// page cache's own pages) where the file can be mapped, read once otherwise.
// Move-only; view() lives as long as the FileBytes. A mapped file that
// another process truncates while it is being read ends the process with
// SIGBUS, as for any mapped file; captures are written atomically
// (write_file_atomically), so Nadir's own files never shrink in place.
class FileBytes {
 public:
  FileBytes() = default;
  FileBytes(FileBytes&& other) noexcept;
  FileBytes& operator=(FileBytes&& other) noexcept;
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;
  ~FileBytes();

  std::string_view view() const { return {data_, size_}; }
  bool mapped() const { return mapped_; }

 private:
  friend Expected<FileBytes> map_file_bytes(const std::string& path, std::uint64_t max_bytes);
  void release();
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
  std::string owned_;  // when the file could not be mapped
};

// Refuses files larger than max_bytes (a guard against absurd inputs).
Expected<FileBytes> map_file_bytes(const std::string& path, std::uint64_t max_bytes = 1ull << 31);

// A copy in a string, for small files (parameters, calibrations, scenes).
Expected<std::string> read_file_bytes(const std::string& path,
                                      std::uint64_t max_bytes = 1ull << 31);

// Writes to path + ".tmp" and renames, so a failed write never leaves a
// half-written file under the final name.
Status write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace nadir
