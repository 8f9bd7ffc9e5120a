// The heading arrow (outlined, so it reads on every cell colour) or the
// course line.
#include "ui/robot_direction.h"

#include <cmath>

namespace nadir::ui {

void draw_robot_direction(ImDrawList* draw, const MissionModel& m,
                          const std::vector<GridCell>& path, ImVec2 from, float length_px) {
  const auto heading = heading_on_grid_deg(m);
  const auto course = course_on_grid_deg(path);
  const auto dir = heading ? heading : course;
  if (!dir || path.empty()) return;
  const float rad = float(*dir * M_PI / 180);
  const auto at = [&](float along, float across) {
    return ImVec2{from.x + std::sin(rad) * along + std::cos(rad) * across,
                  from.y - std::cos(rad) * along + std::sin(rad) * across};
  };
  const ImVec2 tip = at(length_px, 0);
  if (!heading) {
    draw->AddLine(from, tip, kCourseColor, 2);
    draw->AddCircleFilled(tip, 3, kCourseColor);
    return;
  }
  const float head = std::max(6.0f, 0.35f * length_px);
  const ImVec2 base = at(length_px - head, 0);
  const ImVec2 left = at(length_px - head, -0.6f * head), right = at(length_px - head, 0.6f * head);
  const ImU32 outline = IM_COL32(0, 0, 0, 255);
  draw->AddLine(from, base, outline, 5);
  draw->AddTriangleFilled(tip, left, right, outline);
  draw->AddLine(from, base, kHeadingColor, 3);
  draw->AddTriangleFilled(at(length_px - 1.5f, 0), at(length_px - head + 1, -0.6f * head + 1.5f),
                          at(length_px - head + 1, 0.6f * head - 1.5f), kHeadingColor);
}

}  // namespace nadir::ui
