// ReplayEvents: the recorded mission's events as a list beside the views;
// the event at the cursor highlighted and kept in view, a click seeks there.
#pragma once

#include "replay/replay_player.h"
#include "ui/layout.h"

namespace nadir::ui {

class ReplayEvents {
 public:
  void draw(ReplayPlayer& player, const Rect& r);

 private:
  std::size_t shown_current_ = std::size_t(-1);  // scroll only when it changes
};

// "00:41  state changed  Lowering the robot": how an event is named in the
// list and after [ / ].
std::string event_line(const MissionEvent& event);

}  // namespace nadir::ui
