// The tracking numbers as the mission recorded them (TrackSampleRecord).
// Unknown values are never drawn as zeros: "--" in grey, with the age of the
// last fix, and no "within deadband" dot without a fix.
#include "ui/tracking_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>

#include "engine/image/image_io.h"
#include "mission/robot_cell.h"
#include "ui/alarm_strip_model.h"
#include "ui/cell_colors.h"
#include "ui/style.h"
#include "ui/track_view_model.h"

namespace nadir::ui {
namespace {

constexpr float kPlotH = 32;

}  // namespace

TrackingPanel::TrackingPanel() {
  if (const char* path = std::getenv("NADIR_TRACKING_TRACE")) trace_path_ = path;
}

void TrackingPanel::update_frame(const MissionModel& m) {
  // The live frame changes with every sample; upload only then.
  if (!m.nadir_frame.empty()) {
    if (m.nadir_frame.data != frame_data_ || m.track.size() != frame_samples_) {
      frame_.upload(m.nadir_frame);
      frame_data_ = m.nadir_frame.data;
      frame_samples_ = m.track.size();
    }
    return;
  }
  // Replay: the archived JPEG at the cursor, decoded when it changes.
  if (m.nadir_frame_jpeg &&
      (m.nadir_frame_jpeg.get() != frame_jpeg_ || m.nadir_frame_t_s != frame_t_s_)) {
    frame_jpeg_ = m.nadir_frame_jpeg.get();
    frame_t_s_ = m.nadir_frame_t_s;
    auto decoded = decode_image(*m.nadir_frame_jpeg, ImageColor::Bgr, "archived nadir frame");
    frame_.upload(decoded ? decoded->image : cv::Mat());
  } else if (!m.nadir_frame_jpeg && frame_jpeg_) {
    frame_jpeg_ = nullptr;  // scrubbed back before the first frame
    frame_.upload(cv::Mat());
  }
}

void TrackingPanel::draw(const MissionModel& m, const Rect& r) {
  begin_panel("Tracking", r);
  const float w = ImGui::GetContentRegionAvail().x;
  update_frame(m);
  if (!frame_.empty()) {
    const float h = std::min(w * float(frame_.height()) / float(frame_.width()), r.h * 0.35f);
    const ImVec2 p = ImGui::GetCursorScreenPos();
    ImGui::Image(frame_.imgui_id(), {h * float(frame_.width()) / float(frame_.height()), h});
    if (m.nadir_frame_t_s >= 0) {
      const std::string at = "nadir camera " + format_mission_time(m.nadir_frame_t_s);
      ImGui::GetWindowDrawList()->AddRectFilled(
          {p.x, p.y}, {p.x + ImGui::CalcTextSize(at.c_str()).x + 8, p.y + 18},
          IM_COL32(0, 0, 0, 170));
      ImGui::GetWindowDrawList()->AddText({p.x + 4, p.y + 1}, IM_COL32(230, 230, 230, 255),
                                          at.c_str());
    }
  } else {
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(kDimText, "Nadir camera: no frame yet (tracking starts after touch-down).");
    ImGui::PopTextWrapPos();
  }
  if (!m.track.empty()) draw_numbers(m, w);
  // The map, with the centering arrow beside it; the unsafe moves (with a
  // fix) take about two lines under them.
  const bool fix = !m.track.empty() && m.track.back().detected && !m.robot_lost;
  const float room =
      ImGui::GetContentRegionAvail().y - (fix ? 2 * ImGui::GetTextLineHeightWithSpacing() : 0);
  constexpr float kSide = 150;
  const bool side = !m.track.empty() && w > 2 * kSide;
  ImGui::BeginGroup();
  draw_terrain_map(m, side ? w - kSide - 8 : w, room);
  ImGui::EndGroup();
  if (side) {
    ImGui::SameLine(0, 8);
    ImGui::BeginGroup();
    TrackSampleRecord shown = m.track.back();
    shown.detected = fix;
    draw_arrow(shown, 72);
    ImGui::EndGroup();
  }
  if (!m.track.empty()) draw_unsafe_moves(m);
  ImGui::End();
}

void TrackingPanel::draw_numbers(const MissionModel& m, float w) {
  const TrackReadout r = track_readout(m);
  ImGui::TextColored(r.lost ? kRedText : r.fix ? kGreenText : kAmberText, "%s", r.status.c_str());
  ImGui::SameLine();
  ImGui::Text("  rate %.0f %%  (%.1f Hz)", 100 * detection_rate(m.track, 5),
              sample_rate_hz(m.track, 5));
  ImGui::TextColored(r.fix ? kDimText : kAmberText, "%s", r.fix_age.c_str());
  const ImVec4 value = r.fix ? ImGui::GetStyleColorVec4(ImGuiCol_Text) : kDimText;
  ImGui::TextColored(value, "%s", r.range.c_str());
  ImGui::TextColored(value, "%s", r.offset_camera.c_str());
  ImGui::TextColored(value, "%s", r.offset_level.c_str());
  if (!trace_path_.empty()) {
    // Tests read what the panel shows (NADIR_TRACKING_TRACE).
    const std::string line = r.status + "; " + r.range + "; " + r.offset_level + "; " +
                             (r.fix ? "command" : "no command without a fix");
    if (line != last_traced_) {
      last_traced_ = line;
      std::ofstream(trace_path_, std::ios::app) << m.t_s << " " << line << "\n";
    }
  }

  // The plots keep their place with no detection in the window.
  const OffsetSeries series = recent_offsets(m.track, 20);
  const float none = 0;
  const bool empty = series.north_m.empty();
  // North and east side by side: the map under them keeps its room.
  const float half = (w - ImGui::GetStyle().ItemSpacing.x) / 2;
  ImGui::PlotLines("##north", empty ? &none : series.north_m.data(),
                   empty ? 1 : int(series.north_m.size()), 0, empty ? "north: no fix" : "north",
                   -1.0f, 1.0f, {half, kPlotH});
  ImGui::SameLine();
  ImGui::PlotLines("##east", empty ? &none : series.east_m.data(),
                   empty ? 1 : int(series.east_m.size()), 0, empty ? "east: no fix" : "east", -1.0f,
                   1.0f, {half, kPlotH});
}

void TrackingPanel::draw_unsafe_moves(const MissionModel& m) {
  const TrackSampleRecord& s = m.track.back();
  const bool fix = s.detected && !m.robot_lost;
  if (fix && s.cell_row >= 0 && m.site_capture()) {
    const std::string unsafe =
        unsafe_moves_text(m.site_capture()->analysis, s.cell_row, s.cell_col);
    ImGui::PushTextWrapPos(0);
    if (!unsafe.empty())
      ImGui::TextColored(kRedText, "%s", unsafe.c_str());
    else
      ImGui::TextColored(kGreenText, "Every move from cell (%d, %d) is safe.", s.cell_row,
                         s.cell_col);
    ImGui::PopTextWrapPos();
  }
}

void TrackingPanel::draw_arrow(const TrackSampleRecord& s, float size) {
  // The centering command when the controller gave one, else the offset the
  // UAV must close (same direction, before the deadband).
  const bool has_command = s.command_north_m != 0 || s.command_east_m != 0;
  const double north = has_command ? s.command_north_m : s.north_m;
  const double east = has_command ? s.command_east_m : s.east_m;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy({size, size});
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 c{p.x + size / 2, p.y + size / 2};
  const float radius = size / 2 - 4;
  draw->AddCircle(c, radius, IM_COL32(120, 120, 120, 255), 32);
  draw->AddText({c.x - 4, p.y}, IM_COL32(160, 160, 160, 255), "N");
  const double length = std::hypot(north, east);
  if (!s.detected) {
    draw->AddText({c.x - 4, c.y - 8}, IM_COL32(150, 150, 150, 255), "?");
  } else if (length > 0.01) {
    const float k = float(std::min(1.0, length / 0.5)) * radius / float(length);
    const ImVec2 tip{c.x + float(east) * k, c.y - float(north) * k};
    draw->AddLine(c, tip, kCautionAmber, 3);
    draw->AddCircleFilled(tip, 5, kCautionAmber);
  } else {
    draw->AddCircleFilled(c, 4, IM_COL32(120, 200, 120, 255));
  }
  // The words under the circle (the column beside the map is narrow).
  if (!s.detected) {
    ImGui::TextColored(kDimText, "Centering: no fix");
    ImGui::TextColored(kDimText, "north --");
    ImGui::TextColored(kDimText, "east  --");
    ImGui::TextColored(kDimText, "(no command)");
  } else {
    ImGui::TextUnformatted(has_command ? "Centering cmd" : "Offset to close");
    ImGui::Text("north %+.2f m", north);
    ImGui::Text("east  %+.2f m", east);
    if (!has_command) ImGui::TextColored(kDimText, "(in deadband)");
  }
}

}  // namespace nadir::ui
