// The archive's tamper evidence from schema 3 on: every row of every record
// table of a mission (events, captures, analyses, track samples, telemetry,
// frames) is one link of the mission's chain, in sequence order; the
// mission's row is its first link (its genesis, which also covers the
// previous mission's genesis, so the missions form a chain).
// missions.last_hash seals the chain's tip and length and the mission's end
// (ended_utc, outcome), so cutting its tail shows even when the cut rows'
// hashes are copied, and so does an edited or erased outcome;
// archive_chain.missions_head seals the last mission and the count, so
// deleting whole missions shows. Blobs enter a link as their SHA-256.
//
// Each link is tag(canonical bytes): HMAC-SHA-256 with the archive's key if
// it has one (then nobody without the key can recompute the chain), plain
// SHA-256 if not (then a recomputed chain passes: it shows accidents and
// naive edits only). Internal to db/.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "db/digest.h"
#include "db/sqlite_connection.h"

namespace nadir {

// A record table's hashed columns, in INSERT order (after mission_id and
// seq; its `hash` column comes last and is not hashed).
struct RecordTable {
  const char* name;
  std::vector<const char*> columns;
  // Columns from this index on were added by a later schema (track_samples'
  // heading_deg, schema 4): a row's link holds them only when they are not
  // NULL, so rows written before them verify as they were written, and a
  // file without them (not yet migrated) reads them as NULL.
  std::size_t first_late_column = SIZE_MAX;
};
const std::vector<RecordTable>& record_tables();
const RecordTable& record_table(std::string_view name);
// Whether `table` has `column` (a file of an older schema may not).
Expected<bool> has_column(SqliteConnection& db, std::string_view table, std::string_view column);
// "INSERT INTO name (mission_id, seq, columns..., hash) VALUES (?1, ...)".
std::string insert_sql(const RecordTable& table);

// The canonical bytes of a link: typed, length-prefixed values, so no two
// different rows encode alike. Doubles are canonical (-0 as 0, NaN as NULL:
// what SQLite stores), blobs their SHA-256.
class LinkEncoder {
 public:
  LinkEncoder(std::string_view domain, std::string_view prev_tag);
  void add(std::int64_t value);
  void add(double value);
  void add_text(std::string_view text);
  void add_blob(const std::uint8_t* bytes, std::size_t size);
  void add_null();
  // Column `column` of the current row, by its storage class.
  void add_column(sqlite3_stmt* stmt, int column);
  const std::string& bytes() const { return bytes_; }

 private:
  void add_u64(std::uint64_t value);
  std::string bytes_;
};

// A record row's link: the table, its mission and seq, then its columns.
LinkEncoder record_link(std::string_view table, std::string_view prev_tag, std::int64_t mission_id,
                        std::int64_t seq);

// The chain's state for one mission.
struct ChainTip {
  std::string tag;          // the last link (the genesis for a new mission)
  std::int64_t length = 0;  // links after the genesis (its rows)
  // The mission's end, which the seal covers (a record that arrives after
  // it still extends the chain).
  bool ended = false;
  std::string ended_utc, outcome;
};

std::string mission_genesis(const ChainTagger& tagger, std::string_view prev_genesis,
                            std::int64_t mission_id, std::string_view name,
                            std::string_view operator_name, std::string_view scene,
                            std::int64_t seed, std::string_view config_json,
                            std::string_view started_utc);
std::string chain_seal(const ChainTagger& tagger, const ChainTip& tip);
std::string missions_seal(const ChainTagger& tagger, std::string_view last_genesis,
                          std::int64_t mission_count);

// One row of a mission's chain as the archive holds it, walked in seq order.
struct ChainRow {
  std::string_view table;
  std::int64_t id = 0;
  std::int64_t seq = 0;
  std::string stored_tag;    // its hash column
  std::string computed_tag;  // from its contents and the previous link
};

// Walks every record row of one mission in seq order (merging the tables),
// recomputing each link from the previous *computed* one; `each` may stop
// the walk by returning false. Returns the computed tip.
Expected<ChainTip> walk_mission_chain(SqliteConnection& db, const ChainTagger& tagger,
                                      std::int64_t mission_id, const std::string& genesis,
                                      const std::function<bool(const ChainRow&)>& each);

// A mission's row as the chain sees it: what its genesis covers, its end
// (which its seal covers) and the chain columns stored with it.
struct ChainedMission {
  std::int64_t id = 0, seed = 0, chain_length = 0;
  std::string name, operator_name, scene, config, started, ended, outcome;
  std::string genesis, chain_tip, last_hash;
  // Either of ended_utc and outcome set: the writer's rule, which the
  // migration and the verifier must share or a half-ended row reads as tampered.
  bool ended_set = false;
};
Expected<std::vector<ChainedMission>> read_chained_missions(SqliteConnection& db);
// The end of a mission row as its seal covers it (ended_utc, outcome columns).
bool mission_row_ended(const SqliteStatement& row, int ended_column, int outcome_column);

// Schema 3's chain columns and table, and the chain computed for every row
// already in the file (the migration from schema 2).
Status add_archive_chain(SqliteConnection& db, const ChainTagger& tagger);
// Recomputes every link, seal and the archive's seal from the rows as they
// are (the migration's second half; the tests use it as a forger would).
Status rechain_archive(SqliteConnection& db, const ChainTagger& tagger);

}  // namespace nadir
