// Timeline drawing and playback controls; the export runs on a worker with
// its own archive reader, so a slow disk never stalls the frame.
#include "ui/replay_bar.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "report/report_export.h"
#include "ui/alarm_strip_model.h"
#include "ui/replay_events.h"
#include "ui/style.h"

namespace nadir::ui {
namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1, 2, 4, 8, 16};

std::string export_mission(const std::string& archive_path, std::int64_t mission_id,
                           const std::string& dir) {
  auto reader = ArchiveReader::open(archive_path);
  if (!reader) return "Export failed: " + reader.error().message;
  auto mission = load_recorded_mission(*reader, mission_id);
  if (!mission) return "Export failed: " + mission.error().message;
  const ReplayTimeline timeline(std::move(*mission));
  auto files = export_report(timeline, dir);
  if (!files) return "Export failed: " + files.error().message;
  return "Report: " + files->back() + " (" + std::to_string(files->size()) + " files)";
}

}  // namespace

ImU32 state_band_color(MissionState state) {
  switch (state) {
    case MissionState::Idle:
      return IM_COL32(70, 70, 70, 255);
    case MissionState::Capture1:
    case MissionState::Capture2:
    case MissionState::Capture3:
      return IM_COL32(60, 110, 180, 255);
    case MissionState::Rotate:
    case MissionState::Rotate3:
    case MissionState::Reposition:
      return IM_COL32(120, 90, 170, 255);
    case MissionState::ChooseSite:
      return IM_COL32(200, 150, 40, 255);
    case MissionState::Lower:
      return IM_COL32(40, 150, 150, 255);
    case MissionState::Track:
      return IM_COL32(60, 150, 70, 255);
    case MissionState::Done:
      return IM_COL32(150, 150, 150, 255);
    case MissionState::Aborted:
      return IM_COL32(190, 50, 50, 255);
  }
  return IM_COL32(70, 70, 70, 255);
}

void ReplayBar::draw(ReplayPlayer& player, const std::string& archive_path, const Rect& r) {
  poll_export();
  begin_panel("Replay", r, ImGuiWindowFlags_NoScrollbar);
  draw_controls(player, archive_path);
  draw_timeline(player);
  ImGui::End();
}

void ReplayBar::draw_controls(ReplayPlayer& player, const std::string& archive_path) {
  if (ImGui::Button(player.playing() ? "Pause [Space]" : "Play [Space]", {130, 0}))
    player.set_playing(!player.playing());
  ImGui::SameLine();
  if (ImGui::Button("|< [")) player.previous_event();
  ImGui::SameLine();
  if (ImGui::Button("] >|")) player.next_event();
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  char label[16];
  std::snprintf(label, sizeof label, "%gx", player.speed());
  if (ImGui::BeginCombo("speed", label)) {
    for (double s : kSpeeds) {
      std::snprintf(label, sizeof label, "%gx", s);
      if (ImGui::Selectable(label, s == player.speed())) player.set_speed(s);
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine(0, 20);
  ImGui::Text("%s / %s", format_mission_time(player.time_s()).c_str(),
              format_mission_time(player.duration_s()).c_str());
  ImGui::SameLine(0, 30);
  ImGui::SetNextItemWidth(220);
  ImGui::InputText("##exportdir", &export_dir_);
  ImGui::SameLine();
  const bool exporting = export_.valid();
  ImGui::BeginDisabled(exporting || export_dir_.empty());
  if (ImGui::Button(exporting ? "Exporting..." : "Export report"))
    export_ = std::async(std::launch::async, export_mission, archive_path, player.mission_id(),
                         export_dir_);
  ImGui::EndDisabled();
  if (!export_status_.empty()) {
    ImGui::SameLine();
    const bool failed = export_status_.rfind("Export failed", 0) == 0;
    ImGui::TextColored(failed ? kRedText : kGreenText, "%s", export_status_.c_str());
  }
  ImGui::SameLine(ImGui::GetWindowWidth() - 130);
  if (ImGui::Button("Mission list")) back_requested_ = true;
  // What [ or ] landed on, named (the cursor alone does not say which event).
  if (const MissionEvent* e = player.jumped_to())
    ImGui::TextColored(kAmberText, "At event: %s", event_line(*e).c_str());
  else
    ImGui::TextColored(kDimText, "[ / ] step through the events; click one in the list to seek");
}

void ReplayBar::draw_timeline(ReplayPlayer& player) {
  ImGui::Spacing();
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const float w = std::max(10.0f, ImGui::GetContentRegionAvail().x), h = 30;
  ImGui::InvisibleButton("timeline", {w, h});
  const double duration = std::max(1e-6, player.duration_s());
  if (ImGui::IsItemActive()) {
    const float x = std::clamp(ImGui::GetIO().MousePos.x - p0.x, 0.0f, w);
    player.set_time(x / w * duration);
  }
  auto x_of = [&](double t) { return p0.x + float(t / duration) * w; };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (const StateBand& b : player.timeline().state_bands()) {
    const ImVec2 a{x_of(b.from_s), p0.y + 8},
        c{std::max(x_of(b.to_s), x_of(b.from_s) + 1), p0.y + h};
    draw->AddRectFilled(a, c, state_band_color(b.state));
    // The band's step, where it fits (the tooltip names every band).
    const char* name = mission_state_name(b.state);
    const ImVec2 t = ImGui::CalcTextSize(name);
    if (t.x + 6 < c.x - a.x)
      draw->AddText({a.x + 3, a.y + (c.y - a.y - t.y) / 2}, IM_COL32(0, 0, 0, 255), name);
  }
  for (double t : player.timeline().event_times())
    draw->AddLine({x_of(t), p0.y}, {x_of(t), p0.y + 8}, IM_COL32(220, 220, 220, 200));
  const float cx = x_of(player.time_s());
  draw->AddLine({cx, p0.y - 2}, {cx, p0.y + h + 2}, IM_COL32(255, 255, 255, 255), 3);
  if (ImGui::IsItemHovered()) {
    const double t = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / w, 0.0f, 1.0f) * duration;
    for (const StateBand& b : player.timeline().state_bands())
      if (t >= b.from_s && t <= b.to_s)
        ImGui::SetTooltip("%s  %s (drag to scrub)", format_mission_time(t).c_str(),
                          mission_state_name(b.state));
  }
}

void ReplayBar::poll_export() {
  if (export_.valid() && export_.wait_for(std::chrono::seconds(0)) == std::future_status::ready)
    export_status_ = export_.get();
}

}  // namespace nadir::ui
