// The summary of a headless mission (`nadir-cli mission`): the outcome, the
// site, the cables of each view and the tracking quality, as JSON (--json)
// and as lines on the terminal.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "mission/mission.h"

namespace nadir::cli {

// The model's outcome, or "no_safe_site" when the scripted operator aborted
// at Choose site because no site was proposed.
std::string summary_outcome(const MissionModel& m);

nlohmann::json summary_json(const Mission& mission, const std::string& archive);
void print_summary(const nlohmann::json& summary);

}  // namespace nadir::cli
