// Field-by-field comparison of two mission models, for the tests that check
// the replay rebuilds exactly what the live console showed. Returns the
// first field that differs ("alarms[3].acknowledged: 1 vs 0"), or "".
#pragma once

#include <sstream>
#include <string>

#include "mission/mission_model.h"

namespace nadir::test {

class ModelDiff {
 public:
  template <typename T>
  ModelDiff& field(const std::string& name, const T& a, const T& b) {
    if (first_.empty() && !(a == b)) {
      std::ostringstream out;
      out << name << ": " << a << " vs " << b;
      first_ = out.str();
    }
    return *this;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

inline void diff_pose(ModelDiff& d, const std::string& n, const VehiclePoseRecord& a,
                      const VehiclePoseRecord& b) {
  d.field(n + ".east_m", a.east_m, b.east_m)
      .field(n + ".north_m", a.north_m, b.north_m)
      .field(n + ".altitude_m", a.altitude_m, b.altitude_m)
      .field(n + ".yaw_deg", a.yaw_deg, b.yaw_deg)
      .field(n + ".roll_deg", a.roll_deg, b.roll_deg)
      .field(n + ".pitch_deg", a.pitch_deg, b.pitch_deg)
      .field(n + ".tether_m", a.tether_m, b.tether_m);
}

inline void diff_capture(ModelDiff& d, const std::string& n, const CaptureOutcome* a,
                         const CaptureOutcome* b) {
  d.field(n + " present", a != nullptr, b != nullptr);
  if (!a || !b) return;
  d.field(n + ".t_s", a->t_s, b->t_s)
      .field(n + ".capture_index", a->capture_index, b->capture_index);
  diff_pose(d, n + ".pose", a->capture.pose, b->capture.pose);
  d.field(n + ".reference_camera_right_m", a->capture.reference_camera_right_m,
          b->capture.reference_camera_right_m)
      .field(n + ".cloud.points", a->capture.cloud.points.size(), b->capture.cloud.points.size());
  const SiteAnalysis &x = a->analysis, &y = b->analysis;
  d.field(n + ".grid.cells", x.grid.cells.size(), y.grid.cells.size());
  for (std::size_t i = 0; i < x.grid.cells.size() && i < y.grid.cells.size(); ++i)
    d.field(n + ".grid.cells[" + std::to_string(i) + "].slope_deg", x.grid.cells[i].slope_deg,
            y.grid.cells[i].slope_deg);
  d.field(n + ".traversability.largest_region", x.traversability.largest_region,
          y.traversability.largest_region)
      .field(n + ".cables", x.cables.cables.size(), y.cables.cables.size())
      .field(n + ".site.found", x.site.found, y.site.found)
      .field(n + ".site.row", x.site.row, y.site.row)
      .field(n + ".site.col", x.site.col, y.site.col);
  for (std::size_t i = 0; i < x.cables.cables.size() && i < y.cables.cables.size(); ++i)
    d.field(n + ".cables[" + std::to_string(i) + "].orientation_deg",
            x.cables.cables[i].orientation_deg, y.cables.cables[i].orientation_deg);
}

inline void diff_alarms(ModelDiff& d, const AlarmList& a, const AlarmList& b) {
  d.field("alarms.count", a.all().size(), b.all().size());
  for (std::size_t i = 0; i < a.all().size() && i < b.all().size(); ++i) {
    const Alarm &x = a.all()[i], &y = b.all()[i];
    const std::string n = "alarms[" + std::to_string(i) + "]";
    d.field(n + ".id", x.id, y.id)
        .field(n + ".key", x.key, y.key)
        .field(n + ".severity", int(x.severity), int(y.severity))
        .field(n + ".text", x.text, y.text)
        .field(n + ".raised_t_s", x.raised_t_s, y.raised_t_s)
        .field(n + ".last_raised_t_s", x.last_raised_t_s, y.last_raised_t_s)
        .field(n + ".count", x.count, y.count)
        .field(n + ".acknowledged", x.acknowledged, y.acknowledged)
        .field(n + ".acknowledged_by", x.acknowledged_by, y.acknowledged_by)
        .field(n + ".acknowledged_t_s", x.acknowledged_t_s, y.acknowledged_t_s)
        .field(n + ".blocks_progress", x.blocks_progress, y.blocks_progress)
        .field(n + ".cleared", x.cleared, y.cleared)
        .field(n + ".cleared_t_s", x.cleared_t_s, y.cleared_t_s)
        .field(n + ".shelved", x.shelved, y.shelved)
        .field(n + ".shelved_reason", x.shelved_reason, y.shelved_reason)
        .field(n + ".shelved_until_t_s", x.shelved_until_t_s, y.shelved_until_t_s);
  }
}

inline void diff_track(ModelDiff& d, const std::vector<TrackSampleRecord>& a,
                       const std::vector<TrackSampleRecord>& b) {
  d.field("track.size", a.size(), b.size());
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const std::string n = "track[" + std::to_string(i) + "]";
    d.field(n + ".t_s", a[i].t_s, b[i].t_s)
        .field(n + ".detected", a[i].detected, b[i].detected)
        .field(n + ".range_m", a[i].range_m, b[i].range_m)
        .field(n + ".north_m", a[i].north_m, b[i].north_m)
        .field(n + ".east_m", a[i].east_m, b[i].east_m)
        .field(n + ".cell_row", a[i].cell_row, b[i].cell_row)
        .field(n + ".cell_col", a[i].cell_col, b[i].cell_col)
        .field(n + ".command_north_m", a[i].command_north_m, b[i].command_north_m);
  }
}

// Everything the console draws, except the live nadir frame (the console
// shows every frame; the archive keeps a few per second: see nadir_frame_t_s).
inline std::string model_difference(const MissionModel& a, const MissionModel& b) {
  ModelDiff d;
  d.field("state", std::string(mission_state_name(a.state)),
          std::string(mission_state_name(b.state)))
      .field("t_s", a.t_s, b.t_s)
      .field("operator_name", a.operator_name, b.operator_name)
      .field("rotation_deg", a.rotation_deg, b.rotation_deg)
      .field("busy", a.busy, b.busy)
      .field("capture_failed", a.capture_failed, b.capture_failed)
      .field("rotation_target_yaw_deg", a.rotation_target_yaw_deg, b.rotation_target_yaw_deg);
  for (int i = 1; i <= 2; ++i)
    diff_capture(d, "capture" + std::to_string(i), a.capture(i), b.capture(i));
  diff_capture(d, "fused_map", a.fused_map.get(), b.fused_map.get());
  d.field("cable_views present", a.cable_views.has_value(), b.cable_views.has_value());
  if (a.cable_views && b.cable_views)
    d.field("cable_views.matches", a.cable_views->matches.size(), b.cable_views->matches.size())
        .field("cable_views.hidden", a.cable_views->hidden.size(), b.cable_views->hidden.size());
  d.field("measured_rotation_deg", a.measured_rotation_deg, b.measured_rotation_deg)
      .field("recommended_site.found", a.recommended_site.found, b.recommended_site.found)
      .field("recommended_site.row", a.recommended_site.row, b.recommended_site.row)
      .field("recommended_site.col", a.recommended_site.col, b.recommended_site.col)
      .field("recommended_site.clearance_m", a.recommended_site.clearance_m,
             b.recommended_site.clearance_m)
      .field("site.row", a.site.row, b.site.row)
      .field("site.col", a.site.col, b.site.col)
      .field("site.by", int(a.site.by), int(b.site.by))
      .field("site.recommended", a.site.recommended, b.site.recommended)
      .field("site.inside_largest_region", a.site.inside_largest_region,
             b.site.inside_largest_region)
      .field("site.clearance_m", a.site.clearance_m, b.site.clearance_m)
      .field("site.overridden", a.site.overridden, b.site.overridden)
      .field("lower.phase", int(a.lower.phase), int(b.lower.phase))
      .field("lower.site_east_m", a.lower.site_east_m, b.lower.site_east_m);
  diff_alarms(d, a.alarms, b.alarms);
  diff_pose(d, "vehicle.pose", a.vehicle.pose, b.vehicle.pose);
  d.field("vehicle.commanded_yaw_deg", a.vehicle.commanded_yaw_deg, b.vehicle.commanded_yaw_deg)
      .field("vehicle.link_ok", a.vehicle.link_ok, b.vehicle.link_ok)
      .field("vehicle.robot_on_ground", a.vehicle.robot_on_ground, b.vehicle.robot_on_ground)
      .field("vehicle_t_s", a.vehicle_t_s, b.vehicle_t_s)
      .field("robot_lost", a.robot_lost, b.robot_lost)
      .field("robot_lost_since_s", a.robot_lost_since_s, b.robot_lost_since_s)
      .field("last_fix present", a.last_fix.has_value(), b.last_fix.has_value())
      .field("last_fix.t_s", a.last_fix ? a.last_fix->t_s : -1, b.last_fix ? b.last_fix->t_s : -1)
      .field("search.phase", int(a.search.phase), int(b.search.phase))
      .field("search.leg", a.search.leg, b.search.leg)
      .field("search.target_east_m", a.search.target_east_m, b.search.target_east_m)
      .field("alarm_flood", a.alarm_flood, b.alarm_flood)
      .field("outcome", a.outcome, b.outcome);
  diff_track(d, a.track, b.track);
  d.field("log.size", a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size() && i < b.log.size(); ++i)
    d.field("log[" + std::to_string(i) + "].text", a.log[i].text, b.log[i].text);
  return d.first();
}

}  // namespace nadir::test
