// Windows over the track samples (they arrive in time order).
#include "ui/track_view_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/angles.h"
#include "ui/alarm_strip_model.h"

namespace nadir::ui {
namespace {

// Index of the first sample within window_s of the newest.
std::size_t window_begin(const std::vector<TrackSampleRecord>& track, double window_s) {
  if (track.empty()) return 0;
  const double from = track.back().t_s - window_s;
  std::size_t i = track.size();
  while (i > 0 && track[i - 1].t_s >= from) --i;
  return i;
}

}  // namespace

OffsetSeries recent_offsets(const std::vector<TrackSampleRecord>& track, double window_s) {
  OffsetSeries s;
  for (std::size_t i = window_begin(track, window_s); i < track.size(); ++i) {
    if (!track[i].detected) continue;
    s.north_m.push_back(float(track[i].north_m));
    s.east_m.push_back(float(track[i].east_m));
    s.range_m.push_back(float(track[i].range_m));
  }
  return s;
}

double detection_rate(const std::vector<TrackSampleRecord>& track, double window_s) {
  const std::size_t begin = window_begin(track, window_s);
  if (begin >= track.size()) return 0;
  int detected = 0;
  for (std::size_t i = begin; i < track.size(); ++i) detected += track[i].detected ? 1 : 0;
  return double(detected) / double(track.size() - begin);
}

double sample_rate_hz(const std::vector<TrackSampleRecord>& track, double window_s) {
  const std::size_t begin = window_begin(track, window_s);
  if (track.size() - begin < 2) return 0;
  const double span = track.back().t_s - track[begin].t_s;
  return span > 0 ? double(track.size() - begin - 1) / span : 0;
}

std::optional<double> last_fix_t_s(const std::vector<TrackSampleRecord>& track) {
  for (auto it = track.rbegin(); it != track.rend(); ++it)
    if (it->detected) return it->t_s;
  return std::nullopt;
}

TrackReadout track_readout(const MissionModel& m) {
  TrackReadout r;
  char text[120];
  auto line = [&](const char* fmt, double a, double b, const char* unknown) {
    if (!r.fix) return std::string(unknown);
    std::snprintf(text, sizeof text, fmt, a, b);
    return std::string(text);
  };
  const TrackSampleRecord* s = m.track.empty() ? nullptr : &m.track.back();
  r.lost = m.robot_lost;
  r.fix = s && s->detected && !r.lost;
  r.status = r.lost ? "ROBOT LOST" : r.fix ? "Tag detected" : "Tag not detected";
  if (r.fix) {
    std::snprintf(text, sizeof text, "fix %.1f s old", std::max(0.0, m.t_s - s->t_s));
    r.fix_age = text;
  } else if (const auto last = last_fix_t_s(m.track)) {
    std::snprintf(text, sizeof text, "last fix %.1f s ago (at %s)", std::max(0.0, m.t_s - *last),
                  format_mission_time(*last).c_str());
    r.fix_age = text;
  } else {
    r.fix_age = "no fix yet";
  }
  const TrackSampleRecord none;
  const TrackSampleRecord& v = s ? *s : none;
  r.range = line("Range %.2f m", v.range_m, 0, "Range --");
  r.offset_camera = line("Offset camera x %+.2f  y %+.2f m", v.offset_x_m, v.offset_y_m,
                         "Offset camera x --  y --");
  r.offset_level =
      line("Offset north %+.2f  east %+.2f m", v.north_m, v.east_m, "Offset north --  east --");
  return r;
}

std::vector<GridCell> robot_path(const std::vector<TrackSampleRecord>& track) {
  std::vector<GridCell> path;
  for (const TrackSampleRecord& s : track) {
    if (!s.detected || s.cell_row < 0 || s.cell_col < 0) continue;
    const GridCell c{s.cell_row, s.cell_col};
    if (path.empty() || !(path.back() == c)) path.push_back(c);
  }
  return path;
}

std::optional<double> course_on_grid_deg(const std::vector<GridCell>& path, int cells) {
  if (path.size() < 2 || cells < 2) return std::nullopt;
  const GridCell& to = path.back();
  const GridCell& from = path[path.size() - std::min(path.size(), std::size_t(cells))];
  const double right = to.col - from.col, up = from.row - to.row;
  if (right == 0 && up == 0) return std::nullopt;
  double deg = std::atan2(right, up) * 180 / M_PI;
  if (deg < 0) deg += 360;
  return deg;
}

std::optional<double> heading_on_grid_deg(const MissionModel& m) {
  const CaptureOutcome* c = m.site_capture();
  if (!m.last_fix || !c || !std::isfinite(m.last_fix->heading_deg)) return std::nullopt;
  return wrap_heading_deg(m.last_fix->heading_deg - c->capture.pose.yaw_deg);
}

}  // namespace nadir::ui
