// StatusBar: measured frames per second, the archive (path and write state),
// mission time and state, along the bottom of the window.
#pragma once

#include <string>

#include "mission/mission_control.h"
#include "ui/layout.h"

namespace nadir::ui {

class StatusBar {
 public:
  void draw(MissionControl& mission, const std::string& archive_path, double fps, const Rect& r);
};

}  // namespace nadir::ui
