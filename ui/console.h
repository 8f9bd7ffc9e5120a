// Console: the operator's screen for one mission — every view, the key
// dispatch and the view settings. The frame loop (app/console) calls
// frame() between ImGui::NewFrame and ImGui::Render; nothing here blocks.
#pragma once

#include <functional>
#include <span>
#include <string>

#include "mission/mission_control.h"
#include "replay/replay_player.h"
#include "ui/alarm_strip.h"
#include "ui/fps_counter.h"
#include "ui/help_overlay.h"
#include "ui/key_bindings.h"
#include "ui/mission_panel.h"
#include "ui/quit_dialog.h"
#include "ui/replay_bar.h"
#include "ui/replay_events.h"
#include "ui/scene_view.h"
#include "ui/settings_panel.h"
#include "ui/status_bar.h"
#include "ui/tracking_panel.h"
#include "ui/vehicle_panel.h"
#include "ui/view_settings.h"

namespace nadir::ui {

struct ConsoleSetup {
  std::string archive_path;
  // Drives the simulated robot (arrow keys); empty with real hardware.
  std::function<void(double forward_m_s, double turn_deg_s)> drive_robot;
  // Supervisor mode: the recorded mission the console shows (the same one
  // passed as MissionControl); null for a live mission.
  ReplayPlayer* replay = nullptr;
};

class Console {
 public:
  Console(MissionControl& mission, ConsoleSetup setup);

  // A key press (or repeat) as GLFW reported it. The frame loop collects
  // them in a key callback: ImGui 1.86 only keeps key state, and a press and
  // release within one frame (a quick tap, xdotool) would be lost.
  struct KeyPress {
    int key;
    int mods;             // GLFW_MOD_*
    bool repeat = false;  // a held key's auto-repeat, not a new press
  };
  // Keys, then every view. `now_s` is a monotonic time for the FPS.
  void frame(double now_s, std::span<const KeyPress> keys);
  bool quit_requested() const { return quit_; }
  // The window's close button: asks as Ctrl+Q does.
  void request_quit() { apply(Action::Quit); }
  // "Nadir - ChooseSite - mission 3": scripts find the window and its step by it.
  std::string window_title() const;
  // What a key does in the console (also for tests of the dispatch).
  void apply(Action action);
  const ViewSettings& settings() const { return settings_; }
  double fps() const { return fps_.fps(); }
  // Supervisor mode: the replay bar's "Mission list" was pressed.
  bool back_to_list_requested() const { return replay_bar_.back_requested(); }

 private:
  void handle_keys(std::span<const KeyPress> keys);
  PanelKeys panel_keys(std::span<const KeyPress> keys) const;
  void drive();

  MissionControl& mission_;
  ConsoleSetup setup_;
  ViewSettings settings_;
  FpsCounter fps_;
  double last_frame_s_ = -1;
  bool quit_ = false;
  double drive_forward_ = 0, drive_turn_ = 0;

  AlarmStrip alarms_;
  MissionPanel mission_panel_;
  QuitDialog quit_dialog_;
  VehiclePanel vehicle_panel_;
  SceneView scene_;
  TrackingPanel tracking_;
  HelpOverlay help_;
  StatusBar status_;
  ReplayBar replay_bar_;
  ReplayEvents replay_events_;
  SettingsPanel settings_panel_;
  bool settings_open_ = false;
};

}  // namespace nadir::ui
