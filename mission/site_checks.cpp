// The checks a chosen site must pass before the robot is lowered there.
#include "mission/site_checks.h"

namespace nadir {

std::vector<std::string> site_blockers(const MissionModel& m) {
  std::vector<std::string> blockers;
  if (!m.capture(1) || !m.capture(2)) blockers.push_back("both captures must be analysed first");
  if (m.site.row < 0)
    blockers.push_back("no site chosen");
  else if (m.analysis_params.site.room_on_acceptable_cells && !m.site.inside_largest_region)
    blockers.push_back("the chosen cell is outside the largest traversable region");
  for (const std::string& f : m.site.failures) blockers.push_back("site: " + f);
  if (!link_usable(m.vehicle)) blockers.push_back("vehicle: " + link_unusable_reason(m.vehicle));
  for (const Alarm* a : m.alarms.unacknowledged())
    if (a->blocks_progress) blockers.push_back("unacknowledged: " + a->text);
  return blockers;
}

}  // namespace nadir
