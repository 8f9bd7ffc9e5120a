// The tracking numbers as the mission recorded them (TrackSampleRecord).
#include "ui/tracking_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "mission/robot_cell.h"
#include "ui/cell_colors.h"
#include "ui/style.h"
#include "ui/track_view_model.h"

namespace nadir::ui {

void TrackingPanel::draw(const MissionModel& m, const Rect& r) {
  begin_panel("Tracking", r);
  const float w = ImGui::GetContentRegionAvail().x;
  // The frame changes with every sample; upload only then.
  if (!m.nadir_frame.empty() &&
      (m.nadir_frame.data != frame_data_ || m.track.size() != frame_samples_)) {
    frame_.upload(m.nadir_frame);
    frame_data_ = m.nadir_frame.data;
    frame_samples_ = m.track.size();
  }
  if (!frame_.empty()) {
    const float h = w * float(frame_.height()) / float(frame_.width());
    ImGui::Image(frame_.imgui_id(), {w, h});
  } else {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kDimText, "Nadir camera: no frame yet (tracking starts after touch-down).");
    ImGui::PopTextWrapPos();
  }
  if (m.track.empty()) {
    draw_terrain_map(m, w);
    ImGui::End();
    return;
  }
  const TrackSampleRecord& s = m.track.back();
  if (s.detected)
    ImGui::TextColored(kGreenText, "Tag detected");
  else
    ImGui::TextColored(kAmberText, "Tag not detected");
  ImGui::SameLine();
  ImGui::Text("  rate %.0f %%  (%.1f Hz)", 100 * detection_rate(m.track, 5),
              sample_rate_hz(m.track, 5));
  ImGui::Text("Range %.2f m", s.range_m);
  ImGui::Text("Offset camera x %+.2f  y %+.2f m", s.offset_x_m, s.offset_y_m);
  ImGui::Text("Offset north %+.2f  east %+.2f m", s.north_m, s.east_m);

  const OffsetSeries series = recent_offsets(m.track, 20);
  if (!series.north_m.empty()) {
    const float plot_w = w - 60;
    ImGui::PlotLines("north", series.north_m.data(), int(series.north_m.size()), 0, nullptr, -1.0f,
                     1.0f, {plot_w, 44});
    ImGui::PlotLines("east", series.east_m.data(), int(series.east_m.size()), 0, nullptr, -1.0f,
                     1.0f, {plot_w, 44});
  }
  draw_arrow(s, 96);
  if (s.cell_row >= 0 && m.site_capture()) {
    const std::string unsafe =
        unsafe_moves_text(m.site_capture()->analysis, s.cell_row, s.cell_col);
    ImGui::PushTextWrapPos(0);
    if (!unsafe.empty())
      ImGui::TextColored(kRedText, "%s", unsafe.c_str());
    else
      ImGui::TextColored(kGreenText, "Every move from cell (%d, %d) is safe.", s.cell_row,
                         s.cell_col);
    ImGui::PopTextWrapPos();
  }
  draw_terrain_map(m, w);
  ImGui::End();
}

void TrackingPanel::draw_arrow(const TrackSampleRecord& s, float size) {
  // The centering command when the controller gave one, else the offset the
  // UAV must close (same direction, before the deadband).
  const bool has_command = s.command_north_m != 0 || s.command_east_m != 0;
  const double north = has_command ? s.command_north_m : s.north_m;
  const double east = has_command ? s.command_east_m : s.east_m;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy({size, size});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 c{p.x + size / 2, p.y + size / 2};
  const float radius = size / 2 - 4;
  draw->AddCircle(c, radius, IM_COL32(120, 120, 120, 255), 32);
  draw->AddText({c.x - 4, p.y}, IM_COL32(160, 160, 160, 255), "N");
  const double length = std::hypot(north, east);
  if (s.detected && length > 0.01) {
    const float k = float(std::min(1.0, length / 0.5)) * radius / float(length);
    const ImVec2 tip{c.x + float(east) * k, c.y - float(north) * k};
    draw->AddLine(c, tip, kCautionAmber, 3);
    draw->AddCircleFilled(tip, 5, kCautionAmber);
  } else {
    draw->AddCircleFilled(c, 4, IM_COL32(120, 200, 120, 255));
  }
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::TextUnformatted(has_command ? "Centering command" : "Offset to close");
  ImGui::Text("north %+.2f m", north);
  ImGui::Text("east  %+.2f m", east);
  if (!has_command) ImGui::TextColored(kDimText, "(no command: within deadband)");
  ImGui::EndGroup();
}

void TrackingPanel::draw_terrain_map(const MissionModel& m, float width) {
  const CaptureOutcome* c = m.site_capture();
  if (!c || c->analysis.grid.cells.empty()) return;
  const PlaneGrid& g = c->analysis.grid;
  ImGui::TextUnformatted("Terrain map (robot blue, site white)");
  const float cell = std::max(2.0f, std::floor(width / float(g.cols)));
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy({cell * float(g.cols), cell * float(g.rows)});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  int robot = -1;
  if (!m.track.empty() && m.track.back().cell_row >= 0)
    robot = m.track.back().cell_row * g.cols + m.track.back().cell_col;
  for (int row = 0; row < g.rows; ++row)
    for (int col = 0; col < g.cols; ++col) {
      const int i = row * g.cols + col;
      const Rgb color =
          i == robot ? kRobotCell : cell_color(c->analysis, i, CellColoring::Traversability);
      const ImVec2 a{p.x + float(col) * cell, p.y + float(row) * cell};
      draw->AddRectFilled(a, {a.x + cell - 1, a.y + cell - 1}, im_color(color));
    }
  if (m.site.row >= 0) {
    const ImVec2 a{p.x + float(m.site.col) * cell, p.y + float(m.site.row) * cell};
    draw->AddRect(a, {a.x + cell, a.y + cell}, IM_COL32(255, 255, 255, 255), 0, 0, 2);
  }
}

}  // namespace nadir::ui
