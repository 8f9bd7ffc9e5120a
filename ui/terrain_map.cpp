// The tracking panel's terrain map: the site's grid coloured by
// traversability, the site, the robot's cell, the path it drove and its
// heading from the tag (or, in archives without one, its course over the
// ground from its last cells).
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/cell_colors.h"
#include "ui/robot_direction.h"
#include "ui/style.h"
#include "ui/track_view_model.h"
#include "ui/tracking_panel.h"

namespace nadir::ui {

void TrackingPanel::draw_terrain_map(const MissionModel& m, float width, float height) {
  const CaptureOutcome* c = m.site_capture();
  if (!c || c->analysis.grid.cells.empty()) return;
  const PlaneGrid& g = c->analysis.grid;
  ImGui::TextUnformatted("Terrain map");
  // As large as the width and the height left allow, a caption under it.
  const float room = height - 2 * ImGui::GetTextLineHeightWithSpacing();
  const float cell =
      std::max(2.0f, std::floor(std::min(width / float(g.cols), room / float(g.rows))));
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy({cell * float(g.cols), cell * float(g.rows)});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const bool fix = !m.track.empty() && m.track.back().detected && !m.robot_lost;
  int robot = -1;
  if (fix && m.track.back().cell_row >= 0)
    robot = m.track.back().cell_row * g.cols + m.track.back().cell_col;
  for (int row = 0; row < g.rows; ++row)
    for (int col = 0; col < g.cols; ++col) {
      const int i = row * g.cols + col;
      const Rgb color =
          i == robot ? kRobotCell : cell_color(c->analysis, i, CellColoring::Traversability);
      const ImVec2 a{p.x + float(col) * cell, p.y + float(row) * cell};
      draw->AddRectFilled(a, {a.x + cell - 1, a.y + cell - 1}, im_color(color));
    }
  auto centre = [&](const GridCell& gc) {
    return ImVec2{p.x + (float(gc.col) + 0.5f) * cell, p.y + (float(gc.row) + 0.5f) * cell};
  };
  const std::vector<GridCell> path = robot_path(m.track);
  for (std::size_t i = 1; i < path.size(); ++i)
    draw->AddLine(centre(path[i - 1]), centre(path[i]), IM_COL32(120, 200, 255, 255), 2);
  if (m.site.row >= 0) {
    const ImVec2 a{p.x + float(m.site.col) * cell, p.y + float(m.site.row) * cell};
    draw->AddRect(a, {a.x + cell, a.y + cell}, IM_COL32(255, 255, 255, 255), 0, 0, 2);
  }
  if (fix && !path.empty())
    draw_robot_direction(draw, m, path, centre(path.back()), std::max(3 * cell, 14.0f));
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + width);
  ImGui::TextColored(kDimText, "colours as the scene's legend");
  ImGui::PopTextWrapPos();
}

}  // namespace nadir::ui
