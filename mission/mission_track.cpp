// The Track step's samples and what follows from them: one unsafe-move
// alarm per episode, and for a lost robot the ROBOT LOST warning, the hold
// over the last fix and the search (robot_search.h) until the marker is
// found again or the operator takes over.
#include "mission/alarm_keys.h"
#include "mission/mission.h"
#include "mission/robot_cell.h"
#include "mission/text_format.h"

namespace nadir {

void Mission::record_track_sample(const TrackObservation& obs) {
  TrackSampleRecord s;
  s.t_s = now_s();
  s.detected = obs.detected;
  // Without the marker there is no range, offset or cell: `detected` is the
  // sample's validity flag, and the fields stay at their defaults.
  if (obs.detected) {
    s.range_m = obs.range_m;
    s.offset_x_m = obs.offset_x_m;
    s.offset_y_m = obs.offset_y_m;
    s.north_m = obs.north_m;
    s.east_m = obs.east_m;
    s.command_north_m = obs.command_north_m;  // sent only with a fix (collect_track)
    s.command_east_m = obs.command_east_m;
    const RobotCell cell =
        locate_robot_cell(*model_.site_capture(), vehicle_.pose, obs.north_m, obs.east_m);
    s.cell_row = cell.row;
    s.cell_col = cell.col;
    s.heading_deg = obs.heading_deg;
  }
  record("", ev::TrackSample{s, obs.frame_bgr});
  if (obs.detected) {
    last_detection_s_ = s.t_s;
    last_fix_ = {vehicle_.pose.east_m + obs.east_m, vehicle_.pose.north_m + obs.north_m};
    last_fix_known_ = true;
    if (model_.robot_lost) on_robot_found();
  } else if (!model_.robot_lost && s.t_s - last_detection_s_ > config_.track_lost_after_s) {
    on_robot_lost(last_detection_s_);
  }
  update_unsafe_episode();
}

void Mission::update_unsafe_episode() {
  const EpisodeStep step = unsafe_episodes_.observe(model_);
  if (step.kind == EpisodeStep::Kind::Raise)
    raise_alarm(alarm_key::kUnsafeMove, AlarmSeverity::Warning, step.text);
  else if (step.kind == EpisodeStep::Kind::Clear)
    clear_alarm(alarm_key::kUnsafeMove, step.text);
}

void Mission::on_robot_lost(double since_s) {
  const double for_s = now_s() - since_s;
  record(format("Robot lost: no marker for %.1f s", for_s),
         ev::TrackLost{since_s, last_fix_known_, last_fix_.east_m, last_fix_.north_m});
  raise_alarm(alarm_key::kTrackLost, AlarmSeverity::Warning,
              format("ROBOT LOST: no marker for %.1f s; the UAV holds over the last fix, then "
                     "searches",
                     for_s));
  // Never seen since touch-down: it is below where the UAV lowered it.
  const WorldPoint centre =
      last_fix_known_ ? last_fix_ : WorldPoint{vehicle_.pose.east_m, vehicle_.pose.north_m};
  act_on_search(search_.start(now_s(), centre));
}

void Mission::on_robot_found() {
  record("Robot's marker found again", ev::TrackRegained{});
  act_on_search(search_.stop("Robot found again: the search ends and the UAV centres over it"));
  clear_alarm(alarm_key::kTrackLost, "Robot's marker found again");
}

void Mission::act_on_search(const RobotSearch::Action& action) {
  if (action.event) record(action.text, *action.event);
  // Only through move_to, and only while the link takes commands.
  if (action.move && link_ready())
    devices_.vehicle->command_move_to(action.target.north_m, action.target.east_m);
}

bool Mission::take_over_search() {
  if (!search_.active() || model_.state != MissionState::Track) return false;
  record(model_.operator_name + " took over the search for the robot",
         ev::OperatorDecision{ev::Decision::TakeOverSearch, ""});
  act_on_search(search_.stop("Search stopped by the operator; the UAV holds where it is"));
  if (link_ready()) devices_.vehicle->command_move_to(vehicle_.pose.north_m, vehicle_.pose.east_m);
  return true;
}

}  // namespace nadir
