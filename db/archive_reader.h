// ArchiveReader: opens a mission archive read-only, also while a recorder
// (another thread or process) is writing it, to list, load and verify
// missions. It never writes to the file. One reader is used by one thread at
// a time; open one per thread (they are cheap).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "db/archived_mission.h"
#include "db/event_chain.h"
#include "engine/common/expected.h"

namespace nadir {

class ArchiveReader {
 public:
  // Errors: "PATH: no such archive", "PATH: not a SQLite database (...)",
  // "PATH: not a Nadir archive (...)", "PATH: archive schema version N is
  // newer than this build knows (M)...". Readers never block the recorder
  // (WAL); a busy moment (WAL recovery after a crash) is waited out up to
  // busy_timeout_ms.
  static Expected<ArchiveReader> open(const std::string& path, int busy_timeout_ms = 5000);

  ArchiveReader(ArchiveReader&&) noexcept;
  ArchiveReader& operator=(ArchiveReader&&) noexcept;
  ~ArchiveReader();

  Expected<std::vector<MissionSummary>> list_missions();
  // Each call reads one consistent snapshot. Without blobs, captures come
  // back with empty PNG and cloud vectors (for timelines and lists).
  // Unknown id: "mission 7 not found in PATH".
  Expected<ArchivedMission> load_mission(std::int64_t mission_id, bool with_blobs = true);
  // Runs PRAGMA integrity_check, then checks the chain (of one mission, or
  // of all): from schema 3 every row of every table, the missions' chain and
  // the archive's seal (archive_chain.h); a schema 2 file, its events' chain.
  // The report names the first mission and row that is wrong. `key`: the
  // archive's HMAC key (the bytes of its key file), if it has one. An Error
  // when the file cannot be read, the mission does not exist, or the key
  // does not fit the archive.
  Expected<ChainReport> verify_chain(std::optional<std::int64_t> mission_id = std::nullopt,
                                     const std::string& key = {});

  const std::string& path() const;

 private:
  struct Impl;
  explicit ArchiveReader(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace nadir
