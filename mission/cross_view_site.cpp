// Cables seen only before the rotation become hazards of the site chosen after it.
#include "mission/cross_view_site.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "engine/analysis/cable_ground.h"
#include "mission/robot_cell.h"

namespace nadir {

GroundPoint transfer_ground_point(const CaptureOutcome& from, const CaptureOutcome& to,
                                  GroundPoint p) {
  const CaptureGroundFrame a = capture_ground_frame(from), b = capture_ground_frame(to);
  const double e = a.cam_e + p.x_m * a.right_e - p.y_m * a.fwd_e;
  const double n = a.cam_n + p.x_m * a.right_n - p.y_m * a.fwd_n;
  const double de = e - b.cam_e, dn = n - b.cam_n;
  return {de * b.right_e + dn * b.right_n, -(de * b.fwd_e + dn * b.fwd_n)};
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

double nearest_cable_m(const CaptureOutcome& first, const CaptureOutcome& second,
                       const CableViewComparison& comparison, int row, int col) {
  const CellPlane& cell = second.analysis.grid.at(row, col);
  double nearest = std::numeric_limits<double>::infinity();
  for (const GroundPoint& p : cross_view_cable_hazards(first, second, comparison))
    nearest = std::min(nearest, std::hypot(p.x_m - cell.centroid_x_m, p.y_m - cell.centroid_y_m));
  return nearest;
}

SiteRecommendation recommend_site_across_views(const CaptureOutcome& first,
                                               const CaptureOutcome& second,
                                               const CableViewComparison& comparison,
                                               double keep_from_cables_m) {
  const std::vector<GroundPoint> hazards = cross_view_cable_hazards(first, second, comparison);
  const PlaneGrid& grid = second.analysis.grid;
  Traversability trav = second.analysis.traversability;
  if (keep_from_cables_m > 0 && !hazards.empty() && trav.largest_region >= 0 &&
      std::size_t(trav.largest_region) < trav.regions.size()) {
    // The cells too near a cable leave the region (its boundary moves in).
    std::vector<int>& cells = trav.regions[std::size_t(trav.largest_region)].cells;
    std::vector<int> kept;
    for (int idx : cells) {
      const CellPlane& c = grid.cells[std::size_t(idx)];
      double nearest = std::numeric_limits<double>::infinity();
      for (const GroundPoint& p : hazards)
        nearest = std::min(nearest, std::hypot(p.x_m - c.centroid_x_m, p.y_m - c.centroid_y_m));
      if (nearest >= keep_from_cables_m)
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

}  // namespace nadir
