// VehiclePanel: altitude, yaw against the commanded yaw, attitude, tether
// length, the robot, the link and the cameras' status, and how old the
// latest telemetry is.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"
#include "ui/layout.h"

namespace nadir::ui {

// The panel's rows as text, exactly as drawn ("Tether out", "2.27 m").
std::vector<std::pair<std::string, std::string>> vehicle_rows(const MissionModel& model);

class VehiclePanel {
 public:
  // With the environment variable NADIR_PANEL_TRACE set to a file, every
  // change of the drawn values is appended there with the model's time (the
  // GUI tests compare what the live console and its replay showed).
  VehiclePanel();
  void draw(const MissionModel& model, const Rect& r);

 private:
  std::string trace_path_;
  std::string last_traced_;
};

}  // namespace nadir::ui
