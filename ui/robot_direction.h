// Where the robot points, drawn the same on the scene's views and the
// terrain map: its heading from the tag as an arrow, or, where the archive
// has no heading (before schema 4), its course over the ground as a line.
#pragma once

#include <imgui.h>

#include <vector>

#include "mission/mission_model.h"
#include "ui/track_view_model.h"

namespace nadir::ui {

inline constexpr ImU32 kHeadingColor = IM_COL32(255, 210, 0, 255);   // the arrow
inline constexpr ImU32 kCourseColor = IM_COL32(255, 255, 255, 255);  // the line

// From `from` (the robot's cell centre on screen), `length_px` long.
void draw_robot_direction(ImDrawList* draw, const MissionModel& m,
                          const std::vector<GridCell>& path, ImVec2 from, float length_px);

}  // namespace nadir::ui
