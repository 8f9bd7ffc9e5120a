// Cables seen only before the rotation become hazards of the site chosen after it.
#include "mission/cross_view_site.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/analysis/cable_ground.h"
#include "mission/fused_capture.h"
#include "mission/robot_cell.h"

namespace nadir {

GroundPoint transfer_ground_point(const CaptureOutcome& from, const CaptureOutcome& to,
                                  GroundPoint p) {
  const std::array<double, 3> q = capture_to_capture(from, to).apply(p.x_m, p.y_m, 0);
  return {q[0], q[1]};
}

std::vector<GroundPoint> cross_view_cable_hazards(const CaptureOutcome& first,
                                                  const CaptureOutcome& second,
                                                  const CableViewComparison& comparison) {
  std::vector<GroundPoint> hazards = cable_hazards(second.analysis.cable_grounds);
  for (const HiddenCable& h : comparison.hidden)
    if (h.view == 1 && h.cable_index >= 0 &&
        std::size_t(h.cable_index) < first.analysis.cable_grounds.size())
      for (const GroundPoint& p : first.analysis.cable_grounds[std::size_t(h.cable_index)].below_m)
        hazards.push_back(transfer_ground_point(first, second, p));
  return hazards;
}

std::vector<GroundPoint> site_cable_hazards(const MissionModel& m) {
  if (m.fused_map) return cable_hazards(m.fused_map->analysis.cable_grounds);
  if (!m.capture(1) || !m.capture(2) || !m.cable_views) return {};
  return cross_view_cable_hazards(*m.capture(1), *m.capture(2), *m.cable_views);
}

namespace {

double nearest_m(const std::vector<GroundPoint>& hazards, const CellPlane& cell) {
  double nearest = std::numeric_limits<double>::infinity();
  for (const GroundPoint& p : hazards)
    nearest = std::min(nearest, std::hypot(p.x_m - cell.centroid_x_m, p.y_m - cell.centroid_y_m));
  return nearest;
}

}  // namespace

double nearest_cable_m(const MissionModel& m, int row, int col) {
  const CaptureOutcome* c = m.site_capture();
  if (!c) return std::numeric_limits<double>::infinity();
  return nearest_m(site_cable_hazards(m), c->analysis.grid.at(row, col));
}

SiteRecommendation recommend_site_clear_of(const SiteAnalysis& analysis,
                                           const std::vector<GroundPoint>& hazards,
                                           double keep_from_cables_m) {
  const PlaneGrid& grid = analysis.grid;
  Traversability trav = analysis.traversability;
  if (keep_from_cables_m > 0 && !hazards.empty() && trav.largest_region >= 0 &&
      std::size_t(trav.largest_region) < trav.regions.size()) {
    // The cells too near a cable leave the region (its boundary moves in).
    std::vector<int>& cells = trav.regions[std::size_t(trav.largest_region)].cells;
    std::vector<int> kept;
    for (int idx : cells) {
      if (nearest_m(hazards, grid.cells[std::size_t(idx)]) >= keep_from_cables_m)
        kept.push_back(idx);
      else
        trav.region_of_cell[std::size_t(idx)] = -1;
    }
    if (kept.empty() && !cells.empty()) {
      SiteRecommendation none;
      char reason[120];
      std::snprintf(reason, sizeof reason,
                    "no cell of the largest traversable region is %.2f m from the cables",
                    keep_from_cables_m);
      none.reason = reason;
      return none;
    }
    cells = std::move(kept);
  }
  return recommend_site(grid, trav, hazards);
}

SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               double keep_from_cables_m) {
  return recommend_site_clear_of(
      second.analysis, cross_view_cable_hazards(first, second, comparison), keep_from_cables_m);
}

}  // namespace nadir
