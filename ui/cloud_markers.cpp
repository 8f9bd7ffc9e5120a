// The 3D view's markers, drawn with ImGui over the rendered image at the
// projected positions: the chosen site, the robot, the UAV (the capture
// camera at the cloud's origin), one label per cable, axes at the orbit
// target, and a legend of the colouring and the markers.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <optional>

#include "engine/analysis/site_overlay.h"
#include "ui/cell_colors.h"
#include "ui/cell_info.h"
#include "ui/cloud_view_3d.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

// Text on a dark box, readable over any colour.
void tag(ImDrawList* draw, ImVec2 at, ImU32 color, const char* text) {
  const ImVec2 size = ImGui::CalcTextSize(text);
  draw->AddRectFilled({at.x - 2, at.y - 1}, {at.x + size.x + 2, at.y + size.y + 1},
                      IM_COL32(0, 0, 0, 190), 2);
  draw->AddText(at, color, text);
}

const char* coloring_meaning(CellColoring c) {
  switch (c) {
    case CellColoring::Slope:
      return "slope: green flat .. red 2x the limit";
    case CellColoring::NeighborAngle:
      return "neighbour angle: green .. red 2x the limit";
    case CellColoring::Acceptability:
      return "green acceptable, red unacceptable";
    case CellColoring::Kurtosis:
      return "kurtosis: green 0 .. red 6";
    case CellColoring::Traversability:
      return "teal largest safe region, green ok, red not";
  }
  return "";
}

}  // namespace

void CloudView3D::draw_markers(const CaptureOutcome& c, int site_cell, int robot_cell, float x0,
                               float y0, float w, float h, const ViewSettings& s) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->PushClipRect({x0, y0}, {x0 + w, y0 + h}, true);
  const double aspect = double(w) / double(h);
  auto screen = [&](double x, double y, double z) -> std::optional<ImVec2> {
    const auto ndc = camera_.project(x, y, z, aspect);
    if (!(ndc[2] > -1 && ndc[2] < 1)) return std::nullopt;  // behind or beyond
    return ImVec2{x0 + float(ndc[0] + 1) / 2 * w, y0 + float(1 - ndc[1]) / 2 * h};
  };
  const PlaneGrid& g = c.analysis.grid;
  auto cell_marker = [&](int index, ImU32 color, const char* text) {
    if (index < 0 || std::size_t(index) >= g.cells.size()) return;
    const CellPlane& cell = g.cells[std::size_t(index)];
    if (const auto p = screen(cell.centroid_x_m, cell.centroid_y_m, cell.centroid_z_m)) {
      draw->AddCircle(*p, 9, color, 16, 3);
      tag(draw, {p->x + 11, p->y - 8}, color, text);
    }
  };
  cell_marker(site_cell, IM_COL32(255, 255, 255, 255), "SITE");
  cell_marker(robot_cell, im_color(kRobotCell), "ROBOT");
  // The UAV: the capture camera, at the cloud's origin.
  if (const auto p = screen(0, 0, 0)) {
    draw->AddTriangleFilled({p->x, p->y - 8}, {p->x - 7, p->y + 6}, {p->x + 7, p->y + 6},
                            kCautionAmber);
    tag(draw, {p->x + 10, p->y - 8}, kCautionAmber, "UAV (camera)");
  }
  if (s.cables) {
    int n = 0;
    for (const Cable& cable : c.analysis.cables.cables) {
      ++n;
      if (cable.pixels.empty()) continue;
      // The cable's middle pixel at the cloud point nearest it in the grid.
      const PixelRC& px = cable.pixels[cable.pixels.size() / 2];
      const int i = cell_at_pixel(g, px.row, px.col);
      if (i < 0) continue;
      const CellPlane& cell = g.cells[std::size_t(i)];
      char text[32];
      std::snprintf(text, sizeof text, "cable %d", n);
      if (const auto p = screen(cell.centroid_x_m, cell.centroid_y_m, cell.centroid_z_m))
        tag(draw, *p,
            im_color(rgb_from_bgr(cable.cls == CableClass::Primary
                                      ? overlay_colors::kPrimaryCable
                                      : overlay_colors::kSecondaryCable)),
            text);
    }
  }
  // Axes of the cloud frame at the orbit target, 0.3 m long.
  const double* t = camera_.target();
  const auto o = screen(t[0], t[1], t[2]);
  const struct {
    double dx, dy, dz;
    ImU32 color;
    const char* name;
  } axes[] = {{0.3, 0, 0, IM_COL32(230, 80, 80, 255), "x right"},
              {0, 0.3, 0, IM_COL32(80, 220, 80, 255), "y down"},
              {0, 0, 0.3, IM_COL32(90, 140, 255, 255), "z depth"}};
  if (o)
    for (const auto& a : axes)
      if (const auto e = screen(t[0] + a.dx, t[1] + a.dy, t[2] + a.dz)) {
        draw->AddLine(*o, *e, a.color, 2);
        draw->AddText({e->x + 2, e->y - 6}, a.color, a.name);
      }
  // The legend, bottom left.
  const float line = ImGui::GetTextLineHeight() + 2;
  float y = y0 + h - 4 * line - 6;
  tag(draw, {x0 + 6, y}, IM_COL32(230, 230, 230, 255), coloring_meaning(s.coloring));
  y += line;
  tag(draw, {x0 + 6, y}, IM_COL32(255, 80, 80, 255), "red / purple points: cables (P)");
  y += line;
  tag(draw, {x0 + 6, y}, im_color(kRobotCell), "blue cell: robot   white ring: site");
  y += line;
  tag(draw, {x0 + 6, y}, kCautionAmber, "triangle: UAV camera   drag: orbit, wheel: zoom");
  draw->PopClipRect();
}

}  // namespace nadir::ui
