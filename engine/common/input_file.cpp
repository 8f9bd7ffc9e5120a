// Regular-file checks for every input and output path.
#include "engine/common/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace nadir {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

Error not_regular(const std::string& path, mode_t mode, const char* role) {
  return Error{path + ": is " + std::string(kind_of(mode)) + ", not a regular file" + role};
}

// "nope.yaml: cannot open: No such file or directory", as the readers said
// before these checks.
Error os_error(const std::string& path, const char* what, int err) {
  return Error{path + ": " + what + ": " + std::strerror(err)};
}

}  // namespace

Expected<InputFile> InputFile::open(const std::string& path) {
  // stat first, so a device is never opened (opening some has side effects).
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return os_error(path, "cannot open", errno);
  if (!S_ISREG(st.st_mode)) return not_regular(path, st.st_mode, "");
  // O_NONBLOCK: should the path be swapped for a FIFO after the stat, open
  // still returns at once and the fstat below refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) return os_error(path, "cannot open", errno);
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    return not_regular(path, st.st_mode, "");
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return InputFile(fd, std::uint64_t(st.st_size));
}

InputFile::InputFile(InputFile&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), size_bytes_(other.size_bytes_) {}

InputFile& InputFile::operator=(InputFile&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
    size_bytes_ = other.size_bytes_;
  }
  return *this;
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

Status InputFile::check_size(const std::string& path, std::uint64_t max_bytes) const {
  if (size_bytes_ > max_bytes)
    return Error{path + ": file is " + std::to_string(size_bytes_) +
                 " bytes, more than the limit of " + std::to_string(max_bytes)};
  return Ok{};
}

Expected<std::size_t> InputFile::read_fully(const std::string& path, char* out,
                                            std::size_t bytes) const {
  std::size_t done = 0;
  while (done < bytes) {
    const ssize_t n = ::pread(fd_, out + done, bytes - done, off_t(done));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return os_error(path, "read failed", errno);
    if (n == 0) break;  // shrank while being read
    done += std::size_t(n);
  }
  return done;
}

Expected<std::string> InputFile::read_all(const std::string& path, std::uint64_t max_bytes) const {
  std::string bytes;
  auto read = read_into(path, max_bytes, [&](std::size_t n) {
    bytes.resize(n);
    return bytes.data();
  });
  if (!read) return read.error();
  bytes.resize(*read);
  return bytes;
}

Status require_regular_file(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return os_error(path, "cannot open", errno);
  if (!S_ISREG(st.st_mode)) return not_regular(path, st.st_mode, "");
  return Ok{};
}

Status check_output_path(const std::string& path) {
  if (path.empty()) return Error{"an output path is empty"};
  for (const std::string& p : {path, path + ".tmp"}) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) {
      if (errno == ENOENT) continue;  // a new file (a missing directory fails at the write)
      return os_error(p, "cannot write", errno);
    }
    if (!S_ISREG(st.st_mode))
      return not_regular(p, st.st_mode, "; outputs replace only a regular file or make a new one");
  }
  return Ok{};
}

}  // namespace nadir
