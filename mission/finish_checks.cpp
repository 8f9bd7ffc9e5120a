// The facts an operator finishing the mission must see and decide against.
#include "mission/finish_checks.h"

#include <cstdio>

#include "mission/alarm_keys.h"

namespace nadir {

std::vector<std::string> finish_concerns(const MissionModel& m) {
  std::vector<std::string> concerns;
  const bool acquired = !m.track.empty() && m.track.back().detected && !m.robot_lost;
  if (!acquired) {
    char text[120];
    if (m.last_fix)
      std::snprintf(text, sizeof text, "the robot's tag is not acquired (last fix %.1f s ago)",
                    m.t_s - m.last_fix->t_s);
    else
      std::snprintf(text, sizeof text, "the robot's tag has not been acquired");
    concerns.push_back(text);
  }
  for (const Alarm& a : m.alarms.all()) {
    if (a.severity != AlarmSeverity::Warning) continue;
    const bool active = alarm_key::condition_watched(a.key) && !a.cleared;
    if (a.acknowledged && !active) continue;
    concerns.push_back(std::string(active ? "warning active: " : "warning not acknowledged: ") +
                       a.text);
  }
  return concerns;
}

}  // namespace nadir
