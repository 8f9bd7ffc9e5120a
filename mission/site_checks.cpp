// The checks a chosen site must pass before the robot is lowered there.
#include "mission/site_checks.h"

#include <cstdio>

#include "mission/cross_view_site.h"

namespace nadir {

std::vector<std::string> site_blockers(const MissionModel& m) {
  std::vector<std::string> blockers;
  if (!m.capture(1) || !m.capture(2)) blockers.push_back("both captures must be analysed first");
  if (m.site.row < 0)
    blockers.push_back("no site chosen");
  else if (!m.site.inside_largest_region)
    blockers.push_back("the chosen cell is outside the largest traversable region");
  if (!link_usable(m.vehicle)) blockers.push_back("vehicle: " + link_unusable_reason(m.vehicle));
  for (const Alarm* a : m.alarms.unacknowledged())
    if (a->blocks_progress) blockers.push_back("unacknowledged: " + a->text);
  return blockers;
}

std::optional<CableCaution> cable_caution(const MissionModel& m, const MissionConfig& config,
                                          int row, int col) {
  if (!m.capture(1) || !m.capture(2) || !m.cable_views) return std::nullopt;
  const double d = nearest_cable_m(m, row, col);
  if (d >= config.min_cable_distance_m) return std::nullopt;
  char text[160];
  std::snprintf(text, sizeof text, "Chosen cell (%d, %d) is %.2f m from a cable (keep %.2f m)", row,
                col, d, config.min_cable_distance_m);
  return CableCaution{d, text};
}

}  // namespace nadir
