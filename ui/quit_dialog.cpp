// A modal popup: what quitting does to the mission, hold to quit, Esc stays.
#include "ui/quit_dialog.h"

#include <imgui.h>

#include "ui/style.h"

namespace nadir::ui {

bool QuitDialog::draw(MissionControl& mission, const PanelKeys& keys) {
  constexpr const char* kTitle = "Quit during the mission?";
  if (open_next_) {
    ImGui::OpenPopup(kTitle);
    hold_ = HoldButton{};
    open_next_ = false;
  }
  shown_ = ImGui::BeginPopupModal(kTitle, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
  if (!shown_) return false;
  const MissionModel& m = mission.model();
  ImGui::Text("The mission is at step %s and has not ended.", mission_state_name(m.state));
  ImGui::TextColored(kAmberText,
                     "Quitting ends it: the archive records it as interrupted, reason \"%s\".",
                     kOperatorQuitReason);
  ImGui::TextUnformatted("The robot and the UAV stay where they are.");
  bool confirmed = false;
  if (hold_.draw("quit", "end the mission and quit  [Enter]", {460, 36}, IM_COL32(200, 50, 50, 255),
                 true, keys.enter)) {
    confirmed = mission.interrupt(kOperatorQuitReason) || is_terminal(mission.model().state) ||
                mission.model().outcome == "interrupted";
    ImGui::CloseCurrentPopup();
    shown_ = false;
  }
  if (ImGui::Button("Stay in the mission [Esc]", {460, 0}) || keys.escape) {
    ImGui::CloseCurrentPopup();
    shown_ = false;
  }
  ImGui::EndPopup();
  return confirmed;
}

}  // namespace nadir::ui
