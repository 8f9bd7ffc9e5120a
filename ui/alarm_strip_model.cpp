// Ordering and labels of the alarm strip.
#include "ui/alarm_strip_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nadir::ui {

std::vector<const Alarm*> open_alarms(const AlarmList& alarms) {
  std::vector<const Alarm*> open = alarms.unacknowledged();
  std::stable_sort(open.begin(), open.end(), [](const Alarm* a, const Alarm* b) {
    if (a->severity != b->severity) return int(a->severity) < int(b->severity);
    return a->last_raised_t_s > b->last_raised_t_s;
  });
  return open;
}

std::vector<const Alarm*> alarm_history(const AlarmList& alarms) {
  std::vector<const Alarm*> done;
  for (const Alarm& a : alarms.all())
    if (a.acknowledged) done.push_back(&a);
  std::stable_sort(done.begin(), done.end(), [](const Alarm* a, const Alarm* b) {
    return a->acknowledged_t_s > b->acknowledged_t_s;
  });
  return done;
}

int oldest_open_alarm(const AlarmList& alarms) {
  const Alarm* oldest = nullptr;
  for (const Alarm* a : alarms.unacknowledged())
    if (!oldest || a->raised_t_s < oldest->raised_t_s) oldest = a;
  return oldest ? oldest->id : -1;
}

StripRows strip_rows(int open_count, int max_rows) {
  if (open_count <= max_rows) return {open_count, 0};
  // The last row says how many more there are.
  return {max_rows - 1, open_count - (max_rows - 1)};
}

std::string blocking_tag(const Alarm& a, const MissionModel& m) {
  if (!a.blocks_progress) return "";
  if (m.site.overridden) return "  [overridden]";
  if (is_terminal(m.state) ||
      mission_step_number(m.state) > mission_step_number(MissionState::ChooseSite))
    return "";
  return "  [blocks the mission]";
}

std::string format_mission_time(double t_s) {
  const long total = std::lround(std::max(0.0, std::floor(t_s)));
  char text[32];
  if (total >= 3600)
    std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", total / 3600, total / 60 % 60, total % 60);
  else
    std::snprintf(text, sizeof text, "%02ld:%02ld", total / 60, total % 60);
  return text;
}

std::string alarm_label(const Alarm& alarm) {
  std::string label = alarm.text;
  // U+00D7 (multiplication sign) is in every font's Latin-1 range.
  if (alarm.count > 1) label += " \xC3\x97" + std::to_string(alarm.count);
  return label;
}

}  // namespace nadir::ui
