// SettingsPanel: the analysis parameters (thesis defaults, with units),
// editable before the mission starts, saved to and loaded from a JSON file;
// and the operator's name. Opened with F10.
#pragma once

#include <string>

#include "engine/analysis/analysis_params.h"
#include "mission/mission_control.h"

namespace nadir::ui {

// $XDG_CONFIG_HOME/nadir/analysis.json, else $HOME/.config/nadir/analysis.json,
// else ./nadir-analysis.json. Pass the environment's values (null when unset).
std::string default_settings_path(const char* xdg_config_home, const char* home);

class SettingsPanel {
 public:
  void draw(MissionControl& mission, bool* open, float width, float height);

 private:
  void draw_parameters(bool editable);
  void draw_file(MissionControl& mission);

  bool loaded_ = false;  // edit_ holds the mission's parameters
  AnalysisParams edit_;
  std::string operator_;
  std::string path_;
  std::string status_;
};

}  // namespace nadir::ui
