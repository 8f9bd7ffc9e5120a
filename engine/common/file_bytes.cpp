// Whole-file reads and atomic writes with clear errors.
#include "engine/common/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "engine/common/input_file.h"

namespace nadir {

Expected<std::string> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  if (Status s = require_regular_file(path); !s) return s.error();  // a FIFO would hang
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) return Error{path + ": is a directory"};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path + ": cannot open: " + std::strerror(errno)};
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) return Error{path + ": cannot determine file size"};
  if (static_cast<std::uint64_t>(size) > max_bytes)
    return Error{path + ": file is " + std::to_string(size) + " bytes, more than the limit of " +
                 std::to_string(max_bytes)};
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  in.read(bytes.data(), size);
  if (!in) return Error{path + ": read failed"};
  return bytes;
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
