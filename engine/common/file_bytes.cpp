// Whole-file reads (into scratch memory, or a string) and atomic writes with clear errors.
#include "engine/common/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "engine/common/input_file.h"

namespace nadir {

Expected<FileBytes> load_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  // The input-file checks: a regular file only, never a FIFO or a device.
  auto f = InputFile::open(path);
  if (!f) return f.error();
  FileBytes bytes;
  auto read =
      f->read_into(path, max_bytes, [&](std::size_t n) { return bytes.buffer_.reserve(n); });
  if (!read) return read.error();
  bytes.size_ = *read;
  return bytes;
}

Expected<std::string> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  auto f = InputFile::open(path);  // a FIFO would hang; a directory is no file
  if (!f) return f.error();
  return f->read_all(path, max_bytes);
}

Status write_file_atomically(const std::string& path, std::string_view bytes) {
  if (Status s = check_output_path(path); !s) return s;  // never rename over a device
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path + ": cannot write: " + std::strerror(errno)};
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      return Error{path + ": write failed (disk full?)"};
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    return Error{path + ": cannot rename temporary file: " + ec.message()};
  }
  return Ok{};
}

}  // namespace nadir
