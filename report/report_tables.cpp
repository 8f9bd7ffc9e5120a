// CSV tables from the recorded events.
#include "report/report_tables.h"

#include <cstdio>

#include "report/csv_text.h"

namespace nadir {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

std::string events_csv(const RecordedMission& mission) {
  std::string csv = csv_row({"t_s", "wall_time_utc", "kind", "state", "text", "data_json"});
  for (const MissionEvent& e : mission.events) {
    if (!is_logged(e.what)) continue;
    const EventRecord r = encode_event(e);
    csv += csv_row({number(r.t_s), r.wall_time_utc, r.kind, r.state, r.text, r.data_json});
  }
  return csv;
}

std::string track_samples_csv(const RecordedMission& mission) {
  std::string csv =
      csv_row({"t_s", "detected", "range_m", "offset_x_m", "offset_y_m", "north_m", "east_m",
               "cell_row", "cell_col", "command_north_m", "command_east_m"});
  for (const MissionEvent& e : mission.events) {
    const auto* t = std::get_if<ev::TrackSample>(&e.what);
    if (!t) continue;
    const TrackSampleRecord& s = t->sample;
    csv += csv_row({number(s.t_s), s.detected ? "1" : "0", number(s.range_m), number(s.offset_x_m),
                    number(s.offset_y_m), number(s.north_m), number(s.east_m),
                    std::to_string(s.cell_row), std::to_string(s.cell_col),
                    number(s.command_north_m), number(s.command_east_m)});
  }
  return csv;
}

std::string telemetry_csv(const RecordedMission& mission) {
  std::string csv =
      csv_row({"t_s", "east_m", "north_m", "altitude_m", "yaw_deg", "roll_deg", "pitch_deg",
               "tether_m", "commanded_yaw_deg", "link_ok", "robot_on_ground"});
  for (const MissionEvent& e : mission.events) {
    const auto* t = std::get_if<ev::Telemetry>(&e.what);
    if (!t) continue;
    const VehicleState& v = t->vehicle;
    csv += csv_row({number(e.t_s), number(v.pose.east_m), number(v.pose.north_m),
                    number(v.pose.altitude_m), number(v.pose.yaw_deg), number(v.pose.roll_deg),
                    number(v.pose.pitch_deg), number(v.pose.tether_m), number(v.commanded_yaw_deg),
                    v.link_ok ? "1" : "0", v.robot_on_ground ? "1" : "0"});
  }
  return csv;
}

}  // namespace nadir
