// Latching, counting, acknowledging, clearing and shelving alarms.
#include "mission/alarm_list.h"

#include <algorithm>

namespace nadir {

const char* alarm_severity_name(AlarmSeverity severity) {
  switch (severity) {
    case AlarmSeverity::Warning:
      return "warning";
    case AlarmSeverity::Caution:
      return "caution";
    case AlarmSeverity::Advisory:
      return "advisory";
  }
  return "caution";
}

AlarmList::Raised AlarmList::raise(const std::string& key, AlarmSeverity severity,
                                   const std::string& text, double t_s, bool blocks_progress) {
  for (Alarm& a : alarms_) {
    if (a.key != key || a.acknowledged) continue;
    ++a.count;
    a.last_raised_t_s = t_s;
    a.text = text;
    return {&a, true};
  }
  Alarm a;
  a.id = next_id_++;
  a.key = key;
  a.severity = severity;
  a.text = text;
  a.raised_t_s = a.last_raised_t_s = t_s;
  a.blocks_progress = blocks_progress;
  alarms_.push_back(a);
  return {&alarms_.back(), false};
}

bool AlarmList::acknowledge(int id, const std::string& who, double t_s) {
  for (Alarm& a : alarms_) {
    if (a.id != id || a.acknowledged) continue;
    a.acknowledged = true;
    a.acknowledged_by = who;
    a.acknowledged_t_s = t_s;
    return true;
  }
  return false;
}

const Alarm* AlarmList::find(int id) const {
  for (const Alarm& a : alarms_)
    if (a.id == id) return &a;
  return nullptr;
}

const Alarm* AlarmList::open_with_key(const std::string& key) const {
  for (const Alarm& a : alarms_)
    if (a.key == key && !a.acknowledged) return &a;
  return nullptr;
}

const Alarm* AlarmList::active_with_key(const std::string& key) const {
  for (auto a = alarms_.rbegin(); a != alarms_.rend(); ++a)
    if (a->key == key && !a->cleared) return &*a;
  return nullptr;
}

std::vector<const Alarm*> AlarmList::unacknowledged() const {
  std::vector<const Alarm*> open;
  for (const Alarm& a : alarms_)
    if (!a.acknowledged) open.push_back(&a);
  return open;
}

bool AlarmList::any_blocking() const {
  return std::any_of(alarms_.begin(), alarms_.end(),
                     [](const Alarm& a) { return a.blocks_progress && !a.acknowledged; });
}

bool AlarmList::clear(int id, double t_s) {
  for (Alarm& a : alarms_)
    if (a.id == id && !a.cleared) {
      a.cleared = true;
      a.cleared_t_s = t_s;
      return true;
    }
  return false;
}

bool AlarmList::shelve(int id, const std::string& who, const std::string& reason,
                       double until_t_s) {
  for (Alarm& a : alarms_)
    if (a.id == id) {
      a.shelved = true;
      a.shelved_by = who;
      a.shelved_reason = reason;
      a.shelved_until_t_s = until_t_s;
      return true;
    }
  return false;
}

bool AlarmList::unshelve(int id) {
  for (Alarm& a : alarms_)
    if (a.id == id && a.shelved) {
      a.shelved = false;
      return true;
    }
  return false;
}

void AlarmList::note_arrival(double t_s) { arrivals_t_s_.push_back(t_s); }

int AlarmList::arrivals_within(double t_s, double window_s) const {
  // Arrivals are in time order: count back from the newest.
  int n = 0;
  for (auto it = arrivals_t_s_.rbegin(); it != arrivals_t_s_.rend(); ++it) {
    if (*it <= t_s - window_s) break;
    if (*it <= t_s) ++n;
  }
  return n;
}

void AlarmList::restore(const Alarm& alarm) {
  for (Alarm& a : alarms_)
    if (a.id == alarm.id) {
      a = alarm;
      return;
    }
  alarms_.push_back(alarm);
  next_id_ = std::max(next_id_, alarm.id + 1);
}

}  // namespace nadir
