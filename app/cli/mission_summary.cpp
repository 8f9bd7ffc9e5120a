// The summary of a headless mission: printed at the end and written by --json.
#include "app/cli/mission_summary.h"

#include <cmath>
#include <cstdio>

#include "mission/alarm_keys.h"
#include "mission/robot_cell.h"

namespace nadir::cli {

// The scripted operator aborts at Choose site when no cell is safe: named
// as such, so an experiment tells it from other aborts.
std::string summary_outcome(const MissionModel& m) {
  const bool no_safe_site = m.outcome == "aborted" && m.site.row < 0 &&
                            m.alarms.active_with_key(alarm_key::kNoSite) != nullptr;
  return no_safe_site ? "no_safe_site" : m.outcome;
}

nlohmann::json summary_json(const Mission& mission, const std::string& archive) {
  const MissionModel& m = mission.model();
  nlohmann::json cables = nlohmann::json::array();
  for (int i = 1; i <= 2; ++i)
    cables.push_back(m.capture(i) ? int(m.capture(i)->analysis.cables.cables.size()) : 0);
  int hidden = 0, warnings = 0, detected = 0;
  double range_sum = 0, max_offset = 0;
  for (const Alarm& a : m.alarms.all()) {
    hidden += a.key.rfind("hidden-cable", 0) == 0;
    warnings += 1;
  }
  // Alarm annunciations (new alarms and repeats) while tracking: the figure
  // the alarm management is measured by (README, experiment-alarms).
  int tracking_alarms = 0;
  for (const MissionEvent& e : m.log)
    tracking_alarms +=
        e.state == MissionState::Track && std::holds_alternative<ev::AlarmRaised>(e.what);
  for (const TrackSampleRecord& s : m.track) {
    if (!s.detected) continue;
    ++detected;
    range_sum += s.range_m;
    max_offset = std::max(max_offset, std::hypot(s.north_m, s.east_m));
  }
  // Every view taken, the coverage plan's extra one included.
  nlohmann::json captures = nlohmann::json::array();
  for (int i : {1, 2, kExtraCaptureIndex})
    if (const CaptureOutcome* c = m.capture(i))
      captures.push_back({{"capture_index", i},
                          {"extra_view", i == kExtraCaptureIndex},
                          {"yaw_deg", c->capture.pose.yaw_deg},
                          {"cables", c->analysis.cables.cables.size()}});
  nlohmann::json coverage = nullptr;  // no orientation left unseen by the first two views
  if (m.coverage) {
    coverage = {{"capture_yaws_deg", m.coverage->capture_yaws_deg},
                {"blind_half_width_deg", m.coverage->blind_half_width_deg},
                {"uncovered_deg", m.coverage->uncovered_deg},
                {"extra_yaw_deg", m.coverage->extra_yaw_deg}};
  }
  nlohmann::json site = nullptr;
  if (m.site.row >= 0) {
    site = {{"row", m.site.row},
            {"col", m.site.col},
            {"clearance_m", m.site.clearance_m},
            {"recommended", m.site.recommended}};
    if (const CaptureOutcome* c = m.site_capture()) {
      const WorldPoint p = cell_world_position(*c, m.site.row, m.site.col);
      site["world_m"] = {p.east_m, p.north_m};  // x east, y north
    }
  }
  return {{"outcome", summary_outcome(m)},
          {"mission_id", mission.mission_id()},
          {"archive", archive},
          {"duration_s", m.t_s},
          {"site", site},
          {"cables_per_view", cables},
          {"captures", captures},
          {"coverage_gap", coverage},
          {"measured_rotation_deg", m.measured_rotation_deg},
          {"hidden_cable_warnings", hidden},
          {"alarms", warnings},
          {"alarms_raised_while_tracking", tracking_alarms},
          {"track",
           {{"samples", m.track.size()},
            {"detected", detected},
            {"detection_rate", m.track.empty() ? 0.0 : double(detected) / double(m.track.size())},
            {"mean_range_m", detected ? range_sum / detected : 0.0},
            {"max_offset_m", max_offset}}}};
}

void print_summary(const nlohmann::json& s) {
  std::fprintf(stderr, "\nMission %s (id %lld, %.1f s of mission time)\n",
               s["outcome"].get<std::string>().c_str(),
               (long long)s["mission_id"].get<std::int64_t>(), s["duration_s"].get<double>());
  if (!s["site"].is_null())
    std::fprintf(stderr, "  site: cell (%d, %d), clearance %.2f m%s\n", s["site"]["row"].get<int>(),
                 s["site"]["col"].get<int>(), s["site"]["clearance_m"].get<double>(),
                 s["site"]["recommended"].get<bool>() ? " (recommended)" : "");
  std::fprintf(stderr,
               "  cables: %d in view 1, %d in view 2 (measured image rotation %.1f deg); "
               "%d hidden-cable warning(s)\n",
               s["cables_per_view"][0].get<int>(), s["cables_per_view"][1].get<int>(),
               s["measured_rotation_deg"].get<double>(), s["hidden_cable_warnings"].get<int>());
  if (!s["coverage_gap"].is_null())
    std::fprintf(stderr, "  extra view at yaw %.1f deg (the first two left orientations unseen)\n",
                 s["coverage_gap"]["extra_yaw_deg"].get<double>());
  const auto& t = s["track"];
  std::fprintf(stderr,
               "  track: %zu samples, %.0f %% detected, mean range %.2f m, max offset %.2f m\n",
               t["samples"].get<std::size_t>(), 100 * t["detection_rate"].get<double>(),
               t["mean_range_m"].get<double>(), t["max_offset_m"].get<double>());
  std::fprintf(stderr, "  archive: %s\n", s["archive"].get<std::string>().c_str());
}

}  // namespace nadir::cli
