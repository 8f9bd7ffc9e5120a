// The words of each step.
#include "mission/step_guidance.h"

#include <cmath>
#include <cstdio>

#include "mission/alarm_keys.h"
#include "mission/finish_checks.h"
#include "mission/site_checks.h"
#include "mission/text_format.h"

namespace nadir {
namespace {

// ROBOT LOST: what the UAV is doing about it.
std::string lost_robot_text(const MissionModel& m) {
  const double ago_s = m.last_fix ? m.t_s - m.last_fix->t_s : m.t_s - m.robot_lost_since_s;
  const std::string lost = format("ROBOT LOST (last fix %.1f s ago): ", ago_s);
  switch (m.search.phase) {
    case ev::SearchPhase::Holding:
      return lost + "the UAV holds over the last fix, then searches around it.";
    case ev::SearchPhase::Leg:
      return lost + format("the UAV is searching, leg %.0f of %.0f.", m.search.leg, m.search.legs);
    case ev::SearchPhase::Exhausted:
      return lost +
             "the search found nothing; take over: drive the robot back into view or fly the UAV.";
    case ev::SearchPhase::Ended:
      return lost + "the operator has taken over the search.";
    case ev::SearchPhase::None:
      break;
  }
  return lost + "no search.";
}

bool alarm_open(const MissionModel& m, const std::string& key) {
  for (const Alarm* a : m.alarms.unacknowledged())
    if (a->key == key) return true;
  return false;
}

// What the archive holds at the end; not "every step" while its writes fail.
std::string archive_sentence(const MissionModel& m, const std::string& holds) {
  if (m.alarms.active_with_key(alarm_key::kArchiveFailing))
    return "The archive cannot be written (see the alarm): the steps since the failure are not "
           "stored; they are retried until you quit.";
  return "The archive holds " + holds;
}

StepGuidance capture_guidance(const MissionModel& m, int index) {
  StepGuidance g;
  g.title = index == 1                    ? "1. Capture"
            : index == kExtraCaptureIndex ? "3. Recapture: extra view"
                                          : "3. Recapture";
  if (!m.busy.empty()) {
    g.instruction = m.busy + ". Hold the hover.";
  } else {
    g.instruction = "The capture failed. Check the stereo cameras, then retry.";
    g.primary_label = "Retry capture";
    g.primary_enabled = true;
  }
  g.next = index == 1 ? "Rotate the UAV 45 deg to reveal cables parallel to the baseline"
                      : "Choose the deployment site";
  return g;
}

// The extra view's turn: why it is flown, from the coverage plan's event.
StepGuidance extra_rotate_guidance(const MissionModel& m) {
  StepGuidance g;
  g.title = "3. Recapture: turning for an extra view";
  g.instruction = format(
      "Both views were blind to some cable orientations: turning to yaw %.1f "
      "deg (now %.1f deg) for a third view.",
      m.rotation_target_yaw_deg, m.vehicle.pose.yaw_deg);
  if (alarm_open(m, alarm_key::kYawTimeout)) {
    g.blocking.push_back("the vehicle did not reach the commanded yaw");
    g.primary_label = "Re-command rotation";
    g.primary_enabled = true;
  }
  g.next = "Capture the extra view";
  return g;
}

StepGuidance reposition_guidance(const MissionModel& m) {
  StepGuidance g;
  g.title = "1. Re-survey: flying to the new point";
  if (m.resurvey_target) {
    const double to_go_m = std::hypot(m.resurvey_target->east_m - m.vehicle.pose.east_m,
                                      m.resurvey_target->north_m - m.vehicle.pose.north_m);
    g.instruction =
        format("Re-survey %.0f: %.2f m to go to hover over cell (%.0f, %.0f) of the old map.",
               m.resurvey_target->round, to_go_m, m.resurvey_target->row, m.resurvey_target->col);
  }
  if (alarm_open(m, alarm_key::kRepositionTimeout)) {
    g.blocking.push_back("the vehicle did not reach the re-survey point");
    g.primary_label = "Re-command the move";
    g.primary_enabled = true;
  }
  g.next = "Capture the terrain again from there";
  return g;
}

StepGuidance site_guidance(const MissionModel& m) {
  StepGuidance g;
  g.title = "4. Choose site";
  g.blocking = site_blockers(m);
  if (m.site.row >= 0)
    g.instruction = "Site: cell (" + std::to_string(m.site.row) + ", " +
                    std::to_string(m.site.col) + ")" +
                    (m.site.recommended ? format(", recommended, %.2f m clear", m.site.clearance_m)
                                        : std::string(", chosen by you")) +
                    ". Accept it, or click another cell.";
  else
    g.instruction = "No site recommended. Click a cell to see what it lacks.";
  if (!g.blocking.empty()) g.instruction += " Acknowledge the warnings or override with a reason.";
  if (m.site.row < 0 && m.recommended_site.promising_row >= 0)
    g.instruction += " Or re-survey (R): fly over the place that came nearest and look again.";
  else if (!g.blocking.empty())
    g.instruction += " Or re-survey (R) over the selected cell.";
  g.next = "Lower the robot on the tether";
  g.primary_label = "Accept site";
  g.primary_enabled = g.blocking.empty();
  return g;
}

StepGuidance live_guidance(const MissionModel& m) {
  StepGuidance g;
  switch (m.state) {
    case MissionState::Idle:
      g = {"Start",
           "Hover over the survey area, then start the mission.",
           {},
           "Capture a stereo view of the terrain",
           "Start mission",
           true};
      break;
    case MissionState::Capture1:
      g = capture_guidance(m, 1);
      break;
    case MissionState::Rotate:
      g.title = "2. Rotate";
      g.instruction = format("Rotating: yaw %.1f deg, commanded %.1f deg.", m.vehicle.pose.yaw_deg,
                             m.rotation_target_yaw_deg);
      if (alarm_open(m, alarm_key::kYawTimeout)) {
        g.blocking.push_back("the vehicle did not reach the commanded yaw");
        g.primary_label = "Re-command rotation";
        g.primary_enabled = true;
      }
      g.next = "Recapture from the new heading";
      break;
    case MissionState::Capture2:
      g = capture_guidance(m, 2);
      break;
    case MissionState::Rotate3:
      g = extra_rotate_guidance(m);
      break;
    case MissionState::Capture3:
      g = capture_guidance(m, kExtraCaptureIndex);
      break;
    case MissionState::ChooseSite:
      g = site_guidance(m);
      break;
    case MissionState::Reposition:
      g = reposition_guidance(m);
      break;
    case MissionState::Lower:
      g.title = "5. Lower";
      g.instruction = format("Lowering the robot: %.2f m of tether out, altitude %.2f m.",
                             m.vehicle.pose.tether_m, m.vehicle.pose.altitude_m);
      g.next = "Track the robot from the nadir camera";
      break;
    case MissionState::Track:
      g.title = "6. Track";
      g.instruction =
          m.robot_lost ? lost_robot_text(m)
          : m.track.empty() || !m.track.back().detected
              ? std::string("Looking for the robot's marker.")
              : format("Robot at %.2f m, offset %.2f m. Keep it in view.", m.track.back().range_m,
                       std::hypot(m.track.back().north_m, m.track.back().east_m));
      for (const std::string& c : finish_concerns(m))
        g.blocking.push_back("finishing now is your decision: " + c);
      g.next = "Finish the mission";
      g.primary_label = "Finish mission";
      g.primary_enabled = true;
      break;
    case MissionState::Done:
      g = {"Done", "Mission completed. " + archive_sentence(m, "every step."), {}, "", "", false};
      break;
    case MissionState::Aborted:
      g = {"Aborted", "Mission aborted. " + archive_sentence(m, "every step up to the abort."),
           {},        "",
           "",        false};
      break;
  }
  return g;
}

// The replay's words: what the mission was doing, not what to press.
// (lost_robot_text is shared: it says what the UAV does.)
std::string replay_instruction(const MissionModel& m) {
  switch (m.state) {
    case MissionState::Idle:
      return "The mission had not started yet.";
    case MissionState::Capture1:
    case MissionState::Capture2:
    case MissionState::Capture3:
      return m.busy.empty() ? "The capture had failed; the operator was asked to retry."
                            : m.busy + ".";
    case MissionState::Rotate3:
      return format(
          "Turning for an extra view (both views were blind to some cable "
          "orientations): yaw %.1f deg, commanded %.1f deg.",
          m.vehicle.pose.yaw_deg, m.rotation_target_yaw_deg);
    case MissionState::Rotate:
      return format("Rotating: yaw %.1f deg, commanded %.1f deg.", m.vehicle.pose.yaw_deg,
                    m.rotation_target_yaw_deg);
    case MissionState::ChooseSite:
      return m.site.row >= 0
                 ? "The site on screen: cell (" + std::to_string(m.site.row) + ", " +
                       std::to_string(m.site.col) + ")" +
                       (m.site.by == ev::ChosenBy::Recommendation ? ", the recommendation."
                                                                  : ", chosen by the operator.")
                 : std::string("No site was chosen yet.");
    case MissionState::Reposition:  // a re-survey always has a reason (Mission::resurvey)
      return "Flying to a re-survey point" +
             (m.resurvey_target ? ": " + m.resurvey_target->reason : std::string()) + ".";
    case MissionState::Lower:
      return format("Lowering the robot: %.2f m of tether out, altitude %.2f m.",
                    m.vehicle.pose.tether_m, m.vehicle.pose.altitude_m);
    case MissionState::Track:
      if (m.robot_lost) return lost_robot_text(m);
      return m.track.empty() || !m.track.back().detected
                 ? std::string("Looking for the robot's marker.")
                 : format("Robot at %.2f m, offset %.2f m.", m.track.back().range_m,
                          std::hypot(m.track.back().north_m, m.track.back().east_m));
    default:
      return "";
  }
}

}  // namespace

StepGuidance step_guidance(const MissionModel& m, GuidanceMode mode) {
  StepGuidance g = live_guidance(m);
  if (mode == GuidanceMode::Replay && !is_terminal(m.state)) {
    g.instruction = replay_instruction(m);
    g.primary_label.clear();
    g.primary_enabled = false;
  }
  return g;
}

}  // namespace nadir
