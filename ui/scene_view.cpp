// The overlay image comes from the engine (draw_site_overlay, the same
// picture the report exports); the console adds what changes while the
// operator works: hovered cell, chosen site, robot, hidden-cable markers.
#include "ui/scene_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "engine/analysis/site_overlay.h"
#include "mission/fused_capture.h"
#include "ui/cable_marker.h"
#include "ui/cell_info.h"
#include "ui/legend.h"
#include "ui/robot_direction.h"
#include "ui/style.h"
#include "ui/track_view_model.h"

namespace nadir::ui {
namespace {

void dashed_line(ImDrawList* draw, ImVec2 a, ImVec2 b, ImU32 color, float thickness) {
  const float dx = b.x - a.x, dy = b.y - a.y;
  const float length = std::sqrt(dx * dx + dy * dy);
  if (length < 1) return;
  const float dash = 12, gap = 8;
  for (float t = 0; t < length; t += dash + gap) {
    const float t1 = std::min(length, t + dash);
    draw->AddLine({a.x + dx * t / length, a.y + dy * t / length},
                  {a.x + dx * t1 / length, a.y + dy * t1 / length}, color, thickness);
  }
}

// Text on a dark box: readable over any overlay colour.
void label(ImDrawList* draw, ImVec2 at, ImU32 color, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddRectFilled({at.x - 2, at.y - 1}, {at.x + size.x + 2, at.y + size.y + 1},
                      IM_COL32(0, 0, 0, 190), 2);
  draw->AddText(at, color, text);
}

// The robot's cell while its marker is seen (-1 without a fix: a lost robot
// is not drawn where it was last).
int robot_cell_index(const MissionModel& m, const PlaneGrid& g) {
  if (m.track.empty() || m.robot_lost || !m.track.back().detected) return -1;
  const TrackSampleRecord& s = m.track.back();
  if (s.cell_row < 0 || s.cell_col < 0 || s.cell_row >= g.rows || s.cell_col >= g.cols) return -1;
  return s.cell_row * g.cols + s.cell_col;
}

// The site's cell on the capture the site was chosen on (-1 elsewhere).
int site_cell_index(const MissionModel& m, const CaptureOutcome& c) {
  const PlaneGrid& g = c.analysis.grid;
  if (&c != m.site_capture() || m.site.row < 0 || m.site.row >= g.rows || m.site.col >= g.cols)
    return -1;
  return m.site.row * g.cols + m.site.col;
}

// The robot's cell (blue), the path it drove and where it points.
template <class ToScreen>
void draw_robot(ImDrawList* draw, const MissionModel& m, const PlaneGrid& g, ToScreen to_screen) {
  auto centre = [&](const GridCell& c) {
    const CellPlane& cell = g.cells[std::size_t(c.row * g.cols + c.col)];
    return to_screen((cell.col0 + cell.col1) / 2.0, (cell.row0 + cell.row1) / 2.0);
  };
  std::vector<GridCell> path = robot_path(m.track);
  std::erase_if(path, [&](const GridCell& c) { return c.row >= g.rows || c.col >= g.cols; });
  for (std::size_t i = 1; i < path.size(); ++i)
    draw->AddLine(centre(path[i - 1]), centre(path[i]), IM_COL32(120, 200, 255, 230), 2);
  const int robot = robot_cell_index(m, g);
  if (robot < 0) return;
  const CellPlane& cell = g.cells[std::size_t(robot)];
  draw->AddRectFilled(to_screen(cell.col0, cell.row0), to_screen(cell.col1, cell.row1),
                      im_color(kRobotCell, 200));
  if (!path.empty()) {
    const ImVec2 corner = to_screen(cell.col1, cell.row1), origin = to_screen(cell.col0, cell.row0);
    draw_robot_direction(draw, m, path, centre(path.back()),
                         2.5f * std::max(corner.x - origin.x, 8.0f));
  }
}

}  // namespace

void SceneView::draw(MissionControl& mission, const Rect& r, ViewSettings& s) {
  begin_panel("Scene", r);
  const MissionModel& m = mission.model();
  // Mode and capture selectors, for the mouse; keys 2/3/5 and V do the same.
  int mode = int(s.mode);
  ImGui::RadioButton("2D [2]", &mode, 0);
  ImGui::SameLine();
  ImGui::RadioButton("3D [3]", &mode, 1);
  ImGui::SameLine();
  ImGui::RadioButton("2D+3D [5]", &mode, 2);
  s.mode = SceneMode(mode);
  // The capture selectors beside the mode, or under it in a narrow window.
  if (ImGui::GetContentRegionAvail().x > 620) ImGui::SameLine(0, 30);
  int shown = int(s.captures);
  ImGui::RadioButton("map", &shown, 0);
  ImGui::SameLine();
  ImGui::RadioButton("view 1", &shown, 1);
  ImGui::SameLine();
  ImGui::RadioButton("view 2", &shown, 2);
  ImGui::SameLine();
  ImGui::RadioButton("both views [V]", &shown, 3);
  s.captures = CapturesShown(shown);

  const CaptureOutcome* c1 = m.capture(1);
  const CaptureOutcome* c2 = m.capture(2);
  if (!c1 && !c2) {
    ImGui::Spacing();
    const char* idle = m.state == MissionState::Reposition
                           ? "Re-surveying: the UAV flies to the new point, then captures the "
                             "terrain again (the earlier survey stays in the log, its cables "
                             "stay hazards)."
                           : "No capture yet: start the mission (Enter).";
    ImGui::TextWrapped("%s", m.busy.empty() ? idle : (m.busy + "...").c_str());
    ImGui::End();
    return;
  }
  // The single capture to show where only one fits: the chosen one, else
  // the map (the site's capture), else the latest.
  const CaptureOutcome* single = s.captures == CapturesShown::First    ? c1
                                 : s.captures == CapturesShown::Second ? c2
                                                                       : m.site_capture();
  if (!single) single = c2 ? c2 : c1;

  ImVec2 avail = ImGui::GetContentRegionAvail();
  const float gap = 8;
  // The overlay's legend under the 2D views (the 3D view draws its own).
  const float legend_h =
      s.mode == SceneMode::Cloud3D ? 0 : legend_height(overlay_legend(), avail.x);
  avail.y -= legend_h;
  if (s.mode == SceneMode::Cloud3D) {
    cloud_view_.draw(single, site_cell_index(m, *single),
                     robot_cell_index(m, single->analysis.grid), avail.x, avail.y, s);
  } else if (s.mode == SceneMode::Both) {
    const float half = (avail.x - gap) / 2;
    ImGui::BeginGroup();
    draw_capture(mission, *single, half, avail.y);
    ImGui::EndGroup();
    ImGui::SameLine(0, gap);
    cloud_view_.draw(single, site_cell_index(m, *single),
                     robot_cell_index(m, single->analysis.grid), half, avail.y, s);
  } else if (s.captures == CapturesShown::Both && c1 && c2) {
    // Side by side or one above the other, whichever shows them larger.
    const float aspect =
        float(std::max(1, c1->capture.cloud.width)) / float(std::max(1, c1->capture.cloud.height));
    const float caption = ImGui::GetTextLineHeightWithSpacing();
    const float side = std::min((avail.x - gap) / 2, (avail.y - caption) * aspect);
    const float stacked = std::min(avail.x, ((avail.y - gap) / 2 - caption) * aspect);
    if (side >= stacked) {
      const float half = (avail.x - gap) / 2;
      ImGui::BeginGroup();
      draw_capture(mission, *c1, half, avail.y);
      ImGui::EndGroup();
      ImGui::SameLine(0, gap);
      ImGui::BeginGroup();
      draw_capture(mission, *c2, half, avail.y);
      ImGui::EndGroup();
    } else {
      const float half = (avail.y - gap) / 2;
      draw_capture(mission, *c1, avail.x, half);
      draw_capture(mission, *c2, avail.x, half);
    }
  } else {
    draw_capture(mission, *single, avail.x, avail.y);
  }
  if (legend_h > 0) {
    ImGui::SetCursorPosY(ImGui::GetWindowContentRegionMax().y - legend_h);
    draw_legend(overlay_legend(), avail.x);
  }
  ImGui::End();
}

void SceneView::draw_capture(MissionControl& mission, const CaptureOutcome& c, float width,
                             float height) {
  const MissionModel& m = mission.model();
  const int view = c.capture_index;
  OverlayImage& image = images_[std::clamp(view, 1, 3) - 1];
  if (image.of != &c) {
    image.texture.upload(draw_site_overlay(c.capture.cloud, c.analysis));
    image.of = &c;
  }
  const PlaneGrid& g = c.analysis.grid;
  const int img_w = std::max(1, image.texture.width()), img_h = std::max(1, image.texture.height());

  // Caption above the image: which view, what it found.
  const bool is_site_view = &c == m.site_capture();
  const char* choose =
      is_site_view && m.state == MissionState::ChooseSite ? "  - click a cell to choose it" : "";
  if (view == kFusedCaptureIndex)
    ImGui::Text("Terrain map, views 1 and 2 fused: keeps clear of %d cable(s)%s",
                int(c.analysis.cable_grounds.size()), choose);
  else
    ImGui::Text("View %d %s: %d cable(s)%s", view,
                view == 1 ? "(before rotation)" : "(after rotation)",
                int(c.analysis.cables.cables.size()), choose);
  const float caption_h = ImGui::GetTextLineHeightWithSpacing();
  const float scale = std::min(width / float(img_w), (height - caption_h) / float(img_h));
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 size{float(img_w) * scale, float(img_h) * scale};
  ImGui::PushID(view);
  ImGui::InvisibleButton("image", size);
  const bool hovered = ImGui::IsItemHovered();
  const bool clicked = ImGui::IsItemClicked(ImGuiMouseButton_Left);
  ImGui::PopID();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddImage(image.texture.imgui_id(), p0, {p0.x + size.x, p0.y + size.y});
  auto to_screen = [&](double col, double row) {
    return ImVec2{p0.x + float(col) * scale, p0.y + float(row) * scale};
  };
  auto cell_rect = [&](int index, ImU32 color, float thickness, bool fill) {
    const CellPlane& cell = g.cells[std::size_t(index)];
    const ImVec2 a = to_screen(cell.col0, cell.row0), b = to_screen(cell.col1, cell.row1);
    if (fill)
      draw->AddRectFilled(a, b, color);
    else
      draw->AddRect(a, b, color, 0, 0, thickness);
  };

  // The chosen site (white) and the robot (blue) live on the site's view.
  if (is_site_view && m.site.row >= 0 && m.site.row < g.rows && m.site.col < g.cols)
    cell_rect(m.site.row * g.cols + m.site.col, IM_COL32(255, 255, 255, 255), 3, false);
  if (is_site_view) draw_robot(draw, m, g, to_screen);
  // Hidden cables: a dashed line where the other view saw one (the map
  // draws every cable of both views itself).
  if (m.cable_views && view != kFusedCaptureIndex) {
    for (const HiddenCableMarker& mk : hidden_cable_markers(m, view, img_w, img_h)) {
      const ImVec2 a = to_screen(mk.segment.col0, mk.segment.row0);
      const ImVec2 b = to_screen(mk.segment.col1, mk.segment.row1);
      dashed_line(draw, a, b, kCautionAmber, 3);
      // The label beside the line's middle, kept inside the image.
      const float text_w = ImGui::CalcTextSize(mk.label.c_str()).x;
      const ImVec2 mid{std::clamp((a.x + b.x) / 2 - text_w / 2, p0.x + 2,
                                  std::max(p0.x + 2, p0.x + size.x - text_w - 2)),
                       (a.y + b.y) / 2 + 8};
      label(draw, mid, kCautionAmber, mk.label.c_str());
    }
    for (const HiddenCable& h : m.cable_views->hidden)
      if (h.view == view)
        label(draw, {p0.x + 4, p0.y + size.y - ImGui::GetTextLineHeight() - 4}, kWarningRed,
              "cable seen in this view only (hidden in the other)");
  }
  // Hover: the cell's numbers; click: choose it (the mission checks it).
  if (hovered) {
    const ImVec2 mouse = ImGui::GetIO().MousePos;
    const double col = (mouse.x - p0.x) / scale, row = (mouse.y - p0.y) / scale;
    // Pixel centres are at integer coordinates; the screen's are at +0.5.
    const int index = cell_at_pixel(g, row - 0.5, col - 0.5);
    if (index >= 0) {
      cell_rect(index, IM_COL32(255, 255, 0, 255), 2, false);
      const CellPlane& cell = g.cells[std::size_t(index)];
      ImGui::BeginTooltip();
      for (const std::string& line : cell_info_lines(c.analysis, cell.row, cell.col))
        ImGui::TextUnformatted(line.c_str());
      // A cell without data is no site: the tooltip does not offer it.
      const bool choosable = is_site_view && m.state == MissionState::ChooseSite && cell.valid;
      if (choosable)
        ImGui::TextColored(kGreenText, "click: choose as the site");
      else if (is_site_view && m.state == MissionState::ChooseSite)
        ImGui::TextColored(kDimText, "no terrain data here: not a site");
      ImGui::EndTooltip();
      if (clicked && choosable) mission.choose_cell(cell.row, cell.col);
    }
  }
}

}  // namespace nadir::ui
