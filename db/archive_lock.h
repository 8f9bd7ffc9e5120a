// ArchiveLock: the one-writer-per-archive rule. The recorder holds an
// exclusive flock(2) on "ARCHIVE.lock" for as long as it records; a second
// recorder is refused at once (never queued behind the first, never mixing
// its sequence numbers into the same file). Readers never take it, so they
// are never blocked. The kernel drops the lock when the holder dies (kill -9
// included), so a crashed recorder never leaves the archive locked.
#pragma once

#include <string>

#include "engine/common/expected.h"

namespace nadir {

class ArchiveLock {
 public:
  // The lock file's path for an archive.
  static std::string lock_path(const std::string& archive_path);

  // Takes the lock without waiting. Errors: "PATH: another recorder is
  // writing this archive (pid N); readers may open it, a second recorder
  // may not", or why the lock file cannot be opened.
  static Expected<ArchiveLock> acquire(const std::string& archive_path);

  ArchiveLock() = default;
  ArchiveLock(ArchiveLock&& other) noexcept;
  ArchiveLock& operator=(ArchiveLock&& other) noexcept;
  ~ArchiveLock();
  ArchiveLock(const ArchiveLock&) = delete;
  ArchiveLock& operator=(const ArchiveLock&) = delete;

  bool held() const { return fd_ >= 0; }

 private:
  explicit ArchiveLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace nadir
