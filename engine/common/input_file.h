// Which paths the engine may read and write: only regular files are read, so
// a FIFO, a device or a directory given as input is a clear error at once
// instead of a hang; outputs go only onto a regular file or a new path.
#pragma once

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

 private:
  InputFile(int fd, std::uint64_t size) : fd_(fd), size_bytes_(size) {}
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
