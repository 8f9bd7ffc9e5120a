// QuitDialog: Ctrl+Q (or closing the window) during a mission asks first;
// confirmed by a hold, the mission is ended before the console quits. The
// mission offers no "interrupted" ending to the console, so it is aborted
// with the reason "operator quit" (the archive's outcome: aborted).
#pragma once

#include "mission/mission_control.h"
#include "ui/mission_panel.h"

namespace nadir::ui {

inline constexpr const char* kOperatorQuitReason = "operator quit";

class QuitDialog {
 public:
  void open() { open_next_ = true; }
  bool is_open() const { return shown_ || open_next_; }
  // True on the frame the operator confirmed (the mission is then ended).
  bool draw(MissionControl& mission, const PanelKeys& keys);

 private:
  HoldButton hold_;
  bool open_next_ = false, shown_ = false;
};

}  // namespace nadir::ui
