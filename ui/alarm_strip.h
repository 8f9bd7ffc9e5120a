// AlarmStrip: the always-visible band of alarms at the top, of a fixed
// height (the views under it never move): a header that turns into a red
// "ROBOT LOST" banner while the marker is lost, then the open alarms by
// severity, newest first, in their colour until acknowledged (click, K,
// Ctrl+K), and "+N more" when they do not fit. The full list (open and
// acknowledged) opens in a window over the views.
#pragma once

#include "mission/mission_control.h"
#include "ui/layout.h"
#include "ui/view_settings.h"

namespace nadir::ui {

class AlarmStrip {
 public:
  static constexpr int kMaxRows = 3;  // alarm rows, the last one "+N more" when needed
  // The strip's height: the same with no alarm and with twenty.
  static float height();
  void draw(MissionControl& mission, const Rect& r, ViewSettings& settings);

 private:
  void draw_header(const MissionModel& m, ViewSettings& settings, float width);
  void draw_list_window(MissionControl& mission, const Rect& strip, ViewSettings& settings);
};

}  // namespace nadir::ui
