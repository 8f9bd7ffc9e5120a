// The recorder's exclusive lock file (see archive_lock.h).
#include "db/archive_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace nadir {

namespace {

// The holder's pid, as it wrote it (for the refusal's message only).
std::string holder_pid(int fd) {
  char text[32] = {};
  const ssize_t n = pread(fd, text, sizeof text - 1, 0);
  std::string pid(text, n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.find_first_not_of("0123456789") == std::string::npos ? pid : std::string();
}

}  // namespace

std::string ArchiveLock::lock_path(const std::string& archive_path) {
  return archive_path + ".lock";
}

Expected<ArchiveLock> ArchiveLock::acquire(const std::string& archive_path) {
  const std::string path = lock_path(archive_path);
  // O_NOFOLLOW: a symlink planted at the lock's path is not followed.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0644);
  if (fd < 0) return Error{path + ": cannot open the archive's lock file: " + std::strerror(errno)};
  ArchiveLock lock(fd);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err == EWOULDBLOCK) {
      const std::string pid = holder_pid(fd);
      return Error{archive_path + ": another recorder is writing this archive" +
                   (pid.empty() ? std::string() : " (pid " + pid + ")") +
                   "; readers may open it, a second recorder may not"};
    }
    return Error{path + ": cannot lock the archive: " + std::strerror(err)};
  }
  // Ours now: say who holds it (best effort; the lock, not the text, counts).
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  return lock;
}

ArchiveLock::ArchiveLock(ArchiveLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

ArchiveLock& ArchiveLock::operator=(ArchiveLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

ArchiveLock::~ArchiveLock() {
  // Closing the descriptor releases the flock; the file stays (deleting it
  // would race a recorder that just opened it).
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace nadir
