// MissionConfig: the mission's own parameters (rotation, tolerances,
// timeouts) and the analysis parameters it runs with.
#pragma once

#include <string>

#include "engine/analysis/analysis_params.h"

namespace nadir {

struct MissionConfig {
  std::string operator_name = "operator";
  // Yaw change commanded between the captures. A cable parallel to the
  // stereo baseline is invisible to stereo; 45 deg turns it well away.
  double rotation_deg = 45;
  // Half-width of the cable detector's blind cone around the stereo
  // baseline, for the coverage plan (coverage_plan.h). The measured response
  // curve (README, "Cable response curve") finds every elevated cable
  // (0.6-1.2 m) from 2.5 deg on and none at 0 deg; the edge lies somewhere in
  // between, unmeasured, so the plan takes the first angle found plus one
  // step of that curve (2.5 deg) as margin: the two views' baselines must
  // differ by at least 10 deg, else an extra capture is taken.
  double cable_blind_half_width_deg = 5.0;
  double yaw_tolerance_deg = 2;    // "reached" when the yaw is this close...
  double yaw_settle_s = 0.5;       // ...for this long (sway must not fake it)
  double yaw_timeout_s = 20;       // then the operator is asked to retry or override
  double site_tolerance_m = 0.08;  // hover this close over the site before lowering
  double lower_timeout_s = 120;    // no touch-down by then: caution
  double track_lost_after_s = 2.0;
  // Unsafe moves raise one alarm per episode (alarm_episodes.h); it clears,
  // and a new one may be raised, once the robot has been on cells whose
  // every move is safe for this long. Chosen from the measured curve of
  // alarms raised against it (README; nadir-cli experiment-alarms).
  double unsafe_move_clear_s = 5.0;
  // A lost robot (robot_search.h): the UAV holds over the last fix for
  // search_after_s, then flies an expanding square of this leg spacing
  // (under the nadir camera's half footprint at the mission altitude, about
  // 0.85 m, so the strips overlap) with every waypoint within the radius.
  // A leg is flown when the UAV is within search_arrival_m of its end, or
  // after search_leg_timeout_s.
  double search_after_s = 3.0;
  double search_radius_m = 2.0;
  double search_leg_spacing_m = 0.8;
  double search_arrival_m = 0.15;
  double search_leg_timeout_s = 15;
  // The longest an operator may shelve an alarm for.
  double max_shelve_s = 1800;
  double control_period_s = 0.1;  // how often the vehicle is stepped and tracked
  // What the archive keeps for the replay: the vehicle's telemetry at this
  // period, and while tracking a nadir frame at this period, scaled down to
  // at most this width and JPEG-encoded at this quality (0-100).
  double telemetry_period_s = 0.1;
  double frame_archive_period_s = 0.5;
  int frame_archive_width_px = 640;
  int frame_jpeg_quality = 80;
  AnalysisParams analysis;
};

}  // namespace nadir
