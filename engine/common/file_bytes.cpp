// Whole-file reads (mapped, or one read) and atomic writes with clear errors.
#include "engine/common/file_bytes.h"

#include <sys/mman.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "engine/common/input_file.h"

namespace nadir {

FileBytes::FileBytes(FileBytes&& other) noexcept { *this = std::move(other); }

FileBytes& FileBytes::operator=(FileBytes&& other) noexcept {
  if (this == &other) return *this;
  release();
  mapped_ = std::exchange(other.mapped_, false);
  size_ = std::exchange(other.size_, 0);
  owned_ = std::move(other.owned_);
  data_ = mapped_ ? std::exchange(other.data_, nullptr) : owned_.data();
  other.data_ = nullptr;
  return *this;
}

FileBytes::~FileBytes() { release(); }

void FileBytes::release() {
  if (mapped_ && data_) ::munmap(const_cast<char*>(data_), size_);
  data_ = nullptr;
  size_ = 0;
  mapped_ = false;
  owned_.clear();
}

Expected<FileBytes> map_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  // The input-file checks: a regular file only, never a FIFO or a device.
  auto f = InputFile::open(path);
  if (!f) return f.error();
  FileBytes bytes;
  const std::uint64_t size = f->size_bytes();
  if (size > 0 && size <= max_bytes) {
    void* p = ::mmap(nullptr, std::size_t(size), PROT_READ, MAP_PRIVATE, f->fd(), 0);
    if (p != MAP_FAILED) {
      ::madvise(p, std::size_t(size), MADV_SEQUENTIAL);  // read once, front to back
      bytes.data_ = static_cast<const char*>(p);
      bytes.size_ = std::size_t(size);
      bytes.mapped_ = true;
      return bytes;
    }
  }
  // Too large (read_all names the limit), empty, or not mappable: one read.
  auto read = f->read_all(path, max_bytes);
  if (!read) return read.error();
  bytes.owned_ = std::move(*read);
  bytes.data_ = bytes.owned_.data();
  bytes.size_ = bytes.owned_.size();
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
