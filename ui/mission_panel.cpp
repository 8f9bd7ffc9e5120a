// Draws the mission's guidance; every command goes to Mission, which checks it.
#include "ui/mission_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cmath>

#include "mission/site_checks.h"
#include "mission/step_guidance.h"
#include "ui/step_list.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

const char* spinner(double t_s) {
  static const char* frames[] = {"|", "/", "-", "\\"};
  return frames[int(std::fmod(t_s * 8, 4.0))];
}

}  // namespace

bool MissionPanel::primary(MissionControl& mission) {
  const StepGuidance g = step_guidance(mission.model());
  return !g.primary_label.empty() && g.primary_enabled && mission.confirm();
}

void MissionPanel::close_dialogs() { abort_open_ = override_open_ = false; }

void MissionPanel::draw(MissionControl& mission, const Rect& r) {
  begin_panel("Mission", r);
  const MissionModel& m = mission.model();
  for (const StepItem& s : step_list(m)) {
    switch (s.status) {
      case StepStatus::Done:
        ImGui::TextColored(kDimText, "  [x] %s", s.label.c_str());
        break;
      case StepStatus::Pending:
        ImGui::TextColored(kDimText, "  [ ] %s", s.label.c_str());
        break;
      case StepStatus::Aborted:
        ImGui::TextColored(kRedText, "> [!] %s (aborted)", s.label.c_str());
        break;
      case StepStatus::Current: {
        // A filled bar behind the current step: it must stand out at a glance.
        const ImVec2 p = ImGui::GetCursorScreenPos();
        const float h = ImGui::GetTextLineHeightWithSpacing();
        ImGui::GetWindowDrawList()->AddRectFilled(
            p, {p.x + ImGui::GetContentRegionAvail().x, p.y + h}, IM_COL32(40, 90, 160, 255), 3);
        ImGui::Text("> [-] %s", s.label.c_str());
        break;
      }
    }
  }
  ImGui::Separator();
  const StepGuidance g =
      step_guidance(m, mission.live() ? GuidanceMode::Live : GuidanceMode::Replay);
  ImGui::TextUnformatted(g.title.c_str());
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(g.instruction.c_str());
  if (!m.busy.empty())
    ImGui::TextColored(kAmberText, "%s %s...", spinner(ImGui::GetTime()), m.busy.c_str());
  for (const std::string& b : g.blocking) ImGui::TextColored(kAmberText, "Blocked: %s", b.c_str());
  if (!g.next.empty()) ImGui::TextColored(kDimText, "next: %s", g.next.c_str());
  ImGui::PopTextWrapPos();
  ImGui::Spacing();

  if (!mission.live()) {
    ImGui::TextColored(kDimText, "Replay: read-only, as the operator saw it.");
    ImGui::End();
    return;
  }
  const float w = ImGui::GetContentRegionAvail().x;
  if (!g.primary_label.empty()) {
    ImGui::BeginDisabled(!g.primary_enabled);
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.16f, 0.45f, 0.22f, 1));
    if (ImGui::Button((g.primary_label + "  [Enter]").c_str(), {w, 38})) mission.confirm();
    ImGui::PopStyleColor();
    ImGui::EndDisabled();
  }
  if (m.state == MissionState::ChooseSite && !g.blocking.empty() && m.site.row >= 0) {
    if (ImGui::Button("Override with a reason...", {w, 0})) open_override_ = true;
  }
  if (!is_terminal(m.state)) {
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.55f, 0.12f, 0.12f, 1));
    if (ImGui::Button("Abort mission...", {w, 0})) open_abort_ = true;
    ImGui::PopStyleColor();
  }
  draw_dialogs(mission);
  ImGui::End();
}

void MissionPanel::draw_dialogs(MissionControl& mission) {
  if (open_abort_) {
    ImGui::OpenPopup("Abort mission?");
    abort_reason_.clear();
    open_abort_ = false;
  }
  if (open_override_) {
    ImGui::OpenPopup("Override the site checks?");
    override_reason_.clear();
    open_override_ = false;
  }
  abort_open_ =
      ImGui::BeginPopupModal("Abort mission?", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (abort_open_) {
    ImGui::TextUnformatted("The robot stays where it is; the archive keeps every step.");
    ImGui::TextUnformatted("Reason (stored with the abort):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool entered =
        ImGui::InputText("##reason", &abort_reason_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Abort mission") || (entered && !abort_reason_.empty())) {
      mission.abort(abort_reason_.empty() ? "no reason given" : abort_reason_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  override_open_ = ImGui::BeginPopupModal("Override the site checks?", nullptr,
                                          ImGuiWindowFlags_AlwaysAutoResize);
  if (override_open_) {
    for (const std::string& b : site_blockers(mission.model()))
      ImGui::TextColored(kAmberText, "- %s", b.c_str());
    ImGui::TextUnformatted("Reason (required, stored with the override):");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    const bool entered =
        ImGui::InputText("##override", &override_reason_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::BeginDisabled(override_reason_.empty());
    if (ImGui::Button("Override and lower") || (entered && !override_reason_.empty())) {
      mission.override_site(override_reason_);
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndDisabled();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
      ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace nadir::ui
