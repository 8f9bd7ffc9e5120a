// nadir-cli missions: the missions of an archive as a table (id, name,
// operator, start, duration, outcome, warnings), or as JSON for scripts.
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli/analysis_io.h"
#include "app/cli/archive_path.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "db/archive_reader.h"
#include "engine/common/printable_text.h"

namespace nadir::cli {
namespace {

struct MissionsOptions {
  std::string db;
  std::string json_out;
};

// "2026-12-13T02:21:47.123Z" -> "2026-12-13 02:21:47": a terminal column.
std::string short_time(const std::string& utc) {
  std::string t = utc.substr(0, 19);
  if (t.size() > 10 && t[10] == 'T') t[10] = ' ';
  return t;
}

std::string duration_text(double s) {
  const long total = long(s + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld", total / 60, total % 60);
  return text;
}

// Cuts long names so the table stays aligned, marking the cut.
std::string fit(const std::string& text, std::size_t width) {
  return text.size() <= width ? text : text.substr(0, width - 1) + "~";
}

int run_missions(const MissionsOptions& o) {
  if (Status s = check_output_paths({o.json_out}); !s) return fail_bad_input(s.error().message);
  if (Status s = check_archive_to_read(o.db); !s) return fail_bad_input(s.error().message);
  auto reader = ArchiveReader::open(o.db);
  if (!reader) return fail_bad_input(reader.error().message);
  auto missions = reader->list_missions();
  if (!missions) return fail_bad_input(missions.error().message);

  if (!o.json_out.empty()) {
    nlohmann::json list = nlohmann::json::array();
    for (const MissionSummary& m : *missions)
      list.push_back({{"id", m.id},
                      {"name", m.name},
                      {"operator", m.operator_name},
                      {"scene", m.scene},
                      {"started_utc", m.started_utc},
                      {"ended_utc", m.ended_utc},
                      {"duration_s", m.duration_s},
                      {"outcome", m.outcome},
                      {"last_state", m.last_state},
                      {"warnings", m.warning_count}});
    if (Status s = write_json(o.json_out, list); !s) return fail_bad_input(s.error().message);
    if (o.json_out == "-") return kExitOk;
  }
  if (missions->empty()) {
    std::printf("%s: no missions\n", printable_text(o.db).c_str());
    return kExitOk;
  }
  std::printf("%4s  %-28s  %-14s  %-19s  %8s  %-24s  %8s\n", "id", "name", "operator",
              "start (UTC)", "duration", "outcome", "warnings");
  for (const MissionSummary& m : *missions) {
    std::string outcome = m.outcome;
    if (outcome == "in progress" && !m.last_state.empty()) outcome += " (" + m.last_state + ")";
    std::printf("%4lld  %-28s  %-14s  %-19s  %8s  %-24s  %8d\n", (long long)m.id,
                fit(m.name, 28).c_str(), fit(m.operator_name, 14).c_str(),
                short_time(m.started_utc).c_str(), duration_text(m.duration_s).c_str(),
                fit(outcome, 24).c_str(), m.warning_count);
  }
  return kExitOk;
}

const RegisterCommand kMissions{
    "missions", "List the missions of an archive", [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<MissionsOptions>();
      sub.add_option("--db", o->db, "mission archive")->required();
      sub.add_option("--json", o->json_out,
                     "also write the list as JSON to a file (- for stdout only)");
      return [o] { return run_missions(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
