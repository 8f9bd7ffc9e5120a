// The hold timer and its button: a filled bar grows from the left while held.
#include "ui/hold_button.h"

#include <algorithm>

namespace nadir::ui {

bool HoldTimer::update(bool held, double now_s) {
  if (!held) {
    since_s_ = -1;
    fired_ = false;
    return false;
  }
  if (since_s_ < 0) since_s_ = now_s;
  if (fired_ || now_s - since_s_ < kHoldS) return false;
  fired_ = true;
  return true;
}

float HoldTimer::progress(double now_s) const {
  if (since_s_ < 0) return 0;
  return float(std::clamp((now_s - since_s_) / kHoldS, 0.0, 1.0));
}

bool HoldButton::draw(const char* id, const std::string& label, ImVec2 size, ImU32 color,
                      bool enabled, HeldKey key) {
  // A key press arms the key; its release (or a disabled button) disarms it.
  if (!enabled || !key.down) key_armed_ = false;
  if (enabled && key.pressed && key.down) key_armed_ = true;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
  ImGui::PushID(id);
  ImGui::InvisibleButton("hold", size);
  const bool mouse_held = enabled && ImGui::IsItemActive();
  const bool hovered = ImGui::IsItemHovered();
  ImGui::PopID();
  const double now = ImGui::GetTime();
  holding_ = mouse_held || key_armed_;
  const bool fired = timer_.update(holding_, now);

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 q{p.x + size.x, p.y + size.y};
  const ImU32 bg = enabled ? IM_COL32(45, 45, 50, 255) : IM_COL32(35, 35, 38, 255);
  draw->AddRectFilled(p, q, bg, 4);
  const float k = timer_.progress(now);
  if (k > 0) draw->AddRectFilled(p, {p.x + size.x * k, q.y}, color, 4);
  draw->AddRect(p, q, enabled ? color : IM_COL32(80, 80, 80, 255), 4, 0, hovered ? 3.0f : 2.0f);
  const std::string text = (enabled ? "HOLD: " : "") + label;
  const ImVec2 t = ImGui::CalcTextSize(text.c_str());
  draw->AddText({p.x + std::max(6.0f, (size.x - t.x) / 2), p.y + (size.y - t.y) / 2},
                enabled ? IM_COL32(255, 255, 255, 255) : IM_COL32(120, 120, 120, 255),
                text.c_str());
  if (hovered && enabled && !holding_)
    ImGui::SetTooltip("Hold the button (or the key) for %.0f s to confirm", HoldTimer::kHoldS);
  return fired;
}

}  // namespace nadir::ui
