// Every key of the console in one table: the frame loop dispatches from it
// and the help overlay lists it, so the two cannot disagree. Keys follow the
// thesis' Table 5.1 where it still makes sense.
#pragma once

#include <optional>
#include <span>

namespace nadir::ui {

enum class Action {
  Primary,       // Enter: the step's one primary action
  AckOldest,     // K
  AckAll,        // Ctrl+K
  Help,          // ? or H
  Close,         // Esc: closes help and popups
  Quit,          // Ctrl+Q
  View2D,        // 2 (thesis: 2D image)
  View3D,        // 3 (thesis: 3D point cloud)
  ViewBoth,      // 5 (thesis: 3D points over the 2D image; here side by side)
  CycleCapture,  // V: capture 1, capture 2, both side by side
  TogglePlanes,  // B
  ToggleCables,  // P
  Resurvey,      // R: at Choose site, survey again over the selected cell
  ColorSlope,    // F1 .. F5
  ColorNeighbor,
  ColorAcceptable,
  ColorKurtosis,
  ColorTraversable,
  YawPlus,  // D / A
  YawMinus,
  PitchPlus,  // S / W
  PitchMinus,
  RollMinus,  // E / Q
  RollPlus,
  ZoomIn,         // Z
  ZoomOut,        // X
  ResetView,      // 0
  PlayPause,      // Space (replay)
  PreviousEvent,  // [ (replay)
  NextEvent,      // ] (replay)
  Settings,       // F10
};

struct KeyBinding {
  int key;    // GLFW_KEY_*
  bool ctrl;  // must Ctrl be held (other modifiers are ignored)
  Action action;
  const char* keys;  // as the help shows it; empty for a second key of the same line
  const char* effect;
};

std::span<const KeyBinding> key_bindings();

// The action of a key press (nullopt: not a console key).
std::optional<Action> action_for_key(int glfw_key, bool ctrl);

// Lines of the help overlay that have no single key: mouse and held keys.
struct HelpLine {
  const char* keys;
  const char* effect;
};
std::span<const HelpLine> extra_help_lines();

}  // namespace nadir::ui
