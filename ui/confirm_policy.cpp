// The rules behind the console's confirmations.
#include "ui/confirm_policy.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "mission/site_checks.h"
#include "ui/alarm_strip_model.h"

namespace nadir::ui {

bool primary_needs_hold(const MissionModel& m) {
  return m.state == MissionState::ChooseSite || m.state == MissionState::Track;
}

std::vector<std::string> finish_warnings(const MissionModel& m) {
  std::vector<std::string> out;
  if (m.robot_lost)
    out.push_back("ROBOT LOST: no marker since " + format_mission_time(m.robot_lost_since_s));
  else if (m.track.empty() || !m.track.back().detected)
    out.push_back("the robot's tag is not acquired");
  int warnings = 0;
  for (const Alarm* a : m.alarms.unacknowledged())
    warnings += a->severity == AlarmSeverity::Warning ? 1 : 0;
  if (warnings > 0)
    out.push_back(std::to_string(warnings) + " warning" + (warnings > 1 ? "s" : "") + " open");
  return out;
}

OverrideReview override_review(const MissionModel& m) {
  OverrideReview r;
  r.blocking = site_blockers(m);
  for (const Alarm* a : m.alarms.unacknowledged())
    if (a->severity != AlarmSeverity::Warning && !a->blocks_progress) r.cautions.push_back(a->text);
  if (!m.capture(1)) r.missing.push_back("view 1 (before the rotation) was not analysed");
  if (!m.capture(2)) r.missing.push_back("view 2 (after the rotation) was not analysed");
  if (m.capture(1) && m.capture(2) && !m.cable_views)
    r.missing.push_back("the cables of the two views were not compared");
  if (const CaptureOutcome* c = m.site_capture(); c && m.site.row >= 0) {
    const PlaneGrid& g = c->analysis.grid;
    const int i = m.site.row * g.cols + m.site.col;
    if (m.site.row < g.rows && m.site.col < g.cols && i < int(g.cells.size()) &&
        !g.cells[std::size_t(i)].valid)
      r.missing.push_back("the chosen cell has too few points for a plane (no terrain data)");
  }
  if (m.vehicle_t_s < 0) r.missing.push_back("no vehicle telemetry yet");
  return r;
}

bool is_blank(const std::string& text) {
  return std::all_of(text.begin(), text.end(),
                     [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; });
}

bool quit_needs_confirmation(const MissionModel& m, bool live) {
  return live && m.state != MissionState::Idle && !is_terminal(m.state);
}

}  // namespace nadir::ui
