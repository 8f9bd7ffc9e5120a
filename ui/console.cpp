// Key dispatch and the panel layout of one frame.
#include "ui/console.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include "ui/alarm_strip_model.h"
#include "ui/confirm_policy.h"
#include "ui/layout.h"

namespace nadir::ui {

Console::Console(MissionControl& mission, ConsoleSetup setup)
    : mission_(mission), setup_(std::move(setup)) {}

std::string Console::window_title() const {
  return std::string(setup_.replay ? "Nadir replay - " : "Nadir - ") +
         mission_state_name(mission_.model().state) + " - mission " +
         std::to_string(mission_.mission_id());
}

void Console::apply(Action a) {
  OrbitCamera& cam = scene_.cloud_view().camera();
  auto color = [&](CellColoring c) {
    settings_.coloring = c;
    settings_.planes = true;  // F1-F5 colour the planes: show them
  };
  switch (a) {
    case Action::Primary:
      mission_panel_.primary(mission_);
      break;
    case Action::AckOldest: {
      const int id = oldest_open_alarm(mission_.model().alarms);
      if (id >= 0) mission_.acknowledge(id);
      break;
    }
    case Action::AckAll:
      mission_.acknowledge_all();
      break;
    case Action::Resurvey:
      MissionPanel::resurvey(mission_);
      break;
    case Action::Help:
      settings_.help = !settings_.help;
      break;
    case Action::Close:
      settings_.help = false;
      settings_open_ = false;
      mission_panel_.close_dialogs();
      break;
    case Action::Quit:
      // A live mission that has started asks first (quit_dialog.h).
      if (quit_needs_confirmation(mission_.model(), mission_.live()))
        quit_dialog_.open();
      else
        quit_ = true;
      break;
    case Action::View2D:
      settings_.mode = SceneMode::Image2D;
      break;
    case Action::View3D:
      settings_.mode = SceneMode::Cloud3D;
      break;
    case Action::ViewBoth:
      settings_.mode = SceneMode::Both;
      break;
    case Action::CycleCapture:
      settings_.captures = CapturesShown((int(settings_.captures) + 1) % 4);
      break;
    case Action::TogglePlanes:
      settings_.planes = !settings_.planes;
      break;
    case Action::ToggleCables:
      settings_.cables = !settings_.cables;
      break;
    case Action::ColorSlope:
      color(CellColoring::Slope);
      break;
    case Action::ColorNeighbor:
      color(CellColoring::NeighborAngle);
      break;
    case Action::ColorAcceptable:
      color(CellColoring::Acceptability);
      break;
    case Action::ColorKurtosis:
      color(CellColoring::Kurtosis);
      break;
    case Action::ColorTraversable:
      color(CellColoring::Traversability);
      break;
    case Action::YawPlus:
      cam.rotate(5, 0);
      break;
    case Action::YawMinus:
      cam.rotate(-5, 0);
      break;
    case Action::PitchPlus:
      cam.rotate(0, 5);
      break;
    case Action::PitchMinus:
      cam.rotate(0, -5);
      break;
    case Action::RollPlus:
      cam.rotate(0, 0, 5);
      break;
    case Action::RollMinus:
      cam.rotate(0, 0, -5);
      break;
    case Action::ZoomIn:
      cam.zoom(0.9);
      break;
    case Action::ZoomOut:
      cam.zoom(1 / 0.9);
      break;
    case Action::ResetView:
      scene_.cloud_view().reset_view();
      break;
    case Action::Settings:
      settings_open_ = !settings_open_;
      break;
    case Action::PlayPause:
      if (setup_.replay) setup_.replay->set_playing(!setup_.replay->playing());
      break;
    case Action::PreviousEvent:
      if (setup_.replay) setup_.replay->previous_event();
      break;
    case Action::NextEvent:
      if (setup_.replay) setup_.replay->next_event();
      break;
  }
}

void Console::handle_keys(std::span<const KeyPress> keys) {
  const ImGuiIO& io = ImGui::GetIO();
  // A dialog or a text field (abort or override reason) owns the keyboard.
  if (io.WantTextInput || mission_panel_.dialog_open() || quit_dialog_.is_open()) {
    if (setup_.drive_robot && (drive_forward_ != 0 || drive_turn_ != 0)) {
      setup_.drive_robot(0, 0);  // a held arrow must not keep the robot going
      drive_forward_ = drive_turn_ = 0;
    }
    return;
  }
  for (const KeyPress& k : keys)
    if (const auto action = action_for_key(k.key, (k.mods & GLFW_MOD_CONTROL) != 0)) apply(*action);
  drive();
}

void Console::drive() {
  if (!setup_.drive_robot) return;
  double forward = 0, turn = 0;
  if (mission_.model().state == MissionState::Track) {
    forward =
        (ImGui::IsKeyDown(GLFW_KEY_UP) ? 0.3 : 0) - (ImGui::IsKeyDown(GLFW_KEY_DOWN) ? 0.3 : 0);
    turn = (ImGui::IsKeyDown(GLFW_KEY_RIGHT) ? 45 : 0) - (ImGui::IsKeyDown(GLFW_KEY_LEFT) ? 45 : 0);
  }
  // Only changes go to the simulator: the robot keeps the last command.
  if (forward != drive_forward_ || turn != drive_turn_) {
    setup_.drive_robot(forward, turn);
    drive_forward_ = forward;
    drive_turn_ = turn;
  }
}

PanelKeys Console::panel_keys(std::span<const KeyPress> keys) const {
  PanelKeys out;
  for (const KeyPress& k : keys) {
    const bool enter = k.key == GLFW_KEY_ENTER || k.key == GLFW_KEY_KP_ENTER;
    out.enter.pressed |= enter && !k.repeat;
    out.escape |= k.key == GLFW_KEY_ESCAPE && !k.repeat;
  }
  out.enter.down = ImGui::IsKeyDown(GLFW_KEY_ENTER) || ImGui::IsKeyDown(GLFW_KEY_KP_ENTER);
  return out;
}

void Console::frame(double now_s, std::span<const KeyPress> keys) {
  fps_.frame(now_s);
  if (setup_.replay && last_frame_s_ >= 0) setup_.replay->advance(now_s - last_frame_s_);
  last_frame_s_ = now_s;
  const PanelKeys pk = panel_keys(keys);
  // Esc closes a dialog even while its text field has the keyboard.
  if (pk.escape) mission_panel_.close_dialogs();
  handle_keys(keys);
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  Layout l = compute_layout(display.x, display.y, AlarmStrip::height(),
                            setup_.replay ? ReplayBar::kHeight : 0);
  Rect events = l.mission;
  if (setup_.replay) {
    // Replay: the events list under the (read-only) step list.
    l.mission.h = std::floor(l.mission.h * 0.5f);
    events.y += l.mission.h;
    events.h -= l.mission.h;
  }
  alarms_.draw(mission_, l.alarms, settings_);
  // The quit dialog is modal: Enter held there must not also fill the
  // panel's primary hold (finish) under it.
  PanelKeys panel_keys = pk;
  if (quit_dialog_.is_open()) panel_keys.enter = {};
  mission_panel_.draw(mission_, l.mission, panel_keys);
  vehicle_panel_.draw(mission_.model(), l.vehicle);
  scene_.draw(mission_, l.scene, settings_);
  tracking_.draw(mission_.model(), l.tracking);
  if (setup_.replay) {
    replay_events_.draw(*setup_.replay, events);
    replay_bar_.draw(*setup_.replay, setup_.archive_path, l.replay);
  }
  status_.draw(mission_, setup_.archive_path, fps_.fps(), l.status);
  settings_panel_.draw(mission_, &settings_open_, display.x, display.y);
  help_.draw(settings_.help, display.x, display.y);
  if (quit_dialog_.draw(mission_, pk)) quit_ = true;
}

}  // namespace nadir::ui
