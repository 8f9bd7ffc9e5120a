// Vehicle numbers with their units; device trouble comes from open alarms.
#include "ui/vehicle_panel.h"

#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "engine/common/string_printf.h"
#include "mission/alarm_keys.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

bool alarm_open(const MissionModel& m, const char* key) {
  for (const Alarm* a : m.alarms.unacknowledged())
    if (alarm_key::is(a->key, key)) return true;
  return false;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> vehicle_rows(const MissionModel& m) {
  if (m.vehicle_t_s < 0) return {{"Telemetry", "--"}};
  const VehicleState& v = m.vehicle;
  const double yaw_error = std::remainder(v.pose.yaw_deg - v.commanded_yaw_deg, 360.0);
  return {
      {"Altitude", string_printf("%.2f m", v.pose.altitude_m)},
      {"Yaw", string_printf("%.1f deg", v.pose.yaw_deg)},
      {"Commanded yaw", string_printf("%.1f deg (error %.1f)", v.commanded_yaw_deg, yaw_error)},
      {"Roll / pitch", string_printf("%.1f / %.1f deg", v.pose.roll_deg, v.pose.pitch_deg)},
      {"Position", string_printf("E %.2f  N %.2f m", v.pose.east_m, v.pose.north_m)},
      {"Tether out", string_printf("%.2f m", v.pose.tether_m)},
      {"Robot", v.robot_on_ground ? "on the ground" : "on the UAV / hanging"},
      {"Telemetry age", string_printf("%.1f s", std::max(0.0, m.t_s - m.vehicle_t_s))},
  };
}

VehiclePanel::VehiclePanel() {
  if (const char* path = std::getenv("NADIR_PANEL_TRACE")) trace_path_ = path;
}

void VehiclePanel::draw(const MissionModel& m, const Rect& r) {
  begin_panel("Vehicle", r);
  const VehicleState& v = m.vehicle;
  const auto rows = vehicle_rows(m);
  if (ImGui::BeginTable("vehicle", 2, ImGuiTableFlags_SizingFixedFit)) {
    // Names at their width, values wrapped in the rest: never clipped.
    ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed);
    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch);
    for (const auto& [name, value] : rows) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextWrapped("%s", value.c_str());
    }
    ImGui::EndTable();
  }
  if (!trace_path_.empty()) {
    std::string line;
    for (const auto& [name, value] : rows)
      if (name != "Telemetry age") line += name + ": " + value + "; ";
    if (line != last_traced_) {
      last_traced_ = line;
      std::ofstream(trace_path_, std::ios::app)
          << string_printf("%.17g", m.t_s) << " " << line << "\n";
    }
  }
  ImGui::Separator();
  auto status = [](const char* name, bool ok, const char* good, const char* bad) {
    ImGui::TextUnformatted(name);
    ImGui::SameLine(120);
    ImGui::TextColored(ok ? kGreenText : kRedText, "%s", ok ? good : bad);
  };
  status("Link", v.link_ok, "ok", "LOST");
  if (!v.link.endpoint.empty() || !v.link.mode.empty()) {
    ImGui::TextColored(
        kDimText, "  %s %s%s, %.0f msg/s, %.0f %% lost, heartbeat %s",
        v.link.mode.empty() ? "--" : v.link.mode.c_str(), v.link.armed ? "armed" : "disarmed",
        v.link.guided ? "" : " (not guided)", v.link.message_rate_hz, v.link.loss_percent,
        v.link.heartbeat_age_s < 0 ? "never"
                                   : string_printf("%.1f s ago", v.link.heartbeat_age_s).c_str());
  }
  status("Stereo", !alarm_open(m, alarm_key::kCaptureFailed), "ok", "capture failed");
  status("Nadir camera", !alarm_open(m, alarm_key::kCameraLost), "ok", "lost");
  ImGui::End();
}

}  // namespace nadir::ui
