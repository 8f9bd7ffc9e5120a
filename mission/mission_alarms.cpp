// The mission's alarms: raised and cleared as their conditions come and go,
// acknowledged, shelved and unshelved by the operator. Each an event.
#include "mission/alarm_keys.h"
#include "mission/mission.h"
#include "mission/text_format.h"

namespace nadir {
namespace {

// Writes failing this long (a full disk, an I/O error, a lock held by
// another program) stop the mission: records that cannot be kept must not
// pile up behind a mission that carries on as if they were.
constexpr double kArchiveStopAfterS = 3.0;

}  // namespace

int Mission::raise_alarm(const std::string& key, AlarmSeverity severity, const std::string& text,
                         bool blocks) {
  const Alarm* open = model_.alarms.open_with_key(key);
  const int id = open ? open->id : model_.alarms.next_id();
  record(text,
         ev::AlarmRaised{id, key, severity, blocks, open != nullptr, open ? open->count + 1 : 1});
  return id;
}

void Mission::clear_alarm(const std::string& key, const std::string& why) {
  if (const Alarm* active = model_.alarms.active_with_key(key))
    record(why, ev::AlarmCleared{active->id});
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
  record(model_.operator_name + format(" shelved for %.0f min: ", duration_s / 60) + a->text +
             " (" + reason + ")",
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

// Raised the moment the archive's writes fail, cleared when they succeed
// again; past kArchiveStopAfterS the mission is aborted (the store keeps
// retrying what it holds).
void Mission::watch_archive() {
  const std::string error = store_.last_error();
  const bool active = model_.alarms.active_with_key(alarm_key::kArchiveFailing) != nullptr;
  if (error.empty()) {
    if (active) clear_alarm(alarm_key::kArchiveFailing, "Archive writes succeed again");
    return;
  }
  if (!active)
    raise_alarm(alarm_key::kArchiveFailing, AlarmSeverity::Warning,
                "Archive writes failing: " + error +
                    format(" (the mission stops after %.0f s of failures)", kArchiveStopAfterS));
  if (store_.write_failing_s() >= kArchiveStopAfterS)
    stop("Mission stopped: the archive cannot be written: " + error,
         "the archive cannot be written: " + error);
}

}  // namespace nadir
