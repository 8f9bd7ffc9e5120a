// Mission events: everything that happens in a mission, one struct per kind.
// The live mission records them and applies them to its model
// (mission_reducer.h); replay decodes the archived ones and applies the same
// function, so the operator's console and the supervisor's replay show one
// model. The JSON form of each kind is in mission_events.cpp (one place to
// add a kind, one place that interprets it).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "engine/analysis/analysis_params.h"
#include "engine/cables/cable_views.h"
#include "engine/common/expected.h"
#include "engine/terrain/site.h"
#include "mission/alarm_list.h"
#include "mission/mission_records.h"
#include "mission/mission_state.h"
#include "mission/vehicle_link.h"

namespace nadir {

struct CaptureOutcome;

namespace ev {

// The mission's parameters and operator, from the missions table (the first
// event of every mission, synthesised from MissionInfo when replaying).
struct MissionOpened {
  std::string operator_name;
  AnalysisParams analysis;
  double rotation_deg = 45;
};
struct StateChanged {
  MissionState from = MissionState::Idle, to = MissionState::Idle;
};
struct CaptureStarted {
  int capture_index = 1;
};
struct CaptureFailed {
  int capture_index = 1;
  std::string reason;
};
// A capture and its analysis, stored as capture and analysis records. The
// outcome is resolved from those records when an archive is read.
struct CaptureAnalysed {
  int capture_index = 1;
  std::uint64_t capture_seq = 0, analysis_seq = 0;  // 0: unknown (old archives)
  std::shared_ptr<const CaptureOutcome> outcome;
};
struct RotationCommanded {
  double target_yaw_deg = 0;
};
// The measured yaws of the captures leave cable orientations that every
// view is blind to (coverage_plan.h): the mission turns to extra_yaw_deg and
// captures once more.
struct CoveragePlanned {
  std::vector<double> capture_yaws_deg;                  // as measured at each capture
  double blind_half_width_deg = 0;                       // the detector's cone (MissionConfig)
  std::vector<std::pair<double, double>> uncovered_deg;  // [from, to) world orientations
  double extra_yaw_deg = 0;
};
// No site passed (or the operator wants a better look): the UAV flies to
// hover over (east_m, north_m) and the survey starts over from there.
struct ResurveyRequested {
  double east_m = 0, north_m = 0;  // world position to hover over
  int row = -1, col = -1;          // the cell of the old map it is over
  int round = 1;                   // 1 = the first re-survey
  std::string reason;
};
// Both captures compared: the cables matched across the measured rotation
// and the site the console proposes from both views.
struct SiteProposed {
  double measured_rotation_deg = 0;
  CableViewComparison cable_views;
  SiteRecommendation recommendation;
  // The terrain map of both views the recommendation is on (fused_capture.h).
  // Not stored: the archive marks that there was one ("fused_map": true) and
  // its reader fuses the stored captures again. nullptr in missions recorded
  // before maps were fused: their site was chosen on view 2's grid.
  std::shared_ptr<const CaptureOutcome> fused_map;
  bool has_fused_map = false;  // what the archive says
};
enum class ChosenBy { Recommendation, Operator };
struct SiteChosen {
  int row = -1, col = -1;
  ChosenBy by = ChosenBy::Operator;
  bool recommended = false;  // the cell is the recommended one
  bool inside_largest_region = false;
  double clearance_m = 0;
  // The site's measures when chosen (assess_site; archives before the
  // footprint was judged have none of them: no failures, zeros).
  std::vector<std::string> failures;  // the rules the site breaks
  double cable_m = 0;                 // to the nearest cable of either view
  double footprint_radius_m = 0;      // the room the robot needs all round
  double tilt_deg = 0, step_m = 0;    // the ground under that disc
};
struct SiteRefused {
  std::vector<std::string> blockers;
};
struct SiteAccepted {
  int row = -1, col = -1;
};
struct SiteOverridden {
  std::string reason;
  std::vector<std::string> overridden;  // the checks that failed
  int row = -1, col = -1;
};
// Paused: the vehicle stopped taking commands while paying out (it left
// GUIDED); the operator confirms before the tether is paid out again.
enum class LowerPhase { None, MovingToSite, PayingOut, Paused, TouchedDown };
struct LowerProgress {
  LowerPhase phase = LowerPhase::None;
  double site_east_m = 0, site_north_m = 0;  // world frame
  double distance_m = 0;                     // to the site when the move began
  double tether_m = 0;
};
struct AlarmRaised {
  int alarm_id = 0;
  std::string key;  // see alarm_keys.h
  AlarmSeverity severity = AlarmSeverity::Caution;
  bool blocks = false;
  bool repeat = false;  // an open alarm of the same key counted up
  int count = 1;
};
struct AlarmAcknowledged {
  int alarm_id = 0;
  std::string by;
};
// The alarm's condition went away (the text says why); it may still wait
// for its acknowledgement.
struct AlarmCleared {
  int alarm_id = 0;
};
// Out of the operator's way until until_t_s (mission time), with a reason.
struct AlarmShelved {
  int alarm_id = 0;
  std::string by, reason;
  double until_t_s = 0;
};
struct AlarmUnshelved {  // the shelving expired or was lifted
  int alarm_id = 0;
};
enum class Decision {
  Start,
  RetryCapture,
  RetryRotation,
  ResumeLowering,
  Finish,
  Abort,
  CloseInterrupted,
  Interrupt,       // the console was quit mid-mission
  TakeOverSearch,  // the operator stopped the search for a lost robot
  RetryMove        // the re-survey's move, commanded again after its timeout
};
struct OperatorDecision {
  Decision decision = Decision::Start;
  std::string reason;  // Abort, Interrupt, a Finish despite open concerns
  // What the operator decided despite (Finish: "the robot's tag is not
  // acquired", "warning open: ..."); empty when nothing stood against it.
  std::vector<std::string> facts = {};
};
struct OperatorChanged {
  std::string from, to;
};
struct SettingsChanged {
  AnalysisParams analysis;
};
// The vehicle as the console shows it (pose, attitude, tether, robot, link).
struct Telemetry {
  VehicleState vehicle;
};
struct TrackSample {
  TrackSampleRecord sample;
  cv::Mat frame;  // the live frame, for the console; not archived with the sample
};
// A nadir camera frame kept in the archive (a few per second while tracking).
struct NadirFrame {
  std::shared_ptr<const std::vector<std::uint8_t>> jpeg;
  cv::Mat image;  // the frame that was encoded (live); empty when read back
};
struct TrackLost {
  double since_s = 0;  // mission time of the last detection
  // Where the robot was then (world frame): the search is centred there.
  bool position_known = false;
  double east_m = 0, north_m = 0;
};
// The search for a lost robot (robot_search.h): the UAV holds over the last
// fix, then flies an expanding square around it, one leg at a time, until
// the marker is found again, the pattern is flown, or the operator takes over.
enum class SearchPhase { None, Holding, Leg, Exhausted, Ended };
struct RobotSearch {
  SearchPhase phase = SearchPhase::None;
  int leg = 0;                                   // 1.. while flying legs
  int legs = 0;                                  // of the pattern
  double centre_east_m = 0, centre_north_m = 0;  // world frame
  double target_east_m = 0, target_north_m = 0;  // where the UAV is going now
};
struct TrackRegained {};
// What the vehicle link did: a command sent, acknowledged, rejected, timed
// out or refused; the link lost or regained; the vehicle's mode or message.
struct LinkReport {
  VehicleLinkEvent event;
};
struct MissionResumed {
  MissionState state = MissionState::Idle;
};
struct Note {};  // anything else worth keeping; the event's text says it

}  // namespace ev

using EventPayload =
    std::variant<ev::MissionOpened, ev::StateChanged, ev::CaptureStarted, ev::CaptureFailed,
                 ev::CaptureAnalysed, ev::RotationCommanded, ev::CoveragePlanned, ev::SiteProposed,
                 ev::ResurveyRequested, ev::SiteChosen, ev::SiteRefused, ev::SiteAccepted,
                 ev::SiteOverridden, ev::LowerProgress, ev::AlarmRaised, ev::AlarmAcknowledged,
                 ev::AlarmCleared, ev::AlarmShelved, ev::AlarmUnshelved, ev::OperatorDecision,
                 ev::OperatorChanged, ev::SettingsChanged, ev::Telemetry, ev::TrackSample,
                 ev::NadirFrame, ev::TrackLost, ev::TrackRegained, ev::RobotSearch, ev::LinkReport,
                 ev::MissionResumed, ev::Note>;

struct MissionEvent {
  double t_s = 0;  // mission time
  std::string wall_time_utc;
  MissionState state = MissionState::Idle;  // when it happened
  std::string text;                         // what the operator was told
  EventPayload what;
};

// The stable name of an event's kind, as the archive stores it ("state_changed").
const char* event_kind_name(const EventPayload& what);
// The broad class the log shows beside an event.
EventKind event_category(const EventPayload& what);
// Whether the event belongs in the mission log (samples and frames do not).
bool is_logged(const EventPayload& what);

// The events table's row for an event (kind, state, text, versioned JSON).
// Telemetry, track samples, frames and capture blobs have tables of their
// own; their rows are made by the store from the payload.
EventRecord encode_event(const MissionEvent& event);
// An events-table row back to an event. Rows written before typed events
// (no "v" in the JSON) are read by legacy_events.h instead.
Expected<MissionEvent> decode_event(const EventRecord& record);

// The current JSON version of the events' data.
inline constexpr int kEventFormatVersion = 2;

}  // namespace nadir
