// nadir-cli verify: checks the archive: SQLite's integrity_check, then the
// tamper-evident chain over every row of every table, the missions' chain
// and the archive's seal (with its HMAC key, if it has one). Exit 0 when
// everything holds; damage or an edit is bad input (exit 2), named on stderr
// by mission, table and row.
#include <cstdio>
#include <memory>
#include <optional>

#include "app/cli/archive_path.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "db/archive_reader.h"
#include "db/digest.h"

namespace nadir::cli {
namespace {

struct VerifyOptions {
  std::string db;
  std::int64_t mission = 0;  // 0: every mission
  std::string key_file;
};

int run_verify(const VerifyOptions& o) {
  if (Status s = check_archive_to_read(o.db); !s) return fail_bad_input(s.error().message);
  std::string key;
  if (!o.key_file.empty()) {
    auto read = read_key_file(o.key_file);
    if (!read) return fail_bad_input(read.error().message);
    key = std::move(read).value();
  }
  auto reader = ArchiveReader::open(o.db);
  if (!reader) return fail_bad_input(reader.error().message);
  auto report = reader->verify_chain(o.mission > 0 ? std::optional(o.mission) : std::nullopt, key);
  if (!report) return fail_bad_input(report.error().message);
  if (const auto& b = report->first_break)
    return fail_bad_input(o.db + ": chain broken" + chain_break_location(*b) + ": " + b->problem);
  std::printf("chain ok: %lld rows (%lld events) in %d missions%s\n",
              (long long)report->rows_checked, (long long)report->events_checked,
              report->missions_checked, key.empty() ? "" : ", keyed");
  return kExitOk;
}

const RegisterCommand kVerify{
    "verify", "Check the archive: integrity and the tamper-evident chain over every row",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<VerifyOptions>();
      sub.add_option("--db", o->db, "mission archive")->required();
      sub.add_option("--mission", o->mission, "only this mission")->check(integer_in(1, INT64_MAX));
      sub.add_option("--key-file", o->key_file,
                     "the archive's HMAC key (the file given to the recorder)");
      return [o] { return run_verify(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
