// AlarmList: warnings as alarms, not log lines. Each alarm has a severity,
// stays latched until acknowledged, counts repeats instead of duplicating,
// and remembers who acknowledged it and when.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace nadir {

enum class AlarmSeverity { Warning, Caution, Advisory };  // red, amber, white
const char* alarm_severity_name(AlarmSeverity severity);

struct Alarm {
  int id = 0;
  std::string key;  // what it is about ("hidden-cable:1:0", "camera-lost"); repeats share it
  AlarmSeverity severity = AlarmSeverity::Caution;
  std::string text;
  double raised_t_s = 0;
  double last_raised_t_s = 0;
  int count = 1;  // how often it was raised while latched
  bool acknowledged = false;
  std::string acknowledged_by;
  double acknowledged_t_s = 0;
  // Whether the mission must not go on while it is unacknowledged.
  bool blocks_progress = false;
};

class AlarmList {
 public:
  struct Raised {
    const Alarm* alarm;
    bool repeat;  // an existing latched alarm counted up
  };
  // Raises or repeats (same key, not yet acknowledged) an alarm.
  Raised raise(const std::string& key, AlarmSeverity severity, const std::string& text, double t_s,
               bool blocks_progress = false);
  // Acknowledges; false if there is no such unacknowledged alarm.
  bool acknowledge(int id, const std::string& who, double t_s);

  const std::vector<Alarm>& all() const { return alarms_; }
  const Alarm* find(int id) const;
  // The unacknowledged alarm of this key (a new raise of the key repeats it).
  const Alarm* open_with_key(const std::string& key) const;
  // The id the next new alarm gets.
  int next_id() const { return next_id_; }
  std::vector<const Alarm*> unacknowledged() const;
  bool any_blocking() const;
  // Restores an alarm exactly as recorded (replay, resume).
  void restore(const Alarm& alarm);

 private:
  std::vector<Alarm> alarms_;
  int next_id_ = 1;
};

}  // namespace nadir
