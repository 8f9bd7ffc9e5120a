// Layout: where each view sits in the window. The console has fixed panels
// (ImGui 1.86 has no docking); they follow the window size.
#pragma once

namespace nadir::ui {

struct Rect {
  float x = 0, y = 0, w = 0, h = 0;
};

struct Layout {
  Rect alarms, mission, vehicle, scene, tracking, replay, status;
};

// alarm_height: the strip's current height (it grows when expanded);
// replay_height: the replay timeline above the status bar (0: none).
Layout compute_layout(float width, float height, float alarm_height, float replay_height = 0);

}  // namespace nadir::ui
