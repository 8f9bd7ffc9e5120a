// How a mission ends besides an abort: finished at Track (plainly, or
// despite open concerns, recorded with them) or interrupted by quitting.
#include "mission/finish_checks.h"
#include "mission/mission.h"

namespace nadir {
namespace {

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& s : items) text += (text.empty() ? "" : "; ") + s;
  return text;
}

}  // namespace

bool Mission::finish() {
  if (model_.state != MissionState::Track || model_.outcome == "interrupted") return false;
  const std::vector<std::string> concerns = finish_concerns(model_);
  if (!concerns.empty()) {
    record("Finishing needs the operator's decision: " + joined(concerns), ev::Note{});
    return false;
  }
  finish_mission({});
  return true;
}

bool Mission::finish_despite_concerns() {
  if (model_.state != MissionState::Track || model_.outcome == "interrupted") return false;
  finish_mission(finish_concerns(model_));
  return true;
}

void Mission::finish_mission(std::vector<std::string> facts) {
  const std::string text = model_.operator_name + " finished the mission" +
                           (facts.empty() ? std::string() : " despite: " + joined(facts));
  record(text, ev::OperatorDecision{ev::Decision::Finish, "", std::move(facts)});
  fire(Trigger::Finish, "Mission completed");
}

bool Mission::interrupt(const std::string& reason) {
  if (mission_id_ < 0 || is_terminal(model_.state) || model_.outcome == "interrupted") return false;
  devices_.vehicle->command_lower(false);  // nothing may go on paying out unattended
  record(model_.operator_name + " quit the console mid-mission" +
             (reason.empty() ? std::string() : ": " + reason),
         ev::OperatorDecision{ev::Decision::Interrupt, reason});
  store_.end_mission(mission_id_, "interrupted", wall_time_utc_now());
  return true;
}

}  // namespace nadir
