// The console's look: font, colours of severities and step states, and the
// panel window helper every view uses.
#pragma once

#include <imgui.h>

#include "mission/alarm_list.h"
#include "ui/cell_colors.h"
#include "ui/layout.h"

namespace nadir::ui {

inline constexpr ImU32 kWarningRed = IM_COL32(220, 45, 45, 255);
inline constexpr ImU32 kCautionAmber = IM_COL32(255, 176, 0, 255);
inline constexpr ImU32 kAdvisoryWhite = IM_COL32(230, 230, 230, 255);
inline const ImVec4 kAmberText{1.0f, 0.69f, 0.0f, 1.0f};
inline const ImVec4 kRedText{1.0f, 0.35f, 0.35f, 1.0f};
inline const ImVec4 kGreenText{0.45f, 0.85f, 0.45f, 1.0f};
inline const ImVec4 kDimText{0.55f, 0.55f, 0.55f, 1.0f};

ImU32 severity_color(AlarmSeverity severity);
inline ImU32 im_color(Rgb c, int alpha = 255) { return IM_COL32(c.r, c.g, c.b, alpha); }

// Dark style and the DejaVu font when installed (ImGui's own font otherwise).
void apply_console_style(float font_size_px);

// A fixed panel at `r`; always pair with ImGui::End().
bool begin_panel(const char* name, const Rect& r, ImGuiWindowFlags extra = 0);

}  // namespace nadir::ui
