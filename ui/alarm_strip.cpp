// One row per open alarm: a severity bar, the text with its repeat count,
// the time raised; clicking the row acknowledges it.
#include "ui/alarm_strip.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "ui/alarm_strip_model.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

constexpr float kRowH = 24;
constexpr int kMaxRows = 5;  // then the strip scrolls

std::string severity_label(AlarmSeverity s) {
  std::string name = alarm_severity_name(s);
  for (char& ch : name) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return name;
}

}  // namespace

float AlarmStrip::desired_height(const MissionModel& m, const ViewSettings& s) {
  const int open = int(open_alarms(m.alarms).size());
  int rows = std::clamp(open, 1, kMaxRows);
  if (s.alarm_history) rows += std::min(int(alarm_history(m.alarms).size()), kMaxRows);
  return 34 + kRowH * float(rows);
}

void AlarmStrip::draw(MissionControl& mission, const Rect& r, ViewSettings& settings) {
  begin_panel("Alarms", r, ImGuiWindowFlags_NoTitleBar);
  const MissionModel& m = mission.model();
  const auto open = open_alarms(m.alarms);
  const auto history = alarm_history(m.alarms);
  ImGui::Text("ALARMS  %d open", int(open.size()));
  ImGui::SameLine();
  ImGui::TextColored(kDimText, "(click or K acknowledges the oldest, Ctrl+K all)");
  ImGui::SameLine(ImGui::GetWindowWidth() - 200);
  char label[64];
  std::snprintf(label, sizeof label, "%s history (%d)", settings.alarm_history ? "Hide" : "Show",
                int(history.size()));
  if (ImGui::SmallButton(label)) settings.alarm_history = !settings.alarm_history;

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float w = ImGui::GetContentRegionAvail().x;
  if (open.empty()) ImGui::TextColored(kGreenText, "No open alarms.");
  int acknowledge = -1;
  for (const Alarm* a : open) {
    ImGui::PushID(a->id);
    const ImVec2 p = ImGui::GetCursorScreenPos();
    const ImU32 color = severity_color(a->severity);
    // The whole row is the button: a latched alarm should be easy to hit.
    if (ImGui::InvisibleButton("ack", {w, kRowH - 2})) acknowledge = a->id;
    const bool hovered = ImGui::IsItemHovered();
    draw->AddRectFilled(p, {p.x + w, p.y + kRowH - 2},
                        a->severity == AlarmSeverity::Warning ? IM_COL32(110, 20, 20, 255)
                                                              : IM_COL32(95, 65, 0, 255));
    draw->AddRectFilled(p, {p.x + 8, p.y + kRowH - 2}, color);
    if (hovered) draw->AddRect(p, {p.x + w, p.y + kRowH - 2}, IM_COL32(255, 255, 255, 200));
    const std::string text = severity_label(a->severity) + "  " +
                             format_mission_time(a->raised_t_s) + "  " + alarm_label(*a) +
                             (a->blocks_progress ? "  [blocks the mission]" : "");
    draw->AddText({p.x + 16, p.y + 3}, IM_COL32(255, 255, 255, 255), text.c_str());
    if (hovered) ImGui::SetTooltip("Click to acknowledge (stored with your name and the time)");
    ImGui::PopID();
  }
  if (settings.alarm_history) {
    for (const Alarm* a : history) {
      ImGui::TextColored(
          kDimText, "ack %s by %s: %s  %s", format_mission_time(a->acknowledged_t_s).c_str(),
          a->acknowledged_by.c_str(), severity_label(a->severity).c_str(), alarm_label(*a).c_str());
    }
  }
  if (acknowledge >= 0) mission.acknowledge(acknowledge);
  ImGui::End();
}

}  // namespace nadir::ui
