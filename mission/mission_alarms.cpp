// The mission's alarms: raised and cleared as their conditions come and go,
// acknowledged, shelved and unshelved by the operator. Each an event.
#include <cstdio>

#include "mission/mission.h"

namespace nadir {

int Mission::raise_alarm(const std::string& key, AlarmSeverity severity, const std::string& text,
                         bool blocks) {
  const Alarm* open = model_.alarms.open_with_key(key);
  const int id = open ? open->id : model_.alarms.next_id();
  record(text,
         ev::AlarmRaised{id, key, severity, blocks, open != nullptr, open ? open->count + 1 : 1});
  return id;
}

void Mission::clear_alarm(const std::string& key, const std::string& why) {
  const Alarm* active = nullptr;
  for (const Alarm& a : model_.alarms.all())
    if (a.key == key && !a.cleared) active = &a;
  if (active) record(why, ev::AlarmCleared{active->id});
}

bool Mission::acknowledge(int alarm_id) {
  const Alarm* a = model_.alarms.find(alarm_id);
  if (!a || a->acknowledged) return false;
  record(model_.operator_name + " acknowledged: " + a->text,
         ev::AlarmAcknowledged{alarm_id, model_.operator_name});
  return true;
}

bool Mission::acknowledge_all() {
  bool any = false;
  for (const Alarm* a : model_.alarms.unacknowledged()) any |= acknowledge(a->id);
  return any;
}

bool Mission::shelve(int alarm_id, const std::string& reason, double duration_s) {
  const Alarm* a = model_.alarms.find(alarm_id);
  const bool blank = reason.find_first_not_of(" \t\r\n") == std::string::npos;
  // A blocking alarm must be read and acknowledged, not put aside.
  if (!a || blank || a->blocks_progress || !(duration_s > 0) || duration_s > config_.max_shelve_s)
    return false;
  char text[64];
  std::snprintf(text, sizeof text, " shelved for %.0f min: ", duration_s / 60);
  record(model_.operator_name + text + a->text + " (" + reason + ")",
         ev::AlarmShelved{alarm_id, model_.operator_name, reason, now_s() + duration_s});
  return true;
}

bool Mission::unshelve(int alarm_id) {
  const Alarm* a = model_.alarms.find(alarm_id);
  if (!a || !a->shelved) return false;
  record(model_.operator_name + " unshelved: " + a->text, ev::AlarmUnshelved{alarm_id});
  return true;
}

void Mission::unshelve_expired() {
  std::vector<int> expired;
  for (const Alarm& a : model_.alarms.all())
    if (a.shelved && a.shelved_until_t_s <= now_s()) expired.push_back(a.id);
  for (int id : expired)
    record("Shelving expired: " + model_.alarms.find(id)->text, ev::AlarmUnshelved{id});
}

}  // namespace nadir
