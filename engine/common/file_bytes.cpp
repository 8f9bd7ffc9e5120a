// Whole-file reads (mapped, or one read) and atomic writes with clear errors.
#include "engine/common/file_bytes.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

namespace nadir {
namespace {

// An open file descriptor, closed on scope exit.
struct OpenFile {
  int fd = -1;
  bool regular = false;
  std::uint64_t size = 0;  // of a regular file
  OpenFile() = default;
  OpenFile(OpenFile&& o) noexcept : fd(std::exchange(o.fd, -1)), regular(o.regular), size(o.size) {}
  OpenFile& operator=(OpenFile&&) = delete;
  ~OpenFile() {
    if (fd >= 0) ::close(fd);
  }
};

Error limit_error(const std::string& path, std::uint64_t size, std::uint64_t max_bytes) {
  return Error{path + ": file is " + std::to_string(size) + " bytes, more than the limit of " +
               std::to_string(max_bytes)};
}

// The one place every read opens its file and checks what it is.
Expected<OpenFile> open_for_reading(const std::string& path, std::uint64_t max_bytes) {
  OpenFile f;
  f.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (f.fd < 0) return Error{path + ": cannot open: " + std::strerror(errno)};
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) return Error{path + ": cannot read: " + std::strerror(errno)};
  if (S_ISDIR(st.st_mode)) return Error{path + ": is a directory"};
  f.regular = S_ISREG(st.st_mode);
  if (f.regular) {
    f.size = std::uint64_t(st.st_size);
    if (f.size > max_bytes) return limit_error(path, f.size, max_bytes);
  }
  return f;
}

// Everything from fd into out (the whole regular file, or up to EOF).
Status read_all(const OpenFile& f, const std::string& path, std::uint64_t max_bytes,
                std::string& out) {
  if (f.regular) {
    out.resize(std::size_t(f.size));
    std::size_t got = 0;
    while (got < out.size()) {
      const ssize_t n = ::read(f.fd, out.data() + got, out.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0)
        return Error{path + ": read failed" +
                     (n < 0 ? std::string(": ") + std::strerror(errno) : "")};
      got += std::size_t(n);
    }
    return Ok{};
  }
  char buffer[65536];  // a pipe or a device: no size to ask for
  for (;;) {
    const ssize_t n = ::read(f.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return Error{path + ": read failed: " + std::strerror(errno)};
    if (n == 0) return Ok{};
    if (out.size() + std::size_t(n) > max_bytes)
      return limit_error(path, out.size() + std::size_t(n), max_bytes);
    out.append(buffer, std::size_t(n));
  }
}

}  // namespace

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
  auto f = open_for_reading(path, max_bytes);
  if (!f) return f.error();
  FileBytes bytes;
  if (f->regular && f->size > 0) {
    void* p = ::mmap(nullptr, std::size_t(f->size), PROT_READ, MAP_PRIVATE, f->fd, 0);
    if (p != MAP_FAILED) {
      ::madvise(p, std::size_t(f->size), MADV_SEQUENTIAL);  // read once, front to back
      bytes.data_ = static_cast<const char*>(p);
      bytes.size_ = std::size_t(f->size);
      bytes.mapped_ = true;
      return bytes;
    }
  }
  if (Status s = read_all(*f, path, max_bytes, bytes.owned_); !s) return s.error();
  bytes.data_ = bytes.owned_.data();
  bytes.size_ = bytes.owned_.size();
  return bytes;
}

Expected<std::string> read_file_bytes(const std::string& path, std::uint64_t max_bytes) {
  auto f = open_for_reading(path, max_bytes);
  if (!f) return f.error();
  std::string bytes;
  if (Status s = read_all(*f, path, max_bytes, bytes); !s) return s.error();
  return bytes;
}

Status write_file_atomically(const std::string& path, std::string_view bytes) {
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
