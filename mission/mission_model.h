// MissionModel: everything an operator sees of a mission at one moment. The
// live mission and the replay both build it with apply() from the mission's
// events; the console only draws it (one model for live and recorded data).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/analysis/site_analysis.h"
#include "engine/cables/cable_views.h"
#include "mission/alarm_list.h"
#include "mission/devices.h"
#include "mission/mission_events.h"
#include "mission/mission_state.h"

namespace nadir {

// The capture_index of the extra view the coverage plan may add (Capture3).
// Not 3: that index is the fused map's (fused_capture.h), stored so in
// every archive since maps were fused; a new index keeps those archives
// reading as they were.
inline constexpr int kExtraCaptureIndex = 4;

struct CaptureOutcome {
  int capture_index = 1;  // 1 before the rotation, 2 after, kExtraCaptureIndex the extra view
  double t_s = 0;
  StereoCapture capture;
  SiteAnalysis analysis;
};

struct SiteChoice {
  int row = -1, col = -1;  // -1: none chosen
  ev::ChosenBy by = ev::ChosenBy::Operator;
  bool recommended = false;  // the cell is the recommended one
  bool inside_largest_region = false;
  double clearance_m = 0;
  bool overridden = false;  // lowered there by an override (the reason is in the log)
  // Why the robot may not be set down there (SiteChosen::failures): each
  // blocks accepting the site; only an override with a reason lowers there.
  std::vector<std::string> failures;
  double cable_m = 0;  // to the nearest cable of either view (infinity: none)
};

// Everything an operator sees of a mission at one moment. Built only by
// apply() (mission_reducer.h) from the mission's events.
struct MissionModel {
  MissionState state = MissionState::Idle;
  double t_s = 0;  // mission time
  std::string operator_name;
  AnalysisParams analysis_params;  // both captures are analysed with these
  double rotation_deg = 45;        // the commanded yaw change between the captures

  std::shared_ptr<const CaptureOutcome> captures[2];
  // The extra view the coverage plan asked for (null: none was needed).
  std::shared_ptr<const CaptureOutcome> extra_capture;
  // Why it was needed (set only when it was).
  std::optional<ev::CoveragePlanned> coverage;
  std::string busy;             // what is being worked on ("Capturing ..."), "" if nothing
  bool capture_failed = false;  // the current capture step's last attempt failed
  double rotation_target_yaw_deg = 0;
  // Cables matched across the rotation, with the measured image rotation.
  std::optional<CableViewComparison> cable_views;
  double measured_rotation_deg = 0;
  // Both captures in one terrain map, in view 2's frame (fused_capture.h);
  // null before both are in, and in missions recorded before maps were fused.
  std::shared_ptr<const CaptureOutcome> fused_map;
  // The site recommendation once both views are compared: on the fused map
  // (view 2's grid in older missions), clear of the cables of both views.
  SiteRecommendation recommended_site;
  SiteChoice site;
  // Re-surveys so far, and where the latest one flew (set once there was one).
  int resurveys = 0;
  std::optional<ev::ResurveyRequested> resurvey_target;
  // The map of the survey before the latest re-survey: the cables it saw are
  // hazards of every later map too (fused_capture.h, OtherCables).
  std::shared_ptr<const CaptureOutcome> earlier_survey_map;
  ev::LowerProgress lower;  // the lowering step's progress

  AlarmList alarms;
  // More than kFloodAlarms alarms arrived within kFloodWindowS (alarm_list.h).
  bool alarm_flood = false;
  VehicleState vehicle;     // the latest telemetry
  double vehicle_t_s = -1;  // its time (-1: none yet)

  // Every tracking sample. A sample's range, offsets and cell are only
  // meaningful when `detected` (its validity flag); when it is not, show
  // them as unknown and use last_fix, with its age.
  std::vector<TrackSampleRecord> track;
  std::optional<TrackSampleRecord> last_fix;  // the latest sample with the marker detected
  bool robot_lost = false;                    // no marker for longer than the mission allows
  double robot_lost_since_s = 0;              // time of the last detection before the loss
  ev::RobotSearch search;                     // the search for the lost robot (phase None: none)
  cv::Mat nadir_frame;                        // the latest tracking frame (may be empty)
  std::shared_ptr<const std::vector<std::uint8_t>> nadir_frame_jpeg;  // as archived
  double nadir_frame_t_s = -1;

  // "in progress", "completed", "aborted" or "interrupted" (quit mid-mission),
  // as the missions table has it.
  std::string outcome = "in progress";

  std::vector<MissionEvent> log;  // every event but samples and frames

  // Capture 1, 2 or kExtraCaptureIndex; nullptr for any other index.
  const CaptureOutcome* capture(int index) const {
    if (index == kExtraCaptureIndex) return extra_capture.get();
    return index == 1 || index == 2 ? captures[index - 1].get() : nullptr;
  }
  // The analysis the site is chosen on and the robot tracked over: the
  // fused map, else (older missions, or before both captures) the latest capture.
  const CaptureOutcome* site_capture() const {
    if (fused_map) return fused_map.get();
    return captures[1] ? captures[1].get() : captures[0].get();
  }
};

}  // namespace nadir
