// The settings window; the file is a small JSON document (the same format as
// `nadir-cli analyze --params`), so reading and writing it in the frame is
// not a stall worth a worker.
#include "ui/settings_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "engine/analysis/analysis_json.h"
#include "engine/common/file_bytes.h"
#include "ui/style.h"

namespace nadir::ui {

std::string default_settings_path(const char* xdg_config_home, const char* home) {
  if (xdg_config_home && *xdg_config_home)
    return std::string(xdg_config_home) + "/nadir/analysis.json";
  if (home && *home) return std::string(home) + "/.config/nadir/analysis.json";
  return "nadir-analysis.json";
}

void SettingsPanel::draw(MissionControl& mission, bool* open, float width, float height) {
  if (!*open) {
    loaded_ = false;
    return;
  }
  if (!loaded_) {
    edit_ = mission.analysis_params();
    operator_ = mission.operator_name();
    if (path_.empty())
      path_ = default_settings_path(std::getenv("XDG_CONFIG_HOME"), std::getenv("HOME"));
    loaded_ = true;
  }
  ImGui::SetNextWindowPos({width * 0.5f, height * 0.5f}, ImGuiCond_Appearing, {0.5f, 0.5f});
  ImGui::SetNextWindowSize({720, 0}, ImGuiCond_Appearing);
  if (!ImGui::Begin("Settings (F10)", open, ImGuiWindowFlags_NoCollapse)) {
    ImGui::End();
    return;
  }
  const bool editable = mission.live() && mission.model().state == MissionState::Idle;
  ImGui::PushItemWidth(320);
  ImGui::InputText("operator", &operator_);
  ImGui::SameLine();
  ImGui::BeginDisabled(!mission.live() || operator_.empty() ||
                       operator_ == mission.operator_name());
  if (ImGui::Button("Set")) mission.set_operator_name(operator_);
  ImGui::EndDisabled();
  ImGui::Separator();
  if (!editable)
    ImGui::TextColored(kDimText, mission.live() ? "The analysis parameters change only before the "
                                                  "mission starts (both captures alike)."
                                                : "Replay: the parameters each analysis used are "
                                                  "in its record.");
  draw_parameters(editable);
  ImGui::Separator();
  draw_file(mission);
  ImGui::PopItemWidth();
  ImGui::End();
}

void SettingsPanel::draw_parameters(bool editable) {
  TerrainParams& t = edit_.terrain;
  CableParams& c = edit_.cables;
  ImGui::BeginDisabled(!editable);
  ImGui::TextUnformatted("Terrain (thesis defaults)");
  ImGui::InputInt("grid rows (cells)", &t.grid_rows);
  ImGui::InputInt("grid columns (cells)", &t.grid_cols);
  ImGui::InputInt("min points per cell", &t.min_points_per_cell);
  ImGui::InputDouble("slope limit base (deg x points)", &t.density_limit_base, 0, 0, "%.0f");
  ImGui::InputDouble("robot slope limit (deg)", &t.robot_slope_limit_deg, 0, 0, "%.1f");
  ImGui::InputDouble("max normal difference (deg)", &t.max_normal_difference_deg, 0, 0, "%.1f");
  ImGui::InputDouble("max border drop-off (m)", &t.max_border_dropoff_m, 0, 0, "%.3f");
  ImGui::Checkbox("compute kurtosis", &t.compute_kurtosis);
  ImGui::TextUnformatted("Cables");
  ImGui::InputDouble("Sobel threshold", &c.sobel_threshold, 0, 0, "%.0f");
  ImGui::InputInt("min votes", &c.min_votes);
  ImGui::InputDouble("max cable width (m)", &c.max_cable_width_m, 0, 0, "%.3f");
  ImGui::Checkbox("require paired edges", &c.require_paired_edges);
  ImGui::InputDouble("cross-view tolerance (deg)", &edit_.matching.tolerance_deg, 0, 0, "%.1f");
  ImGui::EndDisabled();
}

void SettingsPanel::draw_file(MissionControl& mission) {
  const bool editable = mission.live() && mission.model().state == MissionState::Idle;
  // The same strict checks as a file: a bad value is refused with its name.
  auto checked = analysis_params_from_json(analysis_params_to_json(edit_), "settings");
  ImGui::BeginDisabled(!editable);
  if (ImGui::Button("Apply")) {
    if (!checked)
      status_ = checked.error().message;
    else
      status_ = mission.set_analysis_params(*checked) ? "Applied to this mission." : "Not applied.";
  }
  ImGui::SameLine();
  if (ImGui::Button("Thesis defaults")) edit_ = AnalysisParams{};
  ImGui::SameLine();
  if (ImGui::Button("Load")) {
    auto loaded = load_analysis_params(path_);
    status_ = loaded ? "Loaded " + path_ + " (Apply to use it)." : loaded.error().message;
    if (loaded) edit_ = *loaded;
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("Save")) {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
    const Status s =
        checked ? write_file_atomically(path_, analysis_params_to_json(*checked).dump(2) + "\n")
                : Status(checked.error());
    status_ = s ? "Saved " + path_ : s.error().message;
  }
  ImGui::InputText("file", &path_);
  if (!status_.empty()) ImGui::TextWrapped("%s", status_.c_str());
}

}  // namespace nadir::ui
