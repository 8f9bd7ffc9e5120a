// The scripted operator's decisions, one step at a time.
#include "mission/auto_operator.h"

#include "mission/finish_checks.h"

namespace nadir {

AutoOperator::AutoOperator(Mission& mission, Drive drive, AutoOperatorScript script)
    : mission_(mission), drive_(std::move(drive)), script_(std::move(script)) {}

void AutoOperator::act() {
  const MissionModel& m = mission_.model();
  acknowledge_read_alarms();
  switch (m.state) {
    case MissionState::Idle:
      mission_.start();
      break;
    case MissionState::Capture1:
    case MissionState::Capture2:
    case MissionState::Capture3:
    case MissionState::Rotate:
    case MissionState::Rotate3:
    case MissionState::Reposition:
      if (m.alarms.unacknowledged().empty()) mission_.confirm();  // retry after a failure
      break;
    case MissionState::ChooseSite:
      if (m.site.row < 0 && m.resurveys < script_.max_resurveys &&
          m.recommended_site.promising_row >= 0) {
        mission_.resurvey("scripted: no safe site; a closer look at the place that came nearest");
      } else if (m.site.row < 0) {
        mission_.abort("no traversable site to deploy on");
      } else if (m.alarms.unacknowledged().empty()) {
        mission_.accept_site();
      }
      break;
    case MissionState::Track:
      drive_along_path();
      break;
    default:
      break;
  }
}

void AutoOperator::acknowledge_read_alarms() {
  const MissionModel& m = mission_.model();
  for (const Alarm* a : m.alarms.unacknowledged())
    if (m.t_s - a->last_raised_t_s >= script_.read_alarm_s) mission_.acknowledge(a->id);
}

void AutoOperator::drive_along_path() {
  const double t = mission_.model().t_s;
  if (track_started_s_ < 0) track_started_s_ = t;
  double elapsed = t - track_started_s_;
  for (const DriveSegment& s : script_.path) {
    if (elapsed < s.duration_s) {
      if (drive_) drive_(s.forward_m_s, s.turn_deg_s);
      break;
    }
    elapsed -= s.duration_s;
  }
  if (t - track_started_s_ >= script_.track_duration_s) {
    if (drive_) drive_(0, 0);
    // The script always ends here; with concerns open that is its explicit
    // decision, recorded with them.
    if (finish_concerns(mission_.model()).empty())
      mission_.finish();
    else
      mission_.finish_despite_concerns();
  }
}

}  // namespace nadir
