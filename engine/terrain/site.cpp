// Site choice: room for the footprint (distance to the region's border and
// drop-offs), distance from hazards, then the ground under the footprint.
#include "engine/terrain/site.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "engine/common/string_printf.h"
#include "engine/terrain/cell_geometry.h"
#include "engine/terrain/lattice_disc.h"
#include "engine/terrain/segment_index.h"
#include "engine/terrain/site_scratch.h"

namespace nadir {
namespace {

using Point2 = GroundXY;
using Segment = GroundSegment;

Point2 ground_xy(const PlaneGrid& grid, const CellPlane& cell, double row_px, double col_px) {
  const auto g = terrain_detail::pixel_on_plane(grid, cell, row_px, col_px);
  return {g[0], g[1]};
}

Point2 cell_centre(const PlaneGrid& grid, const CellPlane& cell) {
  return ground_xy(grid, cell, 0.5 * (cell.row0 + cell.row1 - 1),
                   0.5 * (cell.col0 + cell.col1 - 1));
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

// The grid, the traversability and the region indices agree.
bool inputs_match(const SiteInputs& in) {
  const std::size_t n = in.grid.cells.size();
  const Traversability& t = in.traversability;
  if (n == 0 || t.region_of_cell.size() != n || in.grid.rows <= 0 || in.grid.cols <= 0)
    return false;
  for (const Region& r : t.regions)
    for (int idx : r.cells)
      if (idx < 0 || std::size_t(idx) >= n) return false;
  return true;
}

// Cells never seen: without points and joined to the grid's edge through
// such cells (beyond both views on the fused map's canvas). A hole inside
// what was seen (a box's stereo shadow) is not among them.
std::vector<char> unseen_cells(const PlaneGrid& grid) {
  std::vector<char> unseen(grid.cells.size(), 0);
  std::vector<int> stack;
  const auto push = [&](int r, int c) {
    if (r < 0 || c < 0 || r >= grid.rows || c >= grid.cols) return;
    const std::size_t i = std::size_t(r * grid.cols + c);
    if (unseen[i] || grid.cells[i].points > 0) return;
    unseen[i] = 1;
    stack.push_back(int(i));
  };
  for (int r = 0; r < grid.rows; ++r) push(r, 0), push(r, grid.cols - 1);
  for (int c = 0; c < grid.cols; ++c) push(0, c), push(grid.rows - 1, c);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const int r = i / grid.cols, c = i % grid.cols;
    push(r + 1, c), push(r - 1, c), push(r, c + 1), push(r, c - 1);
  }
  return unseen;
}

// Whether a cell counts as ground the footprint may cover: a cell of the
// region (SiteParams::room_on_acceptable_cells), or else any seen cell but
// a steep one (over max_cell_slope_deg: a block's side, a cable no view
// detected); holes are then judged by the disc's coverage, and the ground by
// the plane over the whole disc and its steps.
bool room_cell(const SiteInputs& in, const std::vector<char>& unseen, int r, int c, int region) {
  const bool in_grid = r >= 0 && c >= 0 && r < in.grid.rows && c < in.grid.cols;
  const std::size_t i = in_grid ? std::size_t(r * in.grid.cols + c) : 0;
  if (in.params.room_on_acceptable_cells)
    return in_grid && in.traversability.region_of_cell[i] == region;
  if (!in_grid || unseen[i]) return false;  // beyond the image edge: never seen
  const CellPlane& cell = in.grid.cells[i];
  return !cell.valid || cell.slope_deg <= in.params.max_cell_slope_deg;
}

// Obstacles as ground segments: the border of the ground the footprint may
// cover (towards any other cell or beyond the image edge) and every drop-off.
// A border between two cells without a plane has no ground position; the
// disc's coverage judges it.
std::vector<Segment> region_obstacles(const SiteInputs& in, int region) {
  static constexpr int kDr[4] = {0, 1, 0, -1}, kDc[4] = {1, 0, -1, 0};
  const PlaneGrid& grid = in.grid;
  const Traversability& t = in.traversability;
  const std::vector<char> unseen = unseen_cells(grid);
  std::vector<Segment> obstacles;
  for (const CellPlane& cell : grid.cells) {
    if (!room_cell(in, unseen, cell.row, cell.col, region)) continue;
    for (int dir = 0; dir < 4; ++dir) {
      const int r = cell.row + kDr[dir], c = cell.col + kDc[dir];
      if (room_cell(in, unseen, r, c, region)) continue;
      const bool in_grid = r >= 0 && c >= 0 && r < grid.rows && c < grid.cols;
      if (cell.valid || !grid.has_camera)
        obstacles.push_back(cell_edge(grid, cell, dir));
      else if (in_grid && grid.at(r, c).valid)
        obstacles.push_back(cell_edge(grid, grid.at(r, c), (dir + 2) % 4));
    }
  }
  const std::size_t n = grid.cells.size();
  for (const DropOff& d : t.dropoffs) {
    if (d.cell_a < 0 || d.cell_b < 0 || std::size_t(d.cell_a) >= n || std::size_t(d.cell_b) >= n)
      continue;
    const CellPlane& a = grid.cells[std::size_t(d.cell_a)];
    const CellPlane& b = grid.cells[std::size_t(d.cell_b)];
    const int dir = b.col > a.col ? 0 : b.row > a.row ? 1 : b.col < a.col ? 2 : 3;
    obstacles.push_back(cell_edge(grid, a, dir));
  }
  return obstacles;
}

// The cells a site may be centred on: the largest region's
// (SiteParams::room_on_acceptable_cells), or else every cell with a plane
// that the footprint may cover, the disc's ground then judging it.
std::vector<int> candidate_cells(const SiteInputs& in, int region) {
  if (in.params.room_on_acceptable_cells)
    return in.traversability.regions[std::size_t(region)].cells;
  std::vector<int> cells;
  for (const CellPlane& c : in.grid.cells)
    if (c.valid && c.slope_deg <= in.params.max_cell_slope_deg)
      cells.push_back(c.row * in.grid.cols + c.col);
  return cells;
}

// Hazards of one band of cable heights, as points in an index. At one height
// the tether's offset is one number, so the least (distance - offset) is the
// least distance less it (subtracting a constant keeps the order); a band of
// several heights visits every hazard an offset could bring nearer.
struct HazardBand {
  SegmentIndex points;  // zero-length segments, in the order of height_m
  std::vector<double> height_m;
  double low_m = 0, high_m = 0;
  bool one_height = true;
};

// Real hazards come a cable at a time, all at its height: a band a cable.
constexpr std::size_t kMaxBands = 4;

bool lower(const GroundPoint& a, const GroundPoint& b) {  // heights, NaN last
  return !std::isnan(a.height_m) && (std::isnan(b.height_m) || a.height_m < b.height_m);
}

HazardBand make_band(const GroundPoint* first, const GroundPoint* last) {
  HazardBand band;
  std::vector<Segment> points;
  for (const GroundPoint* h = first; h != last; ++h) {
    points.push_back({{h->x_m, h->y_m}, {h->x_m, h->y_m}});
    band.height_m.push_back(h->height_m);
  }
  band.points = SegmentIndex(std::move(points));
  band.low_m = first->height_m;
  band.high_m = (last - 1)->height_m;
  band.one_height = std::isnan(band.low_m) || band.low_m == band.high_m;
  return band;
}

// Runs of one height (NaN heights one run) merged into about kMaxBands bands.
// Hazards off the map (a non-finite x or y) are left out: their distance is
// never a number below infinity, which the minima ignore anyway.
std::vector<HazardBand> hazard_bands(const std::vector<GroundPoint>& hazards) {
  std::vector<GroundPoint> h;
  for (const GroundPoint& p : hazards)
    if (std::isfinite(p.x_m) && std::isfinite(p.y_m)) h.push_back(p);
  std::sort(h.begin(), h.end(), lower);
  std::size_t runs = h.empty() ? 0 : 1;
  for (std::size_t i = 1; i < h.size(); ++i) runs += lower(h[i - 1], h[i]);
  const std::size_t per_band = (h.size() + kMaxBands - 1) / kMaxBands;
  std::vector<HazardBand> bands;
  for (std::size_t begin = 0, end = 1; end <= h.size(); ++end) {
    const bool run_ends = end == h.size() || lower(h[end - 1], h[end]);
    const bool nan_next = end < h.size() && std::isnan(h[end].height_m);
    if (!run_ends) continue;
    if (end == h.size() || nan_next || runs <= kMaxBands || end - begin >= per_band) {
      bands.push_back(make_band(h.data() + begin, h.data() + end));
      begin = end;
    }
  }
  return bands;
}

// What a cell's room is measured against.
struct Surroundings {
  SegmentIndex obstacles;  // region_obstacles
  std::vector<HazardBand> hazards;
  double sway = 0;  // tan(SiteParams::sway_deg)
};

Surroundings surroundings(const SiteInputs& in, int region) {
  return {SegmentIndex(region_obstacles(in, region)), hazard_bands(in.hazards),
          std::tan(in.params.sway_deg * M_PI / 180)};
}

// A cell's distances (SiteAssessment's), without the ground under it.
struct Room {
  double boundary_m = 0;
  double hazard_m = std::numeric_limits<double>::infinity();
  double tether_m = std::numeric_limits<double>::infinity();
  double footprint_radius_m = 0;
  double clearance_m() const { return boundary_m < hazard_m ? boundary_m : hazard_m; }
};

// At the cable's height the line may stand (uav height - cable height) x
// tan(sway) off the vertical, towards the cable.
double tether_offset_m(double uav_height_m, double cable_height_m, double sway) {
  return std::max(0.0, uav_height_m - cable_height_m) * sway;
}

// The nearest obstacle and hazards of the cell measured last: a neighbour's
// are near them, which makes them good hints for the next.
struct Hints {
  int obstacle = -1;
  std::vector<int> band;
};

void measure_hazards(const HazardBand& band, const Point2& centre, double z_m, double sway,
                     int& hint, Room& room) {
  const auto distance_m = [&](int i) {
    const Point2& h = band.points.segments()[std::size_t(i)].p;
    return std::hypot(centre[0] - h[0], centre[1] - h[1]);
  };
  const SegmentIndex::Nearest nearest = band.points.least(centre, distance_m, hint);
  hint = nearest.segment;
  const double d_m = nearest.distance_m;
  room.hazard_m = std::min(room.hazard_m, d_m);
  if (band.one_height) {
    room.tether_m = std::min(room.tether_m, d_m - tether_offset_m(z_m, band.low_m, sway));
    return;
  }
  // Only a hazard within the nearest's distance and the offsets' spread can
  // be nearer the swaying line; the margin covers hypot against the index's
  // squared distances (a few ulps).
  const double spread_m =
      std::abs(tether_offset_m(z_m, band.low_m, sway) - tether_offset_m(z_m, band.high_m, sway));
  double reach_m = (d_m + spread_m) * (1 + 1e-12) + 1e-150;
  if (!std::isfinite(reach_m)) reach_m = std::numeric_limits<double>::infinity();
  band.points.visit_within(centre, reach_m, [&](int i) {
    room.tether_m = std::min(
        room.tether_m, distance_m(i) - tether_offset_m(z_m, band.height_m[std::size_t(i)], sway));
  });
}

Room measure_room(const SiteInputs& in, const Surroundings& around, const CellPlane& cell,
                  Hints& hints) {
  Room room;
  const Point2 centre = cell_centre(in.grid, cell);
  const SegmentIndex::Nearest obstacle = around.obstacles.nearest(centre, hints.obstacle);
  hints.obstacle = obstacle.segment;
  room.boundary_m = obstacle.distance_m;
  hints.band.resize(around.hazards.size(), -1);
  for (std::size_t b = 0; b < around.hazards.size(); ++b)
    measure_hazards(around.hazards[b], centre, cell.centroid_z_m, around.sway, hints.band[b], room);
  room.footprint_radius_m = in.params.footprint_radius_m(cell.centroid_z_m);
  return room;
}

bool room_ok(const SiteParams& p, const Room& r) {
  return !(p.require_room && r.boundary_m < r.footprint_radius_m) &&
         !(r.hazard_m < p.cable_clearance_m) && !(r.tether_m < p.cable_clearance_m);
}

// The cell's assessment so far, a failure for each room rule it breaks.
SiteAssessment assessment(const SiteInputs& in, const Room& room, int region,
                          const CellPlane& cell) {
  SiteAssessment a;
  a.row = cell.row;
  a.col = cell.col;
  a.region = region;
  a.boundary_m = room.boundary_m;
  a.hazard_m = room.hazard_m;
  a.tether_m = room.tether_m;
  a.footprint_radius_m = room.footprint_radius_m;
  if (in.params.require_room && a.boundary_m < a.footprint_radius_m)
    a.failures.push_back(
        string_printf("the robot needs %.2f m all round, %.2f m to an edge or drop-off",
                      a.footprint_radius_m, a.boundary_m));
  if (a.hazard_m < in.params.cable_clearance_m)
    a.failures.push_back(string_printf("%.2f m from a cable (keep %.2f m)", a.hazard_m,
                                       in.params.cable_clearance_m));
  else if (a.tether_m < in.params.cable_clearance_m)
    a.failures.push_back(
        string_printf("the tether, swaying %.1f deg, passes %.2f m from a cable (keep %.2f m)",
                      in.params.sway_deg, a.tether_m, in.params.cable_clearance_m));
  return a;
}

// The share of the disc's pixels that hold a point: the disc's area over a
// pixel's ground area at the cell's depth. 1 without a camera model.
double disc_coverage(const PlaneGrid& grid, const CellPlane& cell, double radius_m, int points) {
  const double z = cell.centroid_z_m;
  if (!grid.has_camera || !(z > 0) || grid.fx_px <= 0 || grid.fy_px <= 0) return 1.0;
  const double pixels = M_PI * radius_m * radius_m * grid.fx_px * grid.fy_px / (z * z);
  return std::min(1.0, points / pixels);
}

// judge_ground's first rules: enough points and enough of the disc seen;
// false when refused.
bool seen_enough(const SiteInputs& in, const CellPlane& cell, SiteAssessment& a) {
  const SiteParams& p = in.params;
  if (p.min_disc_points > 0 && (!a.ground.fitted || a.ground.points < p.min_disc_points)) {
    a.failures.push_back(string_printf("%d points under the footprint (at least %d needed)",
                                       a.ground.points, p.min_disc_points));
    return false;
  }
  const double coverage = disc_coverage(in.grid, cell, a.footprint_radius_m, a.ground.points);
  if (!p.room_on_acceptable_cells && coverage < p.min_disc_coverage) {
    a.failures.push_back(string_printf(
        "stereo saw %.0f%% of the ground under the footprint (at least %.0f%% needed)",
        100 * coverage, 100 * p.min_disc_coverage));
    return false;
  }
  return true;
}

void tilt_rule(const SiteParams& p, SiteAssessment& a) {
  if (a.ground.tilt_deg > p.max_tilt_deg)
    a.failures.push_back(
        string_printf("the ground under the footprint tilts %.1f deg (limit %.1f deg)",
                      a.ground.tilt_deg, p.max_tilt_deg));
}

void step_rule(const SiteParams& p, SiteAssessment& a) {
  if (a.ground.step_m > p.max_step_m)
    a.failures.push_back(
        string_printf("the ground under the footprint is %.3f m off level (limit %.3f m)",
                      a.ground.step_m, p.max_step_m));
}

void judge_ground(const SiteInputs& in, const CellPointIndex& index, SiteAssessment& a) {
  const CellPlane& cell = in.grid.at(a.row, a.col);
  const Point2 centre = cell_centre(in.grid, cell);
  a.ground = fit_ground_disc(in.cloud, in.grid, index, centre[0], centre[1], a.footprint_radius_m,
                             in.params.step_bin_m);
  if (!seen_enough(in, cell, a)) return;
  if (!a.ground.fitted) return;  // judged by room alone (SiteParams::clearance_only)
  tilt_rule(in.params, a);
  step_rule(in.params, a);
}

// judge_ground on the lattice (the same points, the plane to the last
// bits). With `full` false (past the first refusal, where only the kind of
// refusal counts) a tilted disc's step is not measured, and a stepped one's
// only up to the first bin over the limit.
void judge_ground(const SiteInputs& in, SiteScratch& s, SiteAssessment& a, bool full) {
  const CellPlane& cell = in.grid.at(a.row, a.col);
  const Point2 centre = cell_centre(in.grid, cell);
  const SiteParams& p = in.params;
  const double r = a.footprint_radius_m;
  const LatticeDiscPlane plane = fit_disc_plane(s.lattice, centre[0], centre[1], r);
  a.ground = plane.fit;
  if (!seen_enough(in, cell, a) || !a.ground.fitted) return;
  tilt_rule(p, a);
  if (full) {
    a.ground.step_m = disc_step_m(s.lattice, plane, centre[0], centre[1], r, p.step_bin_m, s.step);
  } else if (a.failures.empty()) {
    disc_step_exceeds(s.lattice, plane, centre[0], centre[1], r, p.step_bin_m, p.max_step_m, s.step,
                      &a.ground.step_m);
  }
  step_rule(p, a);
}

// Whether a count of `points` under the disc refuses it as too little seen
// (judge_ground's first two rules); the fewer points, the likelier.
bool too_few(const SiteInputs& in, const SiteAssessment& a, int points) {
  const SiteParams& p = in.params;
  if (p.min_disc_points > 0 && points < p.min_disc_points) return true;
  return !p.room_on_acceptable_cells &&
         disc_coverage(in.grid, in.grid.at(a.row, a.col), a.footprint_radius_m, points) <
             p.min_disc_coverage;
}

// Whether the ground under the footprint is refused as too little seen
// (judge_ground's first two rules) by the count of its points alone, without
// the plane: with too few points, or too little coverage, it is so refused
// whatever the fit (only the message may differ, when the fit fails).
bool too_little_seen(const SiteInputs& in, const CellPointIndex& index, const SiteAssessment& a) {
  const Point2 centre = cell_centre(in.grid, in.grid.at(a.row, a.col));
  return too_few(in, a,
                 count_ground_disc_points(in.cloud, in.grid, index, centre[0], centre[1],
                                          a.footprint_radius_m));
}

// The same on the lattice: its whole bins bound the count, which decides
// most discs; the others are counted.
bool too_little_seen(const SiteInputs& in, const GroundLattice& lattice, const SiteAssessment& a) {
  const Point2 centre = cell_centre(in.grid, in.grid.at(a.row, a.col));
  const auto [least, most] = lattice.count_bounds(centre[0], centre[1], a.footprint_radius_m);
  const bool refused = too_few(in, a, least);
  if (refused == too_few(in, a, most)) return refused;
  return too_few(in, a, lattice.count(centre[0], centre[1], a.footprint_radius_m));
}

struct Candidate {
  int idx = 0;  // cell
  Room room;
};

double centre_px2(const PlaneGrid& grid, const CellPlane& cell) {
  const double dr = 0.5 * (cell.row0 + cell.row1 - 1) - 0.5 * (grid.height_px - 1);
  const double dc = 0.5 * (cell.col0 + cell.col1 - 1) - 0.5 * (grid.width_px - 1);
  return dr * dr + dc * dc;
}

std::string no_room_reason(const SiteInputs& in, const std::vector<Candidate>& all) {
  if (all.empty()) return "no cell has ground a site could be on";
  int roomy = 0, clear = 0;
  double most_room = 0;
  for (const Candidate& c : all) {
    roomy += !in.params.require_room || c.room.boundary_m >= c.room.footprint_radius_m;
    clear += c.room.hazard_m >= in.params.cable_clearance_m &&
             c.room.tether_m >= in.params.cable_clearance_m;
    most_room = std::max(most_room, c.room.boundary_m);
  }
  if (roomy == 0)
    return string_printf("no place has room for the robot (%.2f m all round; at most %.2f m)",
                         all.front().room.footprint_radius_m, most_room);
  return string_printf(
      "of %zu places, %d have room for the robot and %d are %.2f m from cables, none both",
      all.size(), roomy, clear, in.params.cable_clearance_m);
}

// A candidate with room, by clearance: a heap pops them most clearance
// first, the earlier candidate first on equal clearance, which is the order
// a stable sort gives, without sorting the many that are never judged.
struct Ranked {
  double clearance_m = 0;
  int pos = 0;  // into the candidates
};

bool ranked_lower(const Ranked& x, const Ranked& y) {
  return x.clearance_m < y.clearance_m || (x.clearance_m == y.clearance_m && x.pos > y.pos);
}

// The next group of clearances within kTieM of its first, nearest the image
// centre (the least distorted view) first.
std::vector<int> next_tie_group(const SiteInputs& in, const std::vector<Candidate>& all,
                                std::vector<Ranked>& heap) {
  constexpr double kTieM = 1e-6;
  std::vector<int> group;
  const double first_m = heap.front().clearance_m;
  while (!heap.empty() && heap.front().clearance_m >= first_m - kTieM) {
    std::pop_heap(heap.begin(), heap.end(), ranked_lower);
    group.push_back(heap.back().pos);
    heap.pop_back();
  }
  const auto px2 = [&](int pos) {
    return centre_px2(in.grid, in.grid.cells[std::size_t(all[std::size_t(pos)].idx)]);
  };
  std::stable_sort(group.begin(), group.end(), [&](int x, int y) { return px2(x) < px2(y); });
  return group;
}

// Judges the ground under the candidates with room, most clearance first,
// until one is safe.
SiteRecommendation judge_in_order(const SiteInputs& in, const std::vector<Candidate>& all,
                                  std::vector<Ranked> heap) {
  SiteRecommendation site;
  const std::size_t places = heap.size();
  std::make_heap(heap.begin(), heap.end(), ranked_lower);
  // The ground lattice, unless a disc on it could differ from the cell
  // search's (then every disc is judged through the cells as before).
  SiteScratch own;
  SiteScratch& scratch = in.scratch ? *in.scratch : own;
  scratch.lattice.build(in.cloud, in.grid, in.skip);
  std::optional<CellPointIndex> index;
  if (!scratch.lattice.exact()) index.emplace(in.cloud, in.grid, in.skip);
  std::optional<SiteAssessment> best_refused;
  int unseen = 0, tilted = 0, stepped = 0;  // why the ground was refused
  while (!heap.empty()) {
    for (int pos : next_tie_group(in, all, heap)) {
      const Candidate& c = all[std::size_t(pos)];
      const CellPlane& cell = in.grid.cells[std::size_t(c.idx)];
      SiteAssessment a =
          assessment(in, c.room, in.traversability.region_of_cell[std::size_t(c.idx)], cell);
      // Past the first refusal (whose message the reason quotes) only the
      // kind of refusal counts, and most are told by the points' count.
      if (best_refused &&
          (index ? too_little_seen(in, *index, a) : too_little_seen(in, scratch.lattice, a))) {
        ++unseen;
        continue;
      }
      if (index)
        judge_ground(in, *index, a);
      else
        judge_ground(in, scratch, a, !best_refused);
      if (a.safe()) {
        site.found = true;
        site.row = a.row;
        site.col = a.col;
        site.clearance_m = a.clearance_m();
        return site;
      }
      if (!best_refused) best_refused = a;
      const std::string& why = a.failures.front();
      unseen += why.find("saw") != std::string::npos || why.find("points") != std::string::npos;
      tilted += why.find("tilts") != std::string::npos;
      stepped += why.find("off level") != std::string::npos;
    }
  }
  site.reason =
      string_printf(
          "no safe place for the robot: of %zu %s, the ground under the footprint "
          "was too little seen at %d, tilted at %d and not level at %d; with the "
          "most clearance: ",
          places, in.params.require_room ? "with room and clear of cables" : "clear of cables",
          unseen, tilted, stepped) +
      best_refused->failures.front();
  site.promising_row = best_refused->row;
  site.promising_col = best_refused->col;
  return site;
}

}  // namespace

SiteAssessment assess_site(const SiteInputs& in, int row, int col) {
  SiteAssessment a;
  a.row = row;
  a.col = col;
  if (!inputs_match(in) || row < 0 || col < 0 || row >= in.grid.rows || col >= in.grid.cols) {
    a.failures.push_back("the cell is outside the analysed grid");
    return a;
  }
  const int idx = row * in.grid.cols + col;
  const int region = in.traversability.region_of_cell[std::size_t(idx)];
  if (in.params.room_on_acceptable_cells &&
      (region < 0 || std::size_t(region) >= in.traversability.regions.size())) {
    a.failures.push_back("the cell is not traversable");
    return a;
  }
  const CellPlane& cell = in.grid.cells[std::size_t(idx)];
  if (!cell.valid) {
    a.failures.push_back("stereo saw too little of the cell for a ground plane");
    return a;
  }
  Hints hints;
  a = assessment(in, measure_room(in, surroundings(in, region), cell, hints), region, cell);
  judge_ground(in, CellPointIndex(in.cloud, in.grid, in.skip), a);
  return a;
}

double nearest_hazard_m(const PlaneGrid& grid, int row, int col,
                        const std::vector<GroundPoint>& hazards) {
  double nearest = std::numeric_limits<double>::infinity();
  if (row < 0 || col < 0 || row >= grid.rows || col >= grid.cols) return nearest;
  const Point2 centre = cell_centre(grid, grid.at(row, col));
  for (const GroundPoint& h : hazards)
    nearest = std::min(nearest, std::hypot(centre[0] - h.x_m, centre[1] - h.y_m));
  return nearest;
}

SiteRecommendation recommend_site(const SiteInputs& in) {
  SiteRecommendation site;
  if (!inputs_match(in)) {
    site.reason = "terrain analysis does not match the plane grid";
    return site;
  }
  const Traversability& t = in.traversability;
  const int region = t.largest_region;
  if (region < 0 || std::size_t(region) >= t.regions.size() ||
      t.regions[std::size_t(region)].cells.empty()) {
    site.reason = "no traversable region: no cell is valid and acceptable";
    return site;
  }
  const Surroundings around = surroundings(in, region);
  std::vector<Candidate> all;
  std::vector<Ranked> roomy;
  Hints hints;
  for (int idx : candidate_cells(in, region)) {
    const Candidate c{idx, measure_room(in, around, in.grid.cells[std::size_t(idx)], hints)};
    if (room_ok(in.params, c.room)) roomy.push_back({c.room.clearance_m(), int(all.size())});
    all.push_back(c);
  }
  if (roomy.empty()) {
    site.reason = no_room_reason(in, all);
    const auto most = std::max_element(all.begin(), all.end(), [](const auto& x, const auto& y) {
      return x.room.clearance_m() < y.room.clearance_m();
    });
    if (most != all.end()) {
      const CellPlane& cell = in.grid.cells[std::size_t(most->idx)];
      site.promising_row = cell.row, site.promising_col = cell.col;
    }
    return site;
  }
  return judge_in_order(in, all, std::move(roomy));
}

}  // namespace nadir
