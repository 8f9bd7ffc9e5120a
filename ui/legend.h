// Legend: a row of colour swatches with their meaning under a view, wrapped
// to the view's width; each view lists the colours it draws.
#pragma once

#include <imgui.h>

#include <span>

namespace nadir::ui {

enum class Swatch { Filled, Outline, Line, Dashed };

struct LegendItem {
  ImU32 color;
  const char* label;
  Swatch swatch = Swatch::Filled;
};

// Draws the items from the cursor, wrapping at `width`.
void draw_legend(std::span<const LegendItem> items, float width);
// Its height at `width` (to reserve the space before drawing what it explains).
float legend_height(std::span<const LegendItem> items, float width);

// The colours of the 2D overlay (engine/analysis/site_overlay) and of the
// console's marks on it (the terrain map uses the same).
std::span<const LegendItem> overlay_legend();

}  // namespace nadir::ui
