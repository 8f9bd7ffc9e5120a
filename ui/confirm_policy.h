// What the console asks before a risky action, without a window: which
// primary actions need a hold (they lower the robot or end the mission),
// what the Finish confirmation must warn about, what the override dialog
// lists, and when quitting must ask.
#pragma once

#include <string>
#include <vector>

#include "mission/mission_model.h"

namespace nadir::ui {

// The step's primary action lowers the robot (accept site) or ends the
// mission (finish): Enter alone never does it, a hold does.
bool primary_needs_hold(const MissionModel& model);

// What Finish must say first: the tag not acquired, the robot lost, warnings
// open (empty: nothing to warn about).
std::vector<std::string> finish_warnings(const MissionModel& model);

// What the override dialog lists besides the blocking checks.
struct OverrideReview {
  std::vector<std::string> blocking;  // site_blockers
  std::vector<std::string> cautions;  // open cautions and advisories
  std::vector<std::string> missing;   // data the site checks could not use
};
OverrideReview override_review(const MissionModel& model);

// Empty or only white space: not a reason.
bool is_blank(const std::string& text);

// Quitting now leaves a mission half done: ask first (a live mission that
// has started and not ended).
bool quit_needs_confirmation(const MissionModel& model, bool live);

}  // namespace nadir::ui
