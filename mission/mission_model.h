// MissionModel: everything an operator sees of a mission at one moment.
// The live mission updates it; replay rebuilds it from the archive; the
// console only draws it (live and recorded data flow through one model).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/analysis/site_analysis.h"
#include "engine/cables/cable_views.h"
#include "mission/alarm_list.h"
#include "mission/devices.h"
#include "mission/mission_state.h"

namespace nadir {

struct CaptureOutcome {
  int capture_index = 1;  // 1 before the rotation, 2 after
  double t_s = 0;
  StereoCapture capture;
  SiteAnalysis analysis;
};

struct SiteChoice {
  int row = -1, col = -1;  // -1: none chosen
  bool recommended = false;
  bool inside_largest_region = false;
  double clearance_m = 0;
};

struct MissionModel {
  MissionState state = MissionState::Idle;
  double t_s = 0;  // mission time
  std::shared_ptr<const CaptureOutcome> captures[2];
  // Cables matched across the rotation, with the measured image rotation.
  std::optional<CableViewComparison> cable_views;
  double measured_rotation_deg = 0;
  // The site recommendation once both views are compared: view 2's grid,
  // clear of the cables of both views (see cross_view_site.h).
  SiteRecommendation recommended_site;
  double rotation_target_yaw_deg = 0;
  SiteChoice site;
  AlarmList alarms;
  VehicleState vehicle;
  std::vector<TrackSampleRecord> track;
  cv::Mat nadir_frame;  // the last tracking frame
  std::string busy;     // what is being worked on ("Capturing and analysing..."), "" if nothing
  std::vector<MissionEvent> log;  // every event, as stored

  const CaptureOutcome* capture(int index) const { return captures[index - 1].get(); }
  // The analysis the site is chosen on: the second capture's (after rotation).
  const CaptureOutcome* site_capture() const {
    return captures[1] ? captures[1].get() : captures[0].get();
  }
};

}  // namespace nadir
