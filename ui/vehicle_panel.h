// VehiclePanel: altitude, yaw against the commanded yaw, attitude, tether
// length, the link and the cameras' status.
#pragma once

#include "mission/mission_model.h"
#include "ui/layout.h"

namespace nadir::ui {

class VehiclePanel {
 public:
  void draw(const MissionModel& model, const Rect& r);
};

}  // namespace nadir::ui
