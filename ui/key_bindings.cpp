// The key table. F1 colours by slope as in the thesis, so help is on ? and H.
#include "ui/key_bindings.h"

#include <GLFW/glfw3.h>

namespace nadir::ui {
namespace {

constexpr KeyBinding kBindings[] = {
    {GLFW_KEY_ENTER, false, Action::Primary, "Enter",
     "primary action of the step; to lower or finish, hold it 1 s"},
    {GLFW_KEY_KP_ENTER, false, Action::Primary, "", ""},
    {GLFW_KEY_K, false, Action::AckOldest, "K", "acknowledge the oldest open alarm"},
    {GLFW_KEY_K, true, Action::AckAll, "Ctrl+K", "acknowledge all open alarms"},
    {GLFW_KEY_R, false, Action::Resurvey, "R",
     "choose site: fly over the selected cell (or the refused place that came nearest) and "
     "survey again"},
    {GLFW_KEY_SLASH, false, Action::Help, "? or H", "this help"},
    {GLFW_KEY_H, false, Action::Help, "", ""},
    {GLFW_KEY_ESCAPE, false, Action::Close, "Esc", "close help or a dialog"},
    {GLFW_KEY_Q, true, Action::Quit, "Ctrl+Q", "quit (asks during a mission: it is aborted)"},
    {GLFW_KEY_2, false, Action::View2D, "2", "2D image with the analysis overlay"},
    {GLFW_KEY_3, false, Action::View3D, "3", "3D point cloud"},
    {GLFW_KEY_5, false, Action::ViewBoth, "5", "2D and 3D side by side"},
    {GLFW_KEY_V, false, Action::CycleCapture, "V",
     "show the terrain map (both views fused), view 1, view 2, or both views"},
    {GLFW_KEY_B, false, Action::TogglePlanes, "B", "best-fit planes on/off (3D)"},
    {GLFW_KEY_P, false, Action::ToggleCables, "P", "cables on/off (3D)"},
    {GLFW_KEY_F1, false, Action::ColorSlope, "F1", "colour planes by slope"},
    {GLFW_KEY_F2, false, Action::ColorNeighbor, "F2", "colour planes by neighbour angle"},
    {GLFW_KEY_F3, false, Action::ColorAcceptable, "F3", "colour planes by acceptability"},
    {GLFW_KEY_F4, false, Action::ColorKurtosis, "F4", "colour planes by kurtosis"},
    {GLFW_KEY_F5, false, Action::ColorTraversable, "F5", "colour planes by traversability"},
    {GLFW_KEY_D, false, Action::YawPlus, "D / A", "yaw the 3D view + / -"},
    {GLFW_KEY_A, false, Action::YawMinus, "", ""},
    {GLFW_KEY_S, false, Action::PitchPlus, "S / W", "pitch the 3D view + / -"},
    {GLFW_KEY_W, false, Action::PitchMinus, "", ""},
    {GLFW_KEY_Q, false, Action::RollPlus, "Q / E", "roll the 3D view + / -"},
    {GLFW_KEY_E, false, Action::RollMinus, "", ""},
    {GLFW_KEY_Z, false, Action::ZoomIn, "Z / X", "zoom the 3D view in / out"},
    {GLFW_KEY_X, false, Action::ZoomOut, "", ""},
    {GLFW_KEY_0, false, Action::ResetView, "0", "reset the 3D view"},
    {GLFW_KEY_SPACE, false, Action::PlayPause, "Space", "replay: play / pause"},
    {GLFW_KEY_LEFT_BRACKET, false, Action::PreviousEvent, "[ / ]", "replay: previous / next event"},
    {GLFW_KEY_RIGHT_BRACKET, false, Action::NextEvent, "", ""},
    {GLFW_KEY_F10, false, Action::Settings, "F10",
     "settings: analysis parameters (saved, loaded) and operator"},
};

constexpr HelpLine kExtra[] = {
    {"Up / Down (held)", "drive the robot forward / back along its heading, 0.3 m/s"},
    {"Left / Right (held)", "turn the robot on the spot, 45 deg/s (simulation, Track step)"},
    {"White arrow", "on the maps: the robot's course over the ground (from its track)"},
    {"Hold a button", "Lower, Override, Finish, Abort, Quit: hold 1 s (or hold Enter)"},
    {"Mouse over 2D", "cell numbers: slope, neighbour angle, points, area, safe moves"},
    {"Click in 2D", "choose that cell as the site (Choose site step)"},
    {"Left drag in 3D", "orbit"},
    {"Right drag in 3D", "pan"},
    {"Wheel in 3D", "zoom"},
    {"Click an alarm", "acknowledge it"},
    {"Click an event", "replay: go to it in the events list"},
    {"Drag the timeline", "replay: scrub to a moment"},
};

}  // namespace

std::span<const KeyBinding> key_bindings() { return kBindings; }
std::span<const HelpLine> extra_help_lines() { return kExtra; }

std::optional<Action> action_for_key(int key, bool ctrl) {
  for (const KeyBinding& b : kBindings)
    if (b.key == key && b.ctrl == ctrl) return b.action;
  return std::nullopt;
}

}  // namespace nadir::ui
