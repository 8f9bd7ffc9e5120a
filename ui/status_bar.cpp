// One line; a store error turns the archive red (records stay queued).
#include "ui/status_bar.h"

#include <imgui.h>

#include "ui/alarm_strip_model.h"
#include "ui/style.h"

namespace nadir::ui {

void StatusBar::draw(MissionControl& mission, const std::string& archive_path, double fps,
                     const Rect& r) {
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, {8, 4});
  begin_panel("Status", r, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoScrollbar);
  const MissionModel& m = mission.model();
  ImGui::Text("%.0f FPS", fps);
  ImGui::SameLine(0, 24);
  ImGui::Text("Mission %lld  %s  %s", static_cast<long long>(mission.mission_id()),
              format_mission_time(m.t_s).c_str(), mission_state_name(m.state));
  ImGui::SameLine(0, 24);
  const std::string error = mission.store_error();
  if (error.empty())
    ImGui::Text("Archive: %s", archive_path.c_str());
  else
    ImGui::TextColored(kRedText, "Archive %s: %s (retrying)", archive_path.c_str(), error.c_str());
  ImGui::SameLine(0, 24);
  ImGui::TextColored(kDimText, "? or H: keys   F10: settings");
  ImGui::End();
  ImGui::PopStyleVar();
}

}  // namespace nadir::ui
