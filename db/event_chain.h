// The archive's tamper evidence: each event row carries the SHA-256 of its
// contents and of the previous event's hash, so editing, inserting or
// removing a row breaks the chain at that row.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace nadir {

// One chain per mission: a mission's first event has this prev_hash.
// (Per-mission chains let a mission be verified, exported or deleted on its
// own; each mission's head hash is also kept in missions.last_hash, so cutting
// events off the end of a chain is detected too.)
inline constexpr std::string_view kChainGenesisHash =
    "0000000000000000000000000000000000000000000000000000000000000000";

// The fields an event's hash covers, as stored (kind as its name).
struct EventHashInput {
  std::string_view prev_hash;  // 64 lowercase hex digits
  std::int64_t mission_id = 0;
  std::uint64_t seq = 0;
  double t_s = 0;
  std::string_view wall_time_utc;
  std::string_view kind;  // event_kind_name(): "transition", "alarm", ...
  std::string_view state;
  std::string_view text;
  std::string_view data_json;
};

// Canonical byte encoding, version 1 (what is hashed):
//   "nadir-event-v1" (14 bytes, a domain tag)
//   prev_hash        (its 64 ASCII hex digits)
//   mission_id       (8 bytes, two's complement, big-endian)
//   seq              (8 bytes, big-endian)
//   t_s              (the 8 bytes of its IEEE-754 binary64 bits, big-endian)
//   then wall_time_utc, kind, state, text, data_json, each as an 8-byte
//   big-endian length followed by its UTF-8 bytes.
// Length prefixes make the encoding unambiguous ("ab"+"c" != "a"+"bc").
std::string event_canonical_bytes(const EventHashInput& event);

// SHA-256 of event_canonical_bytes(), as 64 lowercase hex digits.
std::string event_hash(const EventHashInput& event);

// The result of ArchiveReader::verify_chain().
struct ChainBreak {
  std::int64_t mission_id = 0;   // 0: the archive as a whole (its seal, integrity_check)
  std::string table = "events";  // the table of the first bad row
  std::int64_t event_id = 0;     // that row's id (0: the mission's row or its seal)
  std::uint64_t seq = 0;
  std::string problem;  // what differs, in plain words
};

// Where the break is, for a message: " in mission 2 at events row id 7
// (seq 7)", " in mission 2 (its missions row)", " (archive_chain)".
std::string chain_break_location(const ChainBreak& b);

struct ChainReport {
  int missions_checked = 0;
  std::int64_t events_checked = 0;
  std::int64_t rows_checked = 0;          // of every record table (schema 3 on)
  std::optional<ChainBreak> first_break;  // empty: every link holds
  bool ok() const { return !first_break.has_value(); }
};

}  // namespace nadir
