// What the alarm strip shows, without a window: the open alarms in the order
// an operator must see them, the acknowledged history, and their labels.
#pragma once

#include <string>
#include <vector>

#include "mission/alarm_list.h"
#include "mission/mission_model.h"

namespace nadir::ui {

// Open (unacknowledged) alarms: warnings before cautions before advisories,
// newest (last raised) first within a severity. Nothing is dropped.
std::vector<const Alarm*> open_alarms(const AlarmList& alarms);
// Acknowledged alarms, most recently acknowledged first.
std::vector<const Alarm*> alarm_history(const AlarmList& alarms);
// The alarm the K key acknowledges: the oldest open one (-1 when none).
int oldest_open_alarm(const AlarmList& alarms);

// How many open alarms the strip has rows for; the rest are "+N more".
struct StripRows {
  int shown = 0, more = 0;
};
StripRows strip_rows(int open_count, int max_rows);

// "  [blocks the mission]" while a blocking alarm still blocks; after an
// override "  [overridden]"; nothing once the mission is past choosing the site.
std::string blocking_tag(const Alarm& alarm, const MissionModel& model);

// "12:07" (minutes:seconds of mission time); hours when needed ("1:02:03").
std::string format_mission_time(double t_s);
// "Hidden cable: ... x3" with the repeat count when above one.
std::string alarm_label(const Alarm& alarm);

}  // namespace nadir::ui
