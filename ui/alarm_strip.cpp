// The header (or the lost-robot banner), one row per shown open alarm (a
// severity bar, the time raised, the text with its repeat count; a click
// acknowledges it) and the "+N more" row that opens the full list.
#include "ui/alarm_strip.h"

#include <imgui.h>

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "ui/alarm_strip_model.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

constexpr float kHeaderH = 26, kRowH = 24;

std::string severity_label(AlarmSeverity s) {
  std::string name = alarm_severity_name(s);
  for (char& ch : name) ch = char(std::toupper(static_cast<unsigned char>(ch)));
  return name;
}

// One alarm as a full-width button; true when clicked (acknowledge it).
bool alarm_row(const Alarm& a, const MissionModel& m, float w) {
  ImGui::PushID(a.id);
  const ImVec2 p = ImGui::GetCursorScreenPos();
  // The whole row is the button: a latched alarm should be easy to hit.
  const bool clicked = ImGui::InvisibleButton("ack", {w, kRowH - 2});
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p, {p.x + w, p.y + kRowH - 2},
                      a.severity == AlarmSeverity::Warning   ? IM_COL32(110, 20, 20, 255)
                      : a.severity == AlarmSeverity::Caution ? IM_COL32(95, 65, 0, 255)
                                                             : IM_COL32(60, 60, 66, 255));
  draw->AddRectFilled(p, {p.x + 8, p.y + kRowH - 2}, severity_color(a.severity));
  if (hovered) draw->AddRect(p, {p.x + w, p.y + kRowH - 2}, IM_COL32(255, 255, 255, 200));
  const std::string text = severity_label(a.severity) + "  " +
                           format_mission_time(a.last_raised_t_s) + "  " + alarm_label(a) +
                           blocking_tag(a, m);
  draw->PushClipRect(p, {p.x + w, p.y + kRowH}, true);
  draw->AddText({p.x + 16, p.y + 3}, IM_COL32(255, 255, 255, 255), text.c_str());
  draw->PopClipRect();
  if (hovered)
    ImGui::SetTooltip("%s\nClick to acknowledge (stored with your name and the time)",
                      alarm_label(a).c_str());
  ImGui::PopID();
  return clicked;
}

}  // namespace

float AlarmStrip::height() { return 16 + kHeaderH + kRowH * float(kMaxRows); }

void AlarmStrip::draw_header(const MissionModel& m, ViewSettings& settings, float w) {
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  char text[200];
  if (m.robot_lost) {
    // The banner: nothing else on screen may look as if all is well.
    draw->AddRectFilled(p, {p.x + w, p.y + kHeaderH - 2}, kWarningRed, 3);
    std::snprintf(text, sizeof text, "ROBOT LOST  no marker for %.0f s (since %s)",
                  std::max(0.0, m.t_s - m.robot_lost_since_s),
                  format_mission_time(m.robot_lost_since_s).c_str());
    draw->AddText({p.x + 10, p.y + 4}, IM_COL32(255, 255, 255, 255), text);
  }
  const auto open = open_alarms(m.alarms);
  ImGui::SetCursorScreenPos({p.x + (m.robot_lost ? w * 0.5f : 0), p.y + 3});
  ImGui::Text("ALARMS  %d open", int(open.size()));
  if (!m.robot_lost) {
    ImGui::SameLine();
    ImGui::TextColored(kDimText, "(click or K acknowledges the oldest, Ctrl+K all)");
  }
  std::snprintf(text, sizeof text, "%s all alarms (%d)", settings.alarm_history ? "Hide" : "List",
                int(m.alarms.all().size()));
  const float bw = ImGui::CalcTextSize(text).x + 12;
  ImGui::SameLine(std::max(0.0f, ImGui::GetWindowContentRegionMax().x - bw));
  if (ImGui::SmallButton(text)) settings.alarm_history = !settings.alarm_history;
  ImGui::SetCursorScreenPos({p.x, p.y + kHeaderH});
}

void AlarmStrip::draw(MissionControl& mission, const Rect& r, ViewSettings& settings) {
  begin_panel("Alarms", r,
              ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar |
                  ImGuiWindowFlags_NoScrollWithMouse);
  const MissionModel& m = mission.model();
  const float w = ImGui::GetContentRegionAvail().x;
  draw_header(m, settings, w);
  const auto open = open_alarms(m.alarms);
  const StripRows rows = strip_rows(int(open.size()), kMaxRows);
  if (open.empty()) ImGui::TextColored(kGreenText, "No open alarms.");
  int acknowledge = -1;
  for (int i = 0; i < rows.shown; ++i)
    if (alarm_row(*open[std::size_t(i)], m, w)) acknowledge = open[std::size_t(i)]->id;
  if (rows.more > 0) {
    char more[80];
    std::snprintf(more, sizeof more, "+%d more open alarm%s (click to list them)", rows.more,
                  rows.more > 1 ? "s" : "");
    if (ImGui::Selectable(more, false, 0, {w, kRowH - 4})) settings.alarm_history = true;
  }
  if (acknowledge >= 0) mission.acknowledge(acknowledge);
  ImGui::End();
  if (settings.alarm_history) draw_list_window(mission, r, settings);
}

void AlarmStrip::draw_list_window(MissionControl& mission, const Rect& strip,
                                  ViewSettings& settings) {
  // Over the views, under the strip: opening it moves nothing.
  const float w = std::min(strip.w - 20, 900.0f);
  ImGui::SetNextWindowPos({strip.x + strip.w - w - 10, strip.y + strip.h}, ImGuiCond_Always);
  ImGui::SetNextWindowSize({w, 320}, ImGuiCond_Always);
  ImGui::SetNextWindowBgAlpha(0.97f);
  if (ImGui::Begin("All alarms (newest first)", &settings.alarm_history,
                   ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize |
                       ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    const MissionModel& m = mission.model();
    int acknowledge = -1;
    const float rw = ImGui::GetContentRegionAvail().x;
    for (const Alarm* a : open_alarms(m.alarms))
      if (alarm_row(*a, m, rw)) acknowledge = a->id;
    for (const Alarm* a : alarm_history(m.alarms))
      ImGui::TextColored(
          kDimText, "ack %s by %s: %s  %s", format_mission_time(a->acknowledged_t_s).c_str(),
          a->acknowledged_by.c_str(), severity_label(a->severity).c_str(), alarm_label(*a).c_str());
    if (acknowledge >= 0) mission.acknowledge(acknowledge);
  }
  ImGui::End();
}

}  // namespace nadir::ui
