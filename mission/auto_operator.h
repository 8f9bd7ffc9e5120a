// AutoOperator: a scripted operator for headless runs and end-to-end tests.
// It starts the mission, reads each alarm for a moment before acknowledging
// it, accepts the recommended site, drives the robot along a scripted path
// while tracking, and finishes.
#pragma once

#include <functional>
#include <vector>

#include "mission/mission.h"

namespace nadir {

struct DriveSegment {
  double forward_m_s = 0;
  double turn_deg_s = 0;  // positive turns right
  double duration_s = 0;
};

struct AutoOperatorScript {
  double read_alarm_s = 2.0;  // an alarm is acknowledged this long after it was raised
  double track_duration_s = 12;
  // When no site passes: re-survey over the place that came nearest, up to
  // this many times, before giving up (0: give up at once, outcome no_safe_site).
  int max_resurveys = 0;
  std::vector<DriveSegment> path = {{0.15, 0, 3}, {0.0, 30, 3}, {0.15, 0, 3}, {0, 0, 3}};
};

class AutoOperator {
 public:
  using Drive = std::function<void(double forward_m_s, double turn_deg_s)>;
  AutoOperator(Mission& mission, Drive drive, AutoOperatorScript script = {});
  // One look at the mission after its update(): act if something is due.
  void act();

 private:
  void acknowledge_read_alarms();
  void drive_along_path();

  Mission& mission_;
  Drive drive_;
  AutoOperatorScript script_;
  double track_started_s_ = -1;
};

}  // namespace nadir
