// Which paths the engine may read and write: only regular files are read, so
// a FIFO, a device or a directory given as input is a clear error at once
// instead of a hang; outputs go only onto a regular file or a new path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/common/expected.h"

namespace nadir {

// A regular file opened for reading; the descriptor closes with the object.
class InputFile {
 public:
  // Never blocks: a FIFO, device, socket or directory is refused before any
  // byte is read ("x.png: is a FIFO, not a regular file").
  static Expected<InputFile> open(const std::string& path);

  InputFile(InputFile&& other) noexcept;
  InputFile& operator=(InputFile&& other) noexcept;
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;
  ~InputFile();

  int fd() const { return fd_; }
  std::uint64_t size_bytes() const { return size_bytes_; }
  // Reads the whole file, refusing one larger than max_bytes.
  Expected<std::string> read_all(const std::string& path, std::uint64_t max_bytes) const;
  // The same into memory from `buffer(size_bytes)`, which returns at least
  // that many bytes; the bytes read (fewer if the file shrank meanwhile).
  template <typename Buffer>
  Expected<std::size_t> read_into(const std::string& path, std::uint64_t max_bytes,
                                  Buffer&& buffer) const {
    if (Status s = check_size(path, max_bytes); !s) return s.error();
    return read_fully(path, buffer(std::size_t(size_bytes_)), std::size_t(size_bytes_));
  }

 private:
  InputFile(int fd, std::uint64_t size) : fd_(fd), size_bytes_(size) {}
  Status check_size(const std::string& path, std::uint64_t max_bytes) const;
  Expected<std::size_t> read_fully(const std::string& path, char* out, std::size_t bytes) const;
  int fd_ = -1;
  std::uint64_t size_bytes_ = 0;
};

// The check alone, for readers that open the file themselves (SQLite,
// cv::FileStorage): OK for a regular file (symbolic links followed).
Status require_regular_file(const std::string& path);

// An output may replace a regular file or create a new one; a directory,
// FIFO, device or socket at `path` (or at the temporary `path`.tmp an atomic
// write goes through) is refused.
Status check_output_path(const std::string& path);

}  // namespace nadir
