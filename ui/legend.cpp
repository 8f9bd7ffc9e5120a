// Swatches are text-high squares (or line marks) followed by their label.
#include "ui/legend.h"

#include <algorithm>

#include "engine/analysis/site_overlay.h"
#include "ui/cell_colors.h"
#include "ui/robot_direction.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

ImU32 overlay(const cv::Scalar& bgr) { return im_color(rgb_from_bgr(bgr)); }

constexpr float kSwatchW = 14, kGap = 14;

float item_width(const LegendItem& item) {
  return kSwatchW + 4 + ImGui::CalcTextSize(item.label).x + kGap;
}

// Calls at(x, y, item) for each item laid out from the origin; the height used.
template <class At>
float layout(std::span<const LegendItem> items, float width, At at) {
  const float line = ImGui::GetTextLineHeightWithSpacing();
  float x = 0, y = 0;
  for (const LegendItem& item : items) {
    const float w = item_width(item);
    if (x > 0 && x + w > width) {
      x = 0;
      y += line;
    }
    at(x, y, item);
    x += w;
  }
  return items.empty() ? 0 : y + line;
}

}  // namespace

float legend_height(std::span<const LegendItem> items, float width) {
  return layout(items, width, [](float, float, const LegendItem&) {});
}

void draw_legend(std::span<const LegendItem> items, float width) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float th = ImGui::GetTextLineHeight();
  const float h = layout(items, width, [&](float x, float y, const LegendItem& item) {
    const ImVec2 a{p.x + x, p.y + y + 2}, b{a.x + kSwatchW, a.y + th - 4};
    const float mid = (a.y + b.y) / 2;
    switch (item.swatch) {
      case Swatch::Filled:
        draw->AddRectFilled(a, b, item.color);
        break;
      case Swatch::Outline:
        draw->AddRect(a, b, item.color, 0, 0, 2);
        break;
      case Swatch::Line:
        draw->AddLine({a.x, mid}, {b.x, mid}, item.color, 3);
        break;
      case Swatch::Dashed:
        draw->AddLine({a.x, mid}, {a.x + 5, mid}, item.color, 3);
        draw->AddLine({a.x + 9, mid}, {b.x, mid}, item.color, 3);
        break;
    }
    draw->AddText({b.x + 4, p.y + y}, IM_COL32(200, 200, 200, 255), item.label);
  });
  ImGui::Dummy({width, h});
}

std::span<const LegendItem> overlay_legend() {
  static const LegendItem items[] = {
      {overlay(overlay_colors::kLargestRegion), "largest safe region"},
      {overlay(overlay_colors::kAcceptable), "acceptable"},
      {overlay(overlay_colors::kUnacceptable), "unacceptable"},
      {overlay(overlay_colors::kPrimaryCable), "cable / drop-off", Swatch::Line},
      {overlay(overlay_colors::kSecondaryCable), "further cable", Swatch::Line},
      {kCautionAmber, "cable hidden here", Swatch::Dashed},
      {IM_COL32(255, 255, 255, 255), "site", Swatch::Outline},
      {im_color(kRobotCell), "robot"},
      {IM_COL32(120, 200, 255, 255), "its path", Swatch::Line},
      {kHeadingColor, "its heading (tag)", Swatch::Line},
      {kCourseColor, "its course (no heading)", Swatch::Line},
      {im_color(kInvalidCell), "no data"},
  };
  return items;
}

}  // namespace nadir::ui
