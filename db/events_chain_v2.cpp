// Schema 2's events-only chain check (see events_chain_v2.h).
#include "db/events_chain_v2.h"

#include <string>
#include <utility>
#include <vector>

namespace nadir {
namespace {

std::string short_hash(const std::string& hash) {
  return hash.size() > 12 ? hash.substr(0, 12) + "..." : hash;
}

// The break of one event row, or nothing when it links to `expected_prev`.
std::optional<std::string> event_link_problem(const SqliteStatement& s, std::int64_t mission_id,
                                              const std::string& expected_prev,
                                              std::uint64_t prev_seq) {
  const std::string wall = s.column_text(3), kind = s.column_text(4), state = s.column_text(5),
                    text = s.column_text(6), data = s.column_text(7), prev = s.column_text(8),
                    stored = s.column_text(9);
  if (prev != expected_prev)
    return "prev_hash " + short_hash(prev) + " is not the hash of the previous event " +
           (prev_seq ? "(seq " + std::to_string(prev_seq) + ") " : "(none: first event) ") +
           short_hash(expected_prev) + ": an event was removed, inserted or re-hashed";
  const auto seq = static_cast<std::uint64_t>(s.column_int64(1));
  const std::string actual =
      event_hash({prev, mission_id, seq, s.column_double(2), wall, kind, state, text, data});
  if (actual != stored)
    return "stored hash " + short_hash(stored) + " but the row's contents hash to " +
           short_hash(actual) + ": the row was altered";
  return std::nullopt;
}

Status verify_mission(SqliteConnection& db, std::int64_t mission_id, const std::string& head,
                      ChainReport& report) {
  auto stmt = db.prepare(
      "SELECT id, seq, t_s, wall_time_utc, kind, state, text, data_json, prev_hash, hash "
      "FROM events WHERE mission_id = ?1 ORDER BY seq");
  if (!stmt) return stmt.error();
  stmt->bind(1, mission_id);
  std::string expected_prev(kChainGenesisHash);
  std::uint64_t prev_seq = 0;
  for (;;) {
    auto row = stmt->step();
    if (!row) return row.error();
    if (!*row) break;
    ++report.events_checked;
    const auto seq = static_cast<std::uint64_t>(stmt->column_int64(1));
    if (auto problem = event_link_problem(*stmt, mission_id, expected_prev, prev_seq)) {
      report.first_break =
          ChainBreak{mission_id, "events", stmt->column_int64(0), seq, std::move(*problem)};
      return Ok{};
    }
    expected_prev = stmt->column_text(9);
    prev_seq = seq;
  }
  if (head != expected_prev)
    report.first_break = ChainBreak{
        mission_id, "missions", 0, prev_seq,
        "the mission's chain head " + short_hash(head) + " is not the hash of its last event " +
            short_hash(expected_prev) + ": events at the end were removed or the head altered"};
  return Ok{};
}

}  // namespace

Expected<ChainReport> verify_events_chain_v2(SqliteConnection& db,
                                             std::optional<std::int64_t> mission_id) {
  auto stmt = db.prepare(mission_id ? "SELECT id, last_hash FROM missions WHERE id = ?1"
                                    : "SELECT id, last_hash FROM missions ORDER BY id");
  if (!stmt) return stmt.error();
  if (mission_id) stmt->bind(1, *mission_id);
  std::vector<std::pair<std::int64_t, std::string>> missions;
  for (;;) {
    auto row = stmt->step();
    if (!row) return row.error();
    if (!*row) break;
    missions.emplace_back(stmt->column_int64(0), stmt->column_text(1));
  }
  if (mission_id && missions.empty())
    return Error{"mission " + std::to_string(*mission_id) + " not found in " + db.path()};
  ChainReport report;
  for (const auto& [id, head] : missions) {
    ++report.missions_checked;
    if (auto st = verify_mission(db, id, head, report); !st) return st.error();
    if (report.first_break) break;
  }
  report.rows_checked = report.events_checked;  // schema 2 chains its events only
  return report;
}

}  // namespace nadir
