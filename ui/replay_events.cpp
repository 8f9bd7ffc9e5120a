// One selectable row per logged event, in recording order.
#include "ui/replay_events.h"

#include <imgui.h>

#include <algorithm>

#include "ui/alarm_strip_model.h"
#include "ui/style.h"

namespace nadir::ui {

std::string event_line(const MissionEvent& e) {
  std::string kind = event_kind_name(e.what);
  std::replace(kind.begin(), kind.end(), '_', ' ');
  return format_mission_time(e.t_s) + "  " + kind + "  " + e.text;
}

void ReplayEvents::draw(ReplayPlayer& player, const Rect& r) {
  begin_panel("Events (click to seek)", r);
  const auto& events = player.timeline().mission().events;
  // The current event: the last logged one at or before the cursor.
  std::size_t current = std::size_t(-1);
  for (std::size_t i = 0; i < events.size(); ++i) {
    if (events[i].t_s > player.time_s() + 1e-9) break;
    if (is_logged(events[i].what)) current = i;
  }
  const bool scroll = current != shown_current_;
  shown_current_ = current;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const MissionEvent& e = events[i];
    if (!is_logged(e.what)) continue;
    ImGui::PushID(int(i));
    const bool future = e.t_s > player.time_s() + 1e-9;
    if (future) ImGui::PushStyleColor(ImGuiCol_Text, kDimText);
    if (ImGui::Selectable(event_line(e).c_str(), i == current)) player.set_time(e.t_s);
    if (future) ImGui::PopStyleColor();
    if (i == current && scroll) ImGui::SetScrollHereY(0.5f);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s\nclick: go to this event", e.text.c_str());
    ImGui::PopID();
  }
  ImGui::End();
}

}  // namespace nadir::ui
