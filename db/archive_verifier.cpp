// Verifies a schema-3 archive's chain (see archive_verifier.h).
#include "db/archive_verifier.h"

#include <string>
#include <vector>

#include "db/archive_chain.h"

namespace nadir {

namespace {

std::string short_tag(const std::string& tag) {
  return tag.size() > 12 ? tag.substr(0, 12) + "..." : tag;
}

ChainBreak mission_break(std::int64_t mission_id, std::string problem) {
  ChainBreak b;
  b.mission_id = mission_id;
  b.table = "missions";
  b.problem = std::move(problem);
  return b;
}

// The key the verifier holds must be the archive's.
Status check_key(SqliteConnection& db, const ChainTagger& tagger, bool& seal_present) {
  auto rows = db.query_int("SELECT COUNT(*) FROM archive_chain");
  if (!rows) return rows.error();
  seal_present = *rows == 1;
  if (!seal_present) return Ok{};
  auto stored = db.query_text("SELECT key_id FROM archive_chain WHERE id = 1");
  if (!stored) return stored.error();
  if (*stored == tagger.key_id()) return Ok{};
  if (stored->empty())
    return Error{db.path() + ": the archive has no key; verify it without --key-file"};
  if (!tagger.keyed())
    return Error{db.path() + ": the archive is keyed; pass its key file (--key-file) to verify it"};
  return Error{db.path() + ": the key file does not match the archive's key"};
}

// The missions' own chain: each row against its genesis, then the seal.
// Returns the computed genesis of each mission (by position).
std::vector<std::string> verify_missions(SqliteConnection& db, const ChainTagger& tagger,
                                         const std::vector<ChainedMission>& missions,
                                         ChainReport& report) {
  std::vector<std::string> genesis;
  std::string prev(kChainGenesisHash);
  std::int64_t prev_id = 0;
  for (const ChainedMission& m : missions) {
    const std::string g = mission_genesis(tagger, prev, m.id, m.name, m.operator_name, m.scene,
                                          m.seed, m.config, m.started);
    if (g != m.genesis && !report.first_break) {
      std::string gap;
      if (m.id != prev_id + 1)
        gap = " (missions " + std::to_string(prev_id + 1) + ".." + std::to_string(m.id - 1) +
              " are missing)";
      report.first_break = mission_break(
          m.id, "the mission's row does not match its genesis hash " + short_tag(m.genesis) +
                    ": its name, operator, scene, seed, configuration or start time was edited, "
                    "or a mission before it was removed" +
                    gap);
    }
    genesis.push_back(g);
    prev = g;
    prev_id = m.id;
  }
  if (report.first_break) return genesis;
  auto head = db.query_text("SELECT missions_head FROM archive_chain WHERE id = 1");
  auto count = db.query_int("SELECT mission_count FROM archive_chain WHERE id = 1");
  const auto n = static_cast<std::int64_t>(missions.size());
  if (!head || !count || *head != missions_seal(tagger, prev, n)) {
    ChainBreak b = mission_break(0, "");
    b.table = "archive_chain";
    b.problem = "the archive's seal does not match its missions: " +
                (count && *count != n
                     ? "it counts " + std::to_string(*count) + " missions, the file holds " +
                           std::to_string(n) + " (the last missions were removed)"
                     : std::string("the last mission was removed or replaced, "
                                   "or the seal was edited"));
    report.first_break = b;
  }
  return genesis;
}

// One mission's rows, then its end and seal.
Status verify_rows(SqliteConnection& db, const ChainTagger& tagger, const ChainedMission& m,
                   const std::string& genesis, ChainReport& report) {
  std::int64_t prev_seq = 0;
  auto tip = walk_mission_chain(db, tagger, m.id, genesis, [&](const ChainRow& r) {
    ++report.rows_checked;
    if (r.table == "events") ++report.events_checked;
    if (r.stored_tag != r.computed_tag) {
      ChainBreak b;
      b.mission_id = m.id;
      b.table = std::string(r.table);
      b.event_id = r.id;
      b.seq = static_cast<std::uint64_t>(r.seq);
      b.problem = "its stored hash " + short_tag(r.stored_tag) +
                  " does not match its contents and the link before it: the row was altered, "
                  "or a row before it (after seq " +
                  std::to_string(prev_seq) + ") was removed or inserted";
      report.first_break = b;
      return false;
    }
    prev_seq = r.seq;
    return true;
  });
  if (!tip) return tip.error();
  if (report.first_break) return Ok{};
  tip->ended = m.ended_set;
  tip->ended_utc = m.ended;
  tip->outcome = m.outcome;
  if (chain_seal(tagger, *tip) != m.last_hash || tip->tag != m.chain_tip ||
      tip->length != m.chain_length) {
    ChainBreak b = mission_break(m.id, "");
    b.seq = static_cast<std::uint64_t>(prev_seq);
    b.problem =
        "its chain head (missions.last_hash " + short_tag(m.last_hash) +
        ") does not seal its rows: " +
        (tip->length < m.chain_length
             ? "the seal counts " + std::to_string(m.chain_length) + " links, the file holds " +
                   std::to_string(tip->length) + " (rows were removed from its end)"
             : std::string("rows were removed from its end, or its end (ended_utc, outcome) "
                           "was edited"));
    report.first_break = b;
  }
  return Ok{};
}

}  // namespace

Expected<std::optional<std::string>> integrity_problem(SqliteConnection& db) {
  auto result = db.query_text("PRAGMA integrity_check(1)");
  if (!result) return result.error();
  if (*result == "ok") return std::optional<std::string>();
  return std::optional<std::string>(*result);
}

Expected<ChainReport> verify_archive_chain(SqliteConnection& db, const ChainTagger& tagger,
                                           std::optional<std::int64_t> mission_id) {
  ChainReport report;
  bool seal_present = false;
  if (auto st = check_key(db, tagger, seal_present); !st) return st.error();
  auto missions = read_chained_missions(db);
  if (!missions) return missions.error();
  const ChainedMission* only = nullptr;
  for (const ChainedMission& m : *missions)
    if (mission_id && m.id == *mission_id) only = &m;
  if (mission_id && !only)
    return Error{"mission " + std::to_string(*mission_id) + " not found in " + db.path()};
  if (!seal_present) {
    ChainBreak b = mission_break(0, "the archive's seal (the archive_chain row) was removed");
    b.table = "archive_chain";
    report.first_break = b;
    return report;
  }
  const std::vector<std::string> genesis = verify_missions(db, tagger, *missions, report);
  for (std::size_t i = 0; i < missions->size() && !report.first_break; ++i) {
    const ChainedMission& m = (*missions)[i];
    if (only && &m != only) continue;
    ++report.missions_checked;
    if (auto st = verify_rows(db, tagger, m, genesis[i], report); !st) return st.error();
  }
  return report;
}

}  // namespace nadir
