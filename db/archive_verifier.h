// The whole-archive check behind ArchiveReader::verify_chain for schema 3
// on: PRAGMA integrity_check, the missions' chain and seal, and each
// mission's chain over every record row (archive_chain.h). Names the first
// mission and row that is wrong. Internal to db/.
#pragma once

#include <cstdint>
#include <optional>

#include "db/digest.h"
#include "db/event_chain.h"
#include "db/sqlite_connection.h"

namespace nadir {

// SQLite's own check of the file (pages, indexes); the first problem, or
// nothing when it says "ok".
Expected<std::optional<std::string>> integrity_problem(SqliteConnection& db);

// An Error when the file cannot be read, the mission is unknown, or the key
// does not fit the archive (keyed without a key, a wrong key, a key for an
// unkeyed archive); otherwise the report.
Expected<ChainReport> verify_archive_chain(SqliteConnection& db, const ChainTagger& tagger,
                                           std::optional<std::int64_t> mission_id);

}  // namespace nadir
