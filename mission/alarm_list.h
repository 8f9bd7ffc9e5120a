// AlarmList: warnings as alarms, not log lines. Each alarm has a severity,
// stays latched until acknowledged, counts repeats instead of duplicating,
// and remembers who acknowledged it and when. As ISA-18.2 separates them, an
// alarm's condition (active or cleared) is apart from its acknowledgement,
// and an operator may shelve an alarm for a while, with a reason. The list
// also counts arrivals, for the flood flag (EEMUA 191: more than 10 in 10
// minutes is more than one operator can handle).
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
  // The condition went away (the robot is back on safe ground, the marker
  // is found again); a cleared alarm still waits for its acknowledgement.
  bool cleared = false;
  double cleared_t_s = 0;
  // Shelved: out of the operator's way until shelved_until_t_s (mission time).
  bool shelved = false;
  std::string shelved_by, shelved_reason;
  double shelved_until_t_s = 0;
};

// Flood: more than kFloodAlarms arrivals within kFloodWindowS.
inline constexpr int kFloodAlarms = 10;
inline constexpr double kFloodWindowS = 600;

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
  // The newest alarm of this key whose condition has not cleared,
  // acknowledged or not.
  const Alarm* active_with_key(const std::string& key) const;
  // The id the next new alarm gets.
  int next_id() const { return next_id_; }
  std::vector<const Alarm*> unacknowledged() const;
  bool any_blocking() const;
  // Restores an alarm exactly as recorded (replay, resume).
  void restore(const Alarm& alarm);
  // The condition cleared; false if there is no such active alarm.
  bool clear(int id, double t_s);
  bool shelve(int id, const std::string& who, const std::string& reason, double until_t_s);
  bool unshelve(int id);
  // An annunciation (a new alarm or a repeat), for the flood count.
  void note_arrival(double t_s);
  // Arrivals in (t_s - window_s, t_s].
  int arrivals_within(double t_s, double window_s) const;

 private:
  std::vector<Alarm> alarms_;
  std::vector<double> arrivals_t_s_;
  int next_id_ = 1;
};

}  // namespace nadir
