// nadir-cli verify: checks the archive's hash chains. Exit 0 when every link
// holds; a broken link is bad input (exit 2) and is named on stderr.
#include <cstdio>
#include <memory>
#include <optional>

#include "app/cli/archive_path.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "db/archive_reader.h"

namespace nadir::cli {
namespace {

struct VerifyOptions {
  std::string db;
  std::int64_t mission = 0;  // 0: every mission
};

int run_verify(const VerifyOptions& o) {
  if (Status s = check_archive_to_read(o.db); !s) return fail_bad_input(s.error().message);
  auto reader = ArchiveReader::open(o.db);
  if (!reader) return fail_bad_input(reader.error().message);
  auto report = reader->verify_chain(o.mission > 0 ? std::optional(o.mission) : std::nullopt);
  if (!report) return fail_bad_input(report.error().message);
  if (const auto& b = report->first_break) {
    return fail_bad_input(o.db + ": chain broken in mission " + std::to_string(b->mission_id) +
                          (b->event_id > 0 ? " at event id " + std::to_string(b->event_id) +
                                                 " (seq " + std::to_string(b->seq) + ")"
                                           : std::string(" at its head")) +
                          ": " + b->problem);
  }
  std::printf("chain ok: %lld events in %d missions\n", (long long)report->events_checked,
              report->missions_checked);
  return kExitOk;
}

const RegisterCommand kVerify{
    "verify", "Check the archive's tamper-evident hash chains",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<VerifyOptions>();
      sub.add_option("--db", o->db, "mission archive")->required();
      sub.add_option("--mission", o->mission, "only this mission")->check(integer_in(1, INT64_MAX));
      return [o] { return run_verify(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
