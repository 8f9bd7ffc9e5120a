// MissionPanel: the checklist of steps, what to do now, what blocks, what
// comes next, and the actions in fixed places: the primary action on top,
// Override under it (only while choosing the site), Abort at the bottom.
// Lowering, overriding, finishing and aborting are held to confirm.
#pragma once

#include <string>

#include "mission/mission_control.h"
#include "ui/hold_button.h"
#include "ui/layout.h"

namespace nadir::ui {

// The keys the panel reads this frame (from the frame loop's key events).
struct PanelKeys {
  HeldKey enter;
  bool escape = false;
};

class MissionPanel {
 public:
  void draw(MissionControl& mission, const Rect& r, const PanelKeys& keys);
  // Enter tapped: the primary action when it needs no hold (start, retry,
  // re-command); for lowering or finishing only a reminder to hold.
  bool primary(MissionControl& mission);
  // R or the button at Choose site: survey again over the selected cell, or
  // with none, the refused place that came nearest. False when it does not apply.
  static bool resurvey(MissionControl& mission);
  // A dialog is open: keys belong to it.
  bool dialog_open() const { return abort_open_ || override_open_; }
  void close_dialogs() { close_requested_ = true; }

 private:
  static void confirm_held(MissionControl& mission);
  void draw_guidance(MissionControl& mission);
  void draw_actions(MissionControl& mission, const PanelKeys& keys);
  void draw_abort_dialog(MissionControl& mission, const PanelKeys& keys);
  void draw_override_dialog(MissionControl& mission, const PanelKeys& keys);
  void draw_override_review(const MissionModel& m);

  HoldButton primary_hold_, abort_hold_, override_hold_;
  MissionState drawn_state_ = MissionState::Idle;  // a new step starts a new hold
  bool abort_open_ = false, override_open_ = false;
  bool open_abort_ = false, open_override_ = false;  // open the popup this frame
  bool close_requested_ = false;                     // Esc: close the open popup
  bool override_confirming_ = false;                 // the override's second step
  bool override_blank_tried_ = false;                // "next" with a blank reason
  bool override_refocus_ = false;                    // give the reason field the keyboard
  double hold_hint_until_s_ = -1;                    // "hold to confirm" after a tap
  std::string abort_reason_, override_reason_;
};

}  // namespace nadir::ui
