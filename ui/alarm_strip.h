// AlarmStrip: the always-visible band of alarms at the top. Open alarms in
// their severity colour until acknowledged (click, K, Ctrl+K); the
// acknowledged ones greyed in an expandable history.
#pragma once

#include "mission/mission_control.h"
#include "ui/layout.h"
#include "ui/view_settings.h"

namespace nadir::ui {

class AlarmStrip {
 public:
  // The height the strip needs now (it grows with open alarms).
  static float desired_height(const MissionModel& model, const ViewSettings& settings);
  void draw(MissionControl& mission, const Rect& r, ViewSettings& settings);
};

}  // namespace nadir::ui
