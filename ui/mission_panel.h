// MissionPanel: the checklist of steps, what to do now, what blocks, what
// comes next, the one primary action (Enter), Override and Abort dialogs.
#pragma once

#include <string>

#include "mission/mission_control.h"
#include "ui/layout.h"

namespace nadir::ui {

class MissionPanel {
 public:
  void draw(MissionControl& mission, const Rect& r);
  // Enter: the primary action when the step offers one (false otherwise).
  static bool primary(MissionControl& mission);
  // A dialog with a text field is open: keys belong to it.
  bool dialog_open() const { return abort_open_ || override_open_; }
  void close_dialogs();

 private:
  void draw_dialogs(MissionControl& mission);

  bool abort_open_ = false, override_open_ = false;
  bool open_abort_ = false, open_override_ = false;  // open the popup this frame
  std::string abort_reason_, override_reason_;
};

}  // namespace nadir::ui
