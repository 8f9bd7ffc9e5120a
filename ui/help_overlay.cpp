// The key table as a two-column list.
#include "ui/help_overlay.h"

#include <imgui.h>

#include "ui/key_bindings.h"

namespace nadir::ui {

void HelpOverlay::draw(bool& open, float display_w, float display_h) {
  if (!open) return;
  ImGui::SetNextWindowPos({display_w / 2, display_h / 2}, ImGuiCond_Always, {0.5f, 0.5f});
  ImGui::SetNextWindowBgAlpha(0.95f);
  if (ImGui::Begin("Keys (? or H closes)", &open,
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoMove)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      auto line = [](const char* keys, const char* effect) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(keys);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(effect);
      };
      for (const KeyBinding& b : key_bindings())
        if (*b.keys) line(b.keys, b.effect);
      for (const HelpLine& h : extra_help_lines()) line(h.keys, h.effect);
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace nadir::ui
