// Schema 2's tamper evidence, checked: each mission's events form a hash
// chain (event_chain.h) whose head is missions.last_hash. The reader checks
// schema 2 archives with it, and the migration to schema 3 checks it before
// it chains every table, so an edit made under schema 2 is not sealed in.
// Internal to db/.
#pragma once

#include <cstdint>
#include <optional>

#include "db/event_chain.h"
#include "db/sqlite_connection.h"

namespace nadir {

// Checks one mission's chain (all of them when empty) into `report`; the
// first break found ends the check. An Error only when the file cannot be
// read or the mission is unknown.
Expected<ChainReport> verify_events_chain_v2(SqliteConnection& db,
                                             std::optional<std::int64_t> mission_id);

}  // namespace nadir
