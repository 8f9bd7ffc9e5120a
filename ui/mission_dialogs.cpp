// The Abort and Override dialogs of the mission panel. Both are modal, both
// close on Esc, and what they do is held to confirm. The override takes two
// steps: review the checks and give a reason, then hold to override and lower.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/confirm_policy.h"
#include "ui/mission_panel.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

constexpr const char* kAbortTitle = "Abort mission?";
constexpr const char* kOverrideTitle = "Override the site checks?";

void list(const char* heading, const std::vector<std::string>& items, const ImVec4& color) {
  if (items.empty()) return;
  ImGui::TextUnformatted(heading);
  for (const std::string& s : items) ImGui::TextColored(color, "  - %s", s.c_str());
}

}  // namespace

void MissionPanel::draw_abort_dialog(MissionControl& mission, const PanelKeys& keys) {
  if (open_abort_) {
    ImGui::OpenPopup(kAbortTitle);
    abort_reason_.clear();
    abort_hold_ = HoldButton{};
    open_abort_ = false;
  }
  abort_open_ = ImGui::BeginPopupModal(kAbortTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!abort_open_) return;
  ImGui::TextUnformatted("The robot stays where it is; the archive keeps every step.");
  ImGui::TextUnformatted("Reason (stored with the abort):");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::SetNextItemWidth(420);
  ImGui::InputText("##reason", &abort_reason_);
  if (abort_hold_.draw("abort", "abort the mission  [Enter]", {420, 36}, IM_COL32(200, 50, 50, 255),
                       true, keys.enter)) {
    mission.abort(is_blank(abort_reason_) ? "no reason given" : abort_reason_);
    ImGui::CloseCurrentPopup();
    abort_open_ = false;
  }
  if (ImGui::Button("Cancel [Esc]", {420, 0}) || close_requested_) {
    ImGui::CloseCurrentPopup();
    abort_open_ = false;
  }
  ImGui::EndPopup();
}

void MissionPanel::draw_override_review(const MissionModel& m) {
  const OverrideReview r = override_review(m);
  list("Blocking checks:", r.blocking, kRedText);
  list("Open cautions:", r.cautions, kAmberText);
  list("Missing data:", r.missing, kAmberText);
  if (r.cautions.empty()) ImGui::TextColored(kDimText, "No open cautions.");
  if (r.missing.empty()) ImGui::TextColored(kDimText, "No missing data.");
}

void MissionPanel::draw_override_dialog(MissionControl& mission, const PanelKeys& keys) {
  if (open_override_) {
    ImGui::OpenPopup(kOverrideTitle);
    override_reason_.clear();
    override_confirming_ = override_blank_tried_ = false;
    override_hold_ = HoldButton{};
    open_override_ = false;
  }
  override_open_ =
      ImGui::BeginPopupModal(kOverrideTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!override_open_) return;
  const MissionModel& m = mission.model();
  ImGui::Text("Site: cell (%d, %d)", m.site.row, m.site.col);
  draw_override_review(m);
  ImGui::Separator();
  bool close = close_requested_ || m.state != MissionState::ChooseSite;
  if (!override_confirming_) {
    // Step 1: the reason. Enter in the field goes to step 2, never further.
    ImGui::TextUnformatted("Reason (required, stored with the override):");
    // Enter leaves the field: a refused reason gives it the keyboard back.
    if (ImGui::IsWindowAppearing() || override_refocus_) ImGui::SetKeyboardFocusHere();
    override_refocus_ = false;
    ImGui::SetNextItemWidth(480);
    const bool entered =
        ImGui::InputText("##override", &override_reason_, ImGuiInputTextFlags_EnterReturnsTrue);
    if (ImGui::Button("Next: confirm the override", {480, 0}) || entered) {
      override_blank_tried_ = is_blank(override_reason_);
      override_confirming_ = !override_blank_tried_;
      override_refocus_ = override_blank_tried_;
    }
    if (override_blank_tried_ && is_blank(override_reason_))
      ImGui::TextColored(kRedText, "A reason is required (blank or spaces only is not one).");
  } else {
    // Step 2: hold to override and lower (a fresh Enter press is needed).
    ImGui::TextWrapped("Reason: %s", override_reason_.c_str());
    if (override_hold_.draw("override", "override and lower  [Enter]", {480, 36},
                            IM_COL32(200, 120, 30, 255), true, keys.enter)) {
      mission.override_site(override_reason_);
      close = true;
    }
    if (ImGui::Button("Back", {480, 0})) override_confirming_ = false;
  }
  if (ImGui::Button("Cancel [Esc]", {480, 0})) close = true;
  if (close) {
    ImGui::CloseCurrentPopup();
    override_open_ = false;
  }
  ImGui::EndPopup();
}

}  // namespace nadir::ui
