// Site recommendation: the largest region's cell with the most clearance from
// the region boundary (image edge included), drop-offs and hazard points.
#include "engine/terrain/site.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/terrain/cell_geometry.h"

namespace nadir {
namespace {

using Point2 = std::array<double, 2>;

struct Segment {
  Point2 p, q;
};

// Squared distances throughout: one square root per cell at the end.
double distance2_to_segment_m2(const Point2& x, const Segment& s) {
  const double dx = s.q[0] - s.p[0], dy = s.q[1] - s.p[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x[0] - s.p[0]) * dx + (x[1] - s.p[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = x[0] - (s.p[0] + t * dx), ey = x[1] - (s.p[1] + t * dy);
  return ex * ex + ey * ey;
}

Point2 ground_xy(const PlaneGrid& grid, const CellPlane& cell, double row_px, double col_px) {
  const auto g = terrain_detail::pixel_on_plane(grid, cell, row_px, col_px);
  return {g[0], g[1]};
}

// Edge `dir` (0 right, 1 down, 2 left, 3 up) of a cell as a ground segment
// between its two pixel-corner ground points on the cell's plane. Without a
// camera model the segment shrinks to one point: the midpoint between the two
// cell centroids, or the bounding-box side at the image edge.
Segment cell_edge(const PlaneGrid& grid, const CellPlane& cell, int dir) {
  const double r0 = cell.row0 - 0.5, r1 = cell.row1 - 0.5;
  const double c0 = cell.col0 - 0.5, c1 = cell.col1 - 0.5;
  if (grid.has_camera) {
    switch (dir) {
      case 0:
        return {ground_xy(grid, cell, r0, c1), ground_xy(grid, cell, r1, c1)};
      case 1:
        return {ground_xy(grid, cell, r1, c0), ground_xy(grid, cell, r1, c1)};
      case 2:
        return {ground_xy(grid, cell, r0, c0), ground_xy(grid, cell, r1, c0)};
      default:
        return {ground_xy(grid, cell, r0, c0), ground_xy(grid, cell, r0, c1)};
    }
  }
  static constexpr int kDr[4] = {0, 1, 0, -1}, kDc[4] = {1, 0, -1, 0};
  const CellPlane& other = grid.at(cell.row + kDr[dir], cell.col + kDc[dir]);
  Point2 m{cell.centroid_x_m, cell.centroid_y_m};
  if (other.valid) {
    m = {0.5 * (cell.centroid_x_m + other.centroid_x_m),
         0.5 * (cell.centroid_y_m + other.centroid_y_m)};
  } else if (dir == 0) {
    m[0] = cell.x_max_m;
  } else if (dir == 1) {
    m[1] = cell.y_max_m;
  } else if (dir == 2) {
    m[0] = cell.x_min_m;
  } else {
    m[1] = cell.y_min_m;
  }
  return {m, m};
}

}  // namespace

SiteRecommendation recommend_site(const PlaneGrid& grid, const Traversability& trav,
                                  const std::vector<GroundPoint>& hazards_m) {
  SiteRecommendation site;
  const std::size_t n = grid.cells.size();
  if (n == 0 || trav.region_of_cell.size() != n || grid.rows <= 0 || grid.cols <= 0) {
    site.reason = "terrain analysis does not match the plane grid";
    return site;
  }
  if (trav.largest_region < 0 || std::size_t(trav.largest_region) >= trav.regions.size() ||
      trav.regions[std::size_t(trav.largest_region)].cells.empty()) {
    site.reason = "no traversable region: no cell is valid and acceptable";
    return site;
  }
  const int region = trav.largest_region;
  const Region& cells = trav.regions[std::size_t(region)];
  for (int idx : cells.cells)
    if (idx < 0 || std::size_t(idx) >= n) {
      site.reason = "terrain analysis does not match the plane grid";
      return site;
    }

  // Obstacles as ground segments: the region's boundary (borders towards any
  // cell outside the region or beyond the image edge) and every drop-off.
  static constexpr int kDr[4] = {0, 1, 0, -1}, kDc[4] = {1, 0, -1, 0};
  std::vector<Segment> obstacles;
  for (int idx : cells.cells) {
    const CellPlane& cell = grid.cells[std::size_t(idx)];
    for (int dir = 0; dir < 4; ++dir) {
      const int r = cell.row + kDr[dir], c = cell.col + kDc[dir];
      const bool inside = r >= 0 && c >= 0 && r < grid.rows && c < grid.cols &&
                          trav.region_of_cell[std::size_t(r * grid.cols + c)] == region;
      if (!inside) obstacles.push_back(cell_edge(grid, cell, dir));
    }
  }
  for (const DropOff& d : trav.dropoffs) {
    if (d.cell_a < 0 || d.cell_b < 0 || std::size_t(d.cell_a) >= n || std::size_t(d.cell_b) >= n)
      continue;
    const CellPlane& a = grid.cells[std::size_t(d.cell_a)];
    const CellPlane& b = grid.cells[std::size_t(d.cell_b)];
    const int dir = b.col > a.col ? 0 : b.row > a.row ? 1 : b.col < a.col ? 2 : 3;
    obstacles.push_back(cell_edge(grid, a, dir));
  }

  std::vector<double> clearance(cells.cells.size(), std::numeric_limits<double>::infinity());
  std::vector<double> centre_px2(cells.cells.size(), 0.0);
  const double centre_row = 0.5 * (grid.height_px - 1), centre_col = 0.5 * (grid.width_px - 1);
  for (std::size_t k = 0; k < cells.cells.size(); ++k) {
    const CellPlane& cell = grid.cells[std::size_t(cells.cells[k])];
    const double row_px = 0.5 * (cell.row0 + cell.row1 - 1);
    const double col_px = 0.5 * (cell.col0 + cell.col1 - 1);
    const Point2 centre = ground_xy(grid, cell, row_px, col_px);
    double d2 = std::numeric_limits<double>::infinity();
    for (const Segment& s : obstacles) d2 = std::min(d2, distance2_to_segment_m2(centre, s));
    for (const GroundPoint& h : hazards_m) {
      const double hx = centre[0] - h.x_m, hy = centre[1] - h.y_m;
      d2 = std::min(d2, hx * hx + hy * hy);
    }
    clearance[k] = std::sqrt(d2);
    centre_px2[k] = (row_px - centre_row) * (row_px - centre_row) +
                    (col_px - centre_col) * (col_px - centre_col);
  }
  // Clearances within a micrometre are ties: the cell nearer the image centre
  // wins (its view is the least distorted), then the lower index.
  constexpr double kTieM = 1e-6;
  const double best = *std::max_element(clearance.begin(), clearance.end());
  std::size_t pick = cells.cells.size();
  for (std::size_t k = 0; k < cells.cells.size(); ++k) {
    if (!(clearance[k] >= best - kTieM)) continue;
    if (pick == cells.cells.size() || centre_px2[k] < centre_px2[pick]) pick = k;
  }
  if (pick == cells.cells.size()) pick = 0;  // only if every clearance were NaN
  const CellPlane& chosen = grid.cells[std::size_t(cells.cells[pick])];
  site.row = chosen.row;
  site.col = chosen.col;
  site.clearance_m = clearance[pick];
  site.found = true;
  return site;
}

}  // namespace nadir
