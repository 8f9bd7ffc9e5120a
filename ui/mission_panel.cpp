// Draws the mission's guidance and its actions; every command goes to
// Mission, which checks it. The action area has a fixed height at the foot
// of the panel, so no button moves when the step changes.
#include "ui/mission_panel.h"

#include <imgui.h>

#include <cmath>

#include "mission/finish_checks.h"
#include "mission/site_checks.h"
#include "mission/step_guidance.h"
#include "ui/confirm_policy.h"
#include "ui/step_list.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

constexpr float kPrimaryH = 40, kSecondaryH = 28, kNoteLines = 2;

const char* spinner(double t_s) {
  static const char* frames[] = {"|", "/", "-", "\\"};
  return frames[int(std::fmod(t_s * 8, 4.0))];
}

// One line for the whole checklist where the panel is short (1024x700):
// the current step with its number, the instruction stays in view.
void draw_steps_compact(const MissionModel& m) {
  const auto steps = step_list(m);
  int done = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const StepItem& s = steps[i];
    done += s.status == StepStatus::Done ? 1 : 0;
    if (s.status != StepStatus::Current && s.status != StepStatus::Aborted) continue;
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const float h = ImGui::GetTextLineHeightWithSpacing();
    ImGui::GetWindowDrawList()->AddRectFilled(
        p, {p.x + ImGui::GetContentRegionAvail().x, p.y + h},
        s.status == StepStatus::Aborted ? IM_COL32(120, 30, 30, 255) : IM_COL32(40, 90, 160, 255),
        3);
    ImGui::Text("> step %d of %d: %s%s", int(i) + 1, int(steps.size()), s.label.c_str(),
                s.status == StepStatus::Aborted ? " (aborted)" : "");
    return;
  }
  ImGui::TextColored(kDimText, "%d of %d steps done", done, int(steps.size()));
}

void draw_steps(const MissionModel& m) {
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
}

// The held primary's label: what it does, in the operator's words.
std::string hold_label(const MissionModel& m, const StepGuidance& g) {
  if (m.state == MissionState::ChooseSite) return "accept site and lower  [Enter]";
  if (m.state == MissionState::Track) return "finish mission  [Enter]";
  return g.primary_label + "  [Enter]";
}

}  // namespace

bool MissionPanel::resurvey(MissionControl& mission) {
  const MissionModel& m = mission.model();
  return mission.resurvey(m.site.row >= 0 ? "a closer look at the selected cell"
                                          : "no safe site; a closer look at the place that came "
                                            "nearest");
}

// Whether R would re-survey now (the button is shown only then).
static bool can_resurvey(const MissionModel& m) {
  return m.state == MissionState::ChooseSite &&
         (m.site.row >= 0 ? !site_blockers(m).empty() : m.recommended_site.promising_row >= 0);
}

bool MissionPanel::primary(MissionControl& mission) {
  const MissionModel& m = mission.model();
  const StepGuidance g = step_guidance(m);
  if (g.primary_label.empty() || !g.primary_enabled) return false;
  if (primary_needs_hold(m)) {
    hold_hint_until_s_ = ImGui::GetTime() + 3;
    return false;
  }
  return mission.confirm();
}

// A held primary: at Track the hold was given with the finish concerns on
// screen, so it finishes despite them (recorded with them).
void MissionPanel::confirm_held(MissionControl& mission) {
  const MissionModel& m = mission.model();
  if (m.state == MissionState::Track && !finish_concerns(m).empty())
    mission.finish_despite_concerns();
  else
    mission.confirm();
}

void MissionPanel::draw(MissionControl& mission, const Rect& r, const PanelKeys& keys) {
  begin_panel("Mission", r);
  const float line = ImGui::GetTextLineHeightWithSpacing();
  const float spacing = ImGui::GetStyle().ItemSpacing.y;
  const float actions_h = mission.live() ? kNoteLines * line + kPrimaryH + 2 * kSecondaryH +
                                               4 * spacing + ImGui::GetStyle().WindowPadding.y
                                         : 2 * line;
  // The guidance scrolls in its own region; the actions stay where they are.
  ImGui::BeginChild("guidance", {0, -actions_h}, false);
  draw_guidance(mission);
  ImGui::EndChild();
  if (!mission.live()) {
    ImGui::TextColored(kDimText, "Replay: read-only, as the operator saw it.");
    ImGui::End();
    return;
  }
  draw_actions(mission, keys);
  draw_abort_dialog(mission, keys);
  draw_override_dialog(mission, keys);
  close_requested_ = false;
  ImGui::End();
}

