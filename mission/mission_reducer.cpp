// The reducer: one case per event kind, each a few assignments. No I/O, no
// clock, no devices: the same events always give the same model.
#include "mission/mission_reducer.h"

#include <algorithm>
#include <type_traits>

namespace nadir {
namespace {

struct Reducer {
  MissionModel& m;
  const MissionEvent& e;

  void operator()(const ev::MissionOpened& o) {
    m.operator_name = o.operator_name;
    m.analysis_params = o.analysis;
    m.rotation_deg = o.rotation_deg;
  }
  void operator()(const ev::StateChanged& s) {
    m.state = s.to;
    if (s.to == MissionState::Done) m.outcome = "completed";
    if (s.to == MissionState::Aborted) m.outcome = "aborted";
  }
  void operator()(const ev::CaptureStarted& c) {
    m.busy = capture_busy_text(c.capture_index);
    m.capture_failed = false;
  }
  void operator()(const ev::CaptureFailed&) {
    m.busy.clear();
    m.capture_failed = true;
  }
  void operator()(const ev::CaptureAnalysed& c) {
    m.busy.clear();
    m.capture_failed = false;
    if (c.outcome && c.capture_index >= 1 && c.capture_index <= 2)
      m.captures[c.capture_index - 1] = c.outcome;
    if (c.outcome && c.capture_index == kExtraCaptureIndex) m.extra_capture = c.outcome;
  }
  void operator()(const ev::RotationCommanded& r) { m.rotation_target_yaw_deg = r.target_yaw_deg; }
  void operator()(const ev::CoveragePlanned& p) { m.coverage = p; }
  // The survey starts over: what it found stays in the log and the archive,
  // the model waits for the new captures.
  void operator()(const ev::ResurveyRequested& r) {
    m.resurveys = r.round;
    m.resurvey_target = r;
    if (m.fused_map) m.earlier_survey_map = m.fused_map;  // its cables stay hazards
    for (auto& c : m.captures) c.reset();
    m.extra_capture.reset();
    m.coverage.reset();
    m.cable_views.reset();
    m.fused_map.reset();
    m.recommended_site = {};
    m.site = {};
  }
  void operator()(const ev::SiteProposed& p) {
    m.measured_rotation_deg = p.measured_rotation_deg;
    m.cable_views = p.cable_views;
    m.recommended_site = p.recommendation;
    m.fused_map = p.fused_map;
  }
  void operator()(const ev::SiteChosen& c) {
    m.site = {c.row,         c.col, c.by,       c.recommended, c.inside_largest_region,
              c.clearance_m, false, c.failures, c.cable_m};
  }
  void operator()(const ev::SiteOverridden&) { m.site.overridden = true; }
  void operator()(const ev::LowerProgress& l) { m.lower = l; }
  void operator()(const ev::AlarmRaised& r) {
    const Alarm* open = m.alarms.find(r.alarm_id);
    Alarm a = open && r.repeat ? *open : Alarm{};
    if (!open || !r.repeat) {
      a.id = r.alarm_id;
      a.key = r.key;
      a.severity = r.severity;
      a.raised_t_s = e.t_s;
      a.blocks_progress = r.blocks;
    }
    a.text = e.text;
    a.count = r.count;
    a.last_raised_t_s = e.t_s;
    a.cleared = false;  // the condition is back
    m.alarms.restore(a);
    m.alarms.note_arrival(e.t_s);
  }
  void operator()(const ev::AlarmAcknowledged& k) { m.alarms.acknowledge(k.alarm_id, k.by, e.t_s); }
  void operator()(const ev::AlarmCleared& c) { m.alarms.clear(c.alarm_id, e.t_s); }
  void operator()(const ev::AlarmShelved& s) {
    m.alarms.shelve(s.alarm_id, s.by, s.reason, s.until_t_s);
  }
  void operator()(const ev::AlarmUnshelved& u) { m.alarms.unshelve(u.alarm_id); }
  void operator()(const ev::OperatorDecision& d) {
    if (d.decision == ev::Decision::Interrupt || d.decision == ev::Decision::CloseInterrupted)
      m.outcome = "interrupted";
  }
  void operator()(const ev::OperatorChanged& o) { m.operator_name = o.to; }
  void operator()(const ev::SettingsChanged& s) { m.analysis_params = s.analysis; }
  void operator()(const ev::Telemetry& t) {
    m.vehicle = t.vehicle;
    m.vehicle_t_s = e.t_s;
  }
  void operator()(const ev::TrackSample& s) {
    m.track.push_back(s.sample);
    if (s.sample.detected) m.last_fix = s.sample;
    if (!s.frame.empty()) {
      m.nadir_frame = s.frame;
      m.nadir_frame_t_s = e.t_s;
    }
  }
  void operator()(const ev::NadirFrame& f) {
    if (!f.jpeg && f.image.empty()) return;
    m.nadir_frame = f.image;  // empty when read back: the views decode the JPEG
    m.nadir_frame_jpeg = f.jpeg;
    m.nadir_frame_t_s = e.t_s;
  }
  void operator()(const ev::TrackLost& l) {
    m.robot_lost = true;
    m.robot_lost_since_s = l.since_s;
  }
  void operator()(const ev::TrackRegained&) { m.robot_lost = false; }
  void operator()(const ev::RobotSearch& s) { m.search = s; }

  // Kinds that only go into the log: the text says it all.
  void operator()(const ev::SiteRefused&) {}
  void operator()(const ev::SiteAccepted&) {}
  void operator()(const ev::MissionResumed&) {}
  void operator()(const ev::LinkReport&) {}
  void operator()(const ev::Note&) {}
};

}  // namespace

std::string capture_busy_text(int capture_index) {
  if (capture_index == kExtraCaptureIndex)
    return "Capturing the extra stereo pair (for the orientations both views missed) and "
           "analysing it";
  return "Capturing stereo pair " + std::to_string(capture_index) + " and analysing it";
}

void apply(MissionModel& m, const MissionEvent& e) {
  m.t_s = std::max(m.t_s, e.t_s);
  std::visit(Reducer{m, e}, e.what);
  // Every event moves the clock (telemetry at 10 Hz): the flood ends on time.
  m.alarm_flood = m.alarms.arrivals_within(m.t_s, kFloodWindowS) > kFloodAlarms;
  if (is_logged(e.what)) m.log.push_back(e);
}

}  // namespace nadir
