// Three columns under the alarm strip: mission and vehicle on the left, the
// scene in the middle, tracking on the right; the status bar at the bottom.
#include "ui/layout.h"

#include <algorithm>

namespace nadir::ui {

Layout compute_layout(float width, float height, float alarm_height, float replay_height) {
  Layout l;
  const float status_h = 26;
  const float top = std::min(alarm_height, height * 0.4f);
  const float replay_h = std::min(replay_height, height * 0.3f);
  const float body_h = std::max(0.0f, height - top - replay_h - status_h);
  float left_w = std::clamp(width * 0.22f, 260.0f, 380.0f);
  float right_w = std::clamp(width * 0.24f, 280.0f, 420.0f);
  // A narrow window: the side columns share it (the scene gets nothing).
  if (left_w + right_w > width) {
    const float k = width / (left_w + right_w);
    left_w *= k;
    right_w *= k;
  }
  const float mid_w = std::max(0.0f, width - left_w - right_w);
  const float mission_h = body_h * 0.62f;
  l.alarms = {0, 0, width, top};
  l.mission = {0, top, left_w, mission_h};
  l.vehicle = {0, top + mission_h, left_w, body_h - mission_h};
  l.scene = {left_w, top, mid_w, body_h};
  l.tracking = {left_w + mid_w, top, right_w, body_h};
  l.replay = {0, height - status_h - replay_h, width, replay_h};
  l.status = {0, height - status_h, width, status_h};
  return l;
}

}  // namespace nadir::ui