void MissionPanel::draw_guidance(MissionControl& mission) {
  const MissionModel& m = mission.model();
  // The full checklist when it leaves room for a few lines of guidance.
  const float line = ImGui::GetTextLineHeightWithSpacing();
  if (ImGui::GetContentRegionAvail().y >= line * float(step_list(m).size() + 6))
    draw_steps(m);
  else
    draw_steps_compact(m);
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
}

void MissionPanel::draw_actions(MissionControl& mission, const PanelKeys& keys) {
  const MissionModel& m = mission.model();
  const StepGuidance g = step_guidance(m);
  const float w = ImGui::GetContentRegionAvail().x;
  const bool has_primary = !g.primary_label.empty();
  const bool hold = has_primary && primary_needs_hold(m);
  if (m.state != drawn_state_) primary_hold_ = HoldButton{};
  drawn_state_ = m.state;
  // The note lines: what the hold will do despite warnings, or how to confirm.
  const ImVec2 note_at = ImGui::GetCursorPos();
  ImGui::PushTextWrapPos(0);
  if (m.state == MissionState::Track) {
    const auto warnings = finish_warnings(m);
    std::string text;
    for (const std::string& s : warnings) text += (text.empty() ? "" : "; ") + s;
    if (!text.empty()) ImGui::TextColored(kAmberText, "Finish now? %s.", text.c_str());
  }
  if (hold && ImGui::GetTime() < hold_hint_until_s_)
    ImGui::TextColored(kAmberText, "Hold Enter or the button for 1 s to confirm.");
  ImGui::PopTextWrapPos();
  ImGui::SetCursorPos({note_at.x, note_at.y + kNoteLines * ImGui::GetTextLineHeightWithSpacing()});

  // 1. The primary action, always here (greyed when the step has none).
  if (hold) {
    if (primary_hold_.draw("primary", hold_label(m, g), {w, kPrimaryH}, IM_COL32(40, 150, 70, 255),
                           g.primary_enabled && !dialog_open(), keys.enter))
      confirm_held(mission);
  } else {
    ImGui::BeginDisabled(!has_primary || !g.primary_enabled);
    ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.16f, 0.45f, 0.22f, 1));
    const std::string label = has_primary ? g.primary_label + "  [Enter]" : "(no action now)";
    if (ImGui::Button(label.c_str(), {w, kPrimaryH})) mission.confirm();
    ImGui::PopStyleColor();
    ImGui::EndDisabled();
  }
  // 2. Override, only while a blocked site is chosen, beside the re-survey;
  // their place stays empty otherwise.
  const bool can_override = m.state == MissionState::ChooseSite && !g.blocking.empty() &&
                            m.site.row >= 0 && mission.live();
  const bool resurveyable = can_resurvey(m) && mission.live();
  const float half = (w - ImGui::GetStyle().ItemSpacing.x) / 2;
  if (can_override) {
    if (ImGui::Button("Override the checks with a reason...",
                      {resurveyable ? half : w, kSecondaryH}))
      open_override_ = true;
    if (resurveyable) ImGui::SameLine();
  }
  if (resurveyable) {
    if (ImGui::Button("Re-survey here  [R]", {can_override ? half : w, kSecondaryH}))
      resurvey(mission);
  }
  if (!can_override && !resurveyable) ImGui::Dummy({w, kSecondaryH});
  // 3. Abort, always at the foot of the panel.
  ImGui::BeginDisabled(is_terminal(m.state));
  ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.55f, 0.12f, 0.12f, 1));
  if (ImGui::Button("Abort mission...", {w, kSecondaryH})) open_abort_ = true;
  ImGui::PopStyleColor();
  ImGui::EndDisabled();
}

}  // namespace nadir::ui
