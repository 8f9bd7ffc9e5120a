// nadir-cli replay: a recorded mission's timeline, what the operator saw at
// a given time, and (with --export) the supervisor's HTML/PNG/CSV report.
// The archive is only read.
#include <cstdio>
#include <memory>

#include "app/cli/archive_path.h"
#include "app/cli/buffered_report.h"
#include "app/cli/command_registry.h"
#include "app/cli/flag_checks.h"
#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "mission/step_guidance.h"
#include "replay/replay_timeline.h"
#include "report/report_export.h"

namespace nadir::cli {
namespace {

struct ReplayOptions {
  std::string db;
  std::int64_t mission = 0;
  double at_s = -1;  // -1: the end
  std::string export_dir;
  bool quiet_timeline = false;
};

void print_timeline(std::FILE* out, const ReplayTimeline& timeline) {
  std::fprintf(out, "Timeline (%zu events):\n", timeline.event_times().size());
  for (const MissionEvent& e : timeline.mission().events)
    if (is_logged(e.what) && !e.text.empty())
      std::fprintf(out, "  [%7.1f s] %-18s %-10s %s\n", e.t_s, event_kind_name(e.what),
                   mission_state_name(e.state), e.text.c_str());
  std::fprintf(out, "States:");
  for (const StateBand& b : timeline.state_bands())
    std::fprintf(out, " %s %.1f-%.1f s;", mission_state_name(b.state), b.from_s, b.to_s);
  std::fprintf(out, "\n");
}

void print_state(std::FILE* out, const MissionModel& m) {
  std::fprintf(out, "\nState at %.1f s: %s\n", m.t_s, mission_state_name(m.state));
  const StepGuidance g = step_guidance(m, GuidanceMode::Replay);
  std::fprintf(out, "  step: %s: %s\n", g.title.c_str(), g.instruction.c_str());
  for (const std::string& b : g.blocking) std::fprintf(out, "  blocked: %s\n", b.c_str());
  const auto open = m.alarms.unacknowledged();
  std::fprintf(out, "  open alarms: %zu (of %zu raised)\n", open.size(), m.alarms.all().size());
  for (const Alarm* a : open)
    std::fprintf(out, "    #%d %s: %s%s\n", a->id, alarm_severity_name(a->severity),
                 a->text.c_str(),
                 a->count > 1 ? (" (x" + std::to_string(a->count) + ")").c_str() : "");
  for (int i = 1; i <= 2; ++i)
    if (const CaptureOutcome* c = m.capture(i))
      std::fprintf(out, "  capture %d: at %.1f s, yaw %.1f deg, %zu cable(s)\n", i, c->t_s,
                   c->capture.pose.yaw_deg, c->analysis.cables.cables.size());
  if (m.cable_views)
    std::fprintf(out, "  cables across the rotation (%.1f deg): %zu matched, %zu hidden\n",
                 m.measured_rotation_deg, m.cable_views->matches.size(),
                 m.cable_views->hidden.size());
  if (m.site.row >= 0)
    std::fprintf(out, "  site: cell (%d, %d)%s%s\n", m.site.row, m.site.col,
                 m.site.recommended ? ", recommended" : ", chosen by the operator",
                 m.site.inside_largest_region ? "" : ", outside the largest traversable region");
  else
    std::fprintf(out, "  site: none chosen\n");
  const TrackSampleRecord* cell = nullptr;
  for (const TrackSampleRecord& s : m.track)
    if (s.detected && s.cell_row >= 0) cell = &s;
  if (cell)
    std::fprintf(out, "  robot cell: (%d, %d) at %.1f s\n", cell->cell_row, cell->cell_col,
                 cell->t_s);
  else
    std::fprintf(out, "  robot cell: unknown\n");
  if (!m.track.empty()) {
    const TrackSampleRecord& s = m.track.back();
    std::fprintf(out,
                 "  latest track sample (%zu so far): %.1f s, %s, range %.2f m, north %.2f m, "
                 "east %.2f m\n",
                 m.track.size(), s.t_s, s.detected ? "detected" : "not detected", s.range_m,
                 s.north_m, s.east_m);
  }
}

int run_replay(const ReplayOptions& o) {
  // Shown once the export (if any) is written: an error is then the only line.
  BufferedReport report;
  std::FILE* out = report.file();
  if (Status s = check_archive_to_read(o.db); !s) return fail_bad_input(s.error().message);
  auto reader = ArchiveReader::open(o.db);
  if (!reader) return fail_bad_input(reader.error().message);
  auto mission = load_recorded_mission(*reader, o.mission);
  if (!mission) return fail_bad_input(mission.error().message);
  const ReplayTimeline timeline(std::move(mission).value());
  const auto& a = timeline.mission();
  std::fprintf(out, "Mission %lld: %s (operator %s, scene %s, started %s)\n", (long long)a.id,
               a.info.name.c_str(), a.info.operator_name.c_str(), a.info.scene.c_str(),
               a.info.wall_time_utc.c_str());
  std::size_t samples = 0, telemetry = 0;
  for (const MissionEvent& e : a.events) {
    samples += std::holds_alternative<ev::TrackSample>(e.what);
    telemetry += std::holds_alternative<ev::Telemetry>(e.what);
  }
  std::fprintf(out,
               "Outcome: %s; %.1f s of mission time; %zu track samples, %zu telemetry samples\n",
               a.outcome.c_str(), timeline.duration_s(), samples, telemetry);
  if (!o.quiet_timeline) print_timeline(out, timeline);
  if (o.at_s > timeline.duration_s())
    std::fprintf(out, "(--at %.1f s is past the end of the records; showing the end)\n", o.at_s);
  print_state(out, timeline.model_at(o.at_s < 0 ? timeline.duration_s() : o.at_s));

  if (!o.export_dir.empty()) {
    auto written = export_report(timeline, o.export_dir);
    if (!written) return fail_bad_input(written.error().message);
    std::fprintf(out, "\nReport: %s (%zu files)\n", written->back().c_str(), written->size());
  }
  report.print_to(stdout);
  for (const std::string& d : timeline.problems())
    std::fprintf(stderr, "nadir-cli: replay: %s\n", d.c_str());
  return kExitOk;
}

const RegisterCommand kReplay{
    "replay", "Replay a recorded mission; print its timeline and state; export a report",
    [](CLI::App& sub) -> std::function<int()> {
      auto o = std::make_shared<ReplayOptions>();
      sub.add_option("--db", o->db, "mission archive")->required();
      sub.add_option("--mission", o->mission, "mission id (see nadir-cli missions)")
          ->required()
          ->check(integer_in(1, INT64_MAX));
      sub.add_option("--at", o->at_s, "mission time in seconds (default: the end)")
          ->check(finite_in(0, 1e9));
      sub.add_option("--export", o->export_dir, "write the report (index.html, PNG, CSV) here");
      sub.add_flag("--no-timeline", o->quiet_timeline, "do not print every event");
      return [o] { return run_replay(*o); };
    }};

}  // namespace
}  // namespace nadir::cli
