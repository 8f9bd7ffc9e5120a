// The mission table; the filter is plain substring words so a supervisor can
// type "aborted", an operator's name or a date.
#include "ui/mission_list_view.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "ui/alarm_strip_model.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

}  // namespace

bool mission_matches(const MissionSummary& m, const std::string& filter) {
  const std::string haystack =
      lower(m.name + " " + m.operator_name + " " + m.scene + " " + m.outcome + " " + m.started_utc);
  std::istringstream words(lower(filter));
  for (std::string w; words >> w;)
    if (haystack.find(w) == std::string::npos) return false;
  return true;
}

std::optional<std::int64_t> MissionListView::draw(const std::string& archive_path,
                                                  const std::vector<MissionSummary>& missions,
                                                  const std::string& status, bool enter_pressed) {
  const ImVec2 size = ImGui::GetIO().DisplaySize;
  begin_panel("Missions", {0, 0, size.x, size.y});
  ImGui::Text("Supervisor: missions in %s", archive_path.c_str());
  if (!status.empty()) ImGui::TextColored(kAmberText, "%s", status.c_str());
  ImGui::SetNextItemWidth(360);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::InputTextWithHint("##filter", "filter: operator, scene, outcome, date...", &filter_);
  ImGui::SameLine();
  std::optional<std::int64_t> open;
  ImGui::BeginDisabled(selected_ < 0);
  if (ImGui::Button("Open [Enter]") || (selected_ >= 0 && enter_pressed)) open = selected_;
  ImGui::EndDisabled();

  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_Borders |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  if (ImGui::BeginTable("missions", 8, flags)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    for (const char* h :
         {"id", "start (UTC)", "name", "operator", "scene", "duration", "outcome", "warnings"})
      ImGui::TableSetupColumn(h);
    ImGui::TableHeadersRow();
    int shown = 0;
    for (const MissionSummary& m : missions) {
      if (!mission_matches(m, filter_)) continue;
      ++shown;
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      const std::string id = std::to_string(m.id);
      if (ImGui::Selectable(
              id.c_str(), selected_ == m.id,
              ImGuiSelectableFlags_SpanAllColumns | ImGuiSelectableFlags_AllowDoubleClick)) {
        selected_ = m.id;
        if (ImGui::IsMouseDoubleClicked(0)) open = m.id;
      }
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.started_utc.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.operator_name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(m.scene.c_str());
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(format_mission_time(m.duration_s).c_str());
      ImGui::TableNextColumn();
      ImGui::TextColored(m.outcome == "completed" ? kGreenText : kAmberText, "%s",
                         m.outcome.c_str());
      ImGui::TableNextColumn();
      ImGui::Text("%d", m.warning_count);
    }
    ImGui::EndTable();
    if (shown == 0) ImGui::TextColored(kDimText, "No mission matches.");
  }
  ImGui::End();
  if (open) selected_ = *open;
  return open;
}

}  // namespace nadir::ui
