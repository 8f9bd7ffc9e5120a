// The site choice as it was before the segment index (commit 380c7b2),
// verbatim but for the namespace, with the disc fit of that commit: every
// cell's distances by a loop over every obstacle and hazard, every disc over
// every cell. The reference tests and bench_analysis compare with.
#include "tests/terrain/brute_force_site.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "engine/common/string_printf.h"
#include "engine/terrain/cell_geometry.h"

namespace nadir::brute_force {
namespace {

// CellPointIndex and fit_ground_disc as they were too (every cell's box
// tested for every disc), so that the reference costs what the site choice
// cost.
class CellPointIndex {
 public:
  CellPointIndex(const PointCloud& cloud, const PlaneGrid& grid,
                 const std::vector<std::uint8_t>* skip = nullptr);
  const int* begin(int cell) const { return order_.data() + start_[std::size_t(cell)]; }
  const int* end(int cell) const { return order_.data() + start_[std::size_t(cell) + 1]; }

 private:
  std::vector<int> start_;
  std::vector<int> order_;
};

CellPointIndex::CellPointIndex(const PointCloud& cloud, const PlaneGrid& grid,
                               const std::vector<std::uint8_t>* skip)
    : start_(grid.cells.size() + 1, 0), order_(cloud.points.size()) {
  const bool skipping = skip && skip->size() == cloud.points.size();
  std::vector<int> cell_of(cloud.points.size());
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    const bool left_out = grid.cells.empty() || (skipping && (*skip)[k]);
    cell_of[k] = left_out ? -1 : grid.cell_index_of_pixel(p.row, p.col);
    if (cell_of[k] >= 0) ++start_[std::size_t(cell_of[k]) + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> next(start_.begin(), start_.end() - 1);
  order_.resize(std::size_t(start_.back()));
  for (std::size_t k = 0; k < cloud.points.size(); ++k)
    if (cell_of[k] >= 0) order_[std::size_t(next[std::size_t(cell_of[k])]++)] = int(k);
}

bool box_meets_disc(const CellPlane& c, double x, double y, double r) {
  const double dx = std::max({c.x_min_m - x, 0.0, x - c.x_max_m});
  const double dy = std::max({c.y_min_m - y, 0.0, y - c.y_max_m});
  return dx * dx + dy * dy <= r * r;
}

template <typename Visit>
void for_each_point_in_disc(const PointCloud& cloud, const PlaneGrid& grid,
                            const CellPointIndex& index, double x, double y, double r,
                            Visit visit) {
  for (std::size_t c = 0; c < grid.cells.size(); ++c) {
    const CellPlane& cell = grid.cells[c];
    if (cell.points == 0 || !box_meets_disc(cell, x, y, r)) continue;
    for (const int* k = index.begin(int(c)); k != index.end(int(c)); ++k) {
      const CloudPoint& p = cloud.points[std::size_t(*k)];
      const double dx = p.x_m - x, dy = p.y_m - y;
      if (dx * dx + dy * dy <= r * r) visit(p);
    }
  }
}

GroundDiscFit fit_ground_disc(const PointCloud& cloud, const PlaneGrid& grid,
                              const CellPointIndex& index, double x_m, double y_m, double radius_m,
                              double step_bin_m) {
  // Sums about the disc centre and the first point's depth keep the normal
  // equations well conditioned.
  GroundDiscFit fit;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atz = Eigen::Vector3d::Zero();
  double z0 = 0;
  for_each_point_in_disc(cloud, grid, index, x_m, y_m, radius_m, [&](const CloudPoint& p) {
    if (fit.points++ == 0) z0 = p.z_m;
    const Eigen::Vector3d row(p.x_m - x_m, p.y_m - y_m, 1.0);
    ata += row * row.transpose();
    atz += row * (p.z_m - z0);
  });
  if (fit.points < 3) return fit;
  const Eigen::LDLT<Eigen::Matrix3d> solve(ata);
  if (solve.info() != Eigen::Success || std::abs(ata.determinant()) < 1e-18) return fit;
  const Eigen::Vector3d abc = solve.solve(atz);
  if (!abc.allFinite()) return fit;
  fit.fitted = true;
  fit.tilt_deg = std::atan(std::hypot(abc[0], abc[1])) * 180 / M_PI;
  // Signed residuals by square bin of the disc's bounding square.
  const double bin = std::max(step_bin_m, 1e-3);
  const int side = std::max(1, int(std::ceil(2 * radius_m / bin)));
  std::vector<std::vector<float>> bins(std::size_t(side) * std::size_t(side));
  for_each_point_in_disc(cloud, grid, index, x_m, y_m, radius_m, [&](const CloudPoint& p) {
    const int bx = std::clamp(int((p.x_m - x_m + radius_m) / bin), 0, side - 1);
    const int by = std::clamp(int((p.y_m - y_m + radius_m) / bin), 0, side - 1);
    bins[std::size_t(by) * std::size_t(side) + std::size_t(bx)].push_back(
        float(p.z_m - z0 - (abc[0] * (p.x_m - x_m) + abc[1] * (p.y_m - y_m) + abc[2])));
  });
  for (std::vector<float>& b : bins) {
    if (int(b.size()) < kMinBinPoints) continue;
    const auto mid = b.begin() + std::ptrdiff_t(b.size() / 2);
    std::nth_element(b.begin(), mid, b.end());
    fit.step_m = std::max(fit.step_m, std::abs(double(*mid)));
  }
  return fit;
}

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

// The distances of a region cell, without the ground under it.
double distance_m(const Point2& x, const std::vector<Segment>& segments) {
  double d2 = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) d2 = std::min(d2, distance2_to_segment_m2(x, s));
  return std::sqrt(d2);
}

SiteAssessment measure_room(const SiteInputs& in, const std::vector<Segment>& obstacles, int region,
                            int idx) {
  const CellPlane& cell = in.grid.cells[std::size_t(idx)];
  SiteAssessment a;
  a.row = cell.row;
  a.col = cell.col;
  a.region = region;
  const Point2 centre = cell_centre(in.grid, cell);
  a.boundary_m = distance_m(centre, obstacles);
  const double sway = std::tan(in.params.sway_deg * M_PI / 180);
  for (const GroundPoint& h : in.hazards) {
    const double d_m = std::hypot(centre[0] - h.x_m, centre[1] - h.y_m);
    a.hazard_m = std::min(a.hazard_m, d_m);
    // At the cable's height the line may stand (uav height - cable height) x
    // tan(sway) off the vertical, towards the cable.
    const double off_m = std::max(0.0, cell.centroid_z_m - h.height_m) * sway;
    a.tether_m = std::min(a.tether_m, d_m - off_m);
  }
  a.footprint_radius_m = in.params.footprint_radius_m(cell.centroid_z_m);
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

void judge_ground(const SiteInputs& in, const CellPointIndex& index, SiteAssessment& a) {
  const CellPlane& cell = in.grid.at(a.row, a.col);
  const Point2 centre = cell_centre(in.grid, cell);
  const SiteParams& p = in.params;
  a.ground = fit_ground_disc(in.cloud, in.grid, index, centre[0], centre[1], a.footprint_radius_m,
                             p.step_bin_m);
  if (p.min_disc_points > 0 && (!a.ground.fitted || a.ground.points < p.min_disc_points)) {
    a.failures.push_back(string_printf("%d points under the footprint (at least %d needed)",
                                       a.ground.points, p.min_disc_points));
    return;
  }
  const double coverage = disc_coverage(in.grid, cell, a.footprint_radius_m, a.ground.points);
  if (!p.room_on_acceptable_cells && coverage < p.min_disc_coverage) {
    a.failures.push_back(string_printf(
        "stereo saw %.0f%% of the ground under the footprint (at least %.0f%% needed)",
        100 * coverage, 100 * p.min_disc_coverage));
    return;
  }
  if (!a.ground.fitted) return;  // judged by room alone (SiteParams::clearance_only)
  if (a.ground.tilt_deg > p.max_tilt_deg)
    a.failures.push_back(
        string_printf("the ground under the footprint tilts %.1f deg (limit %.1f deg)",
                      a.ground.tilt_deg, p.max_tilt_deg));
  if (a.ground.step_m > p.max_step_m)
    a.failures.push_back(
        string_printf("the ground under the footprint is %.3f m off level (limit %.3f m)",
                      a.ground.step_m, p.max_step_m));
}

struct Candidate {
  SiteAssessment a;
  double centre_px2 = 0;  // squared pixel distance to the image centre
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
    roomy += !in.params.require_room || c.a.boundary_m >= c.a.footprint_radius_m;
    clear +=
        c.a.hazard_m >= in.params.cable_clearance_m && c.a.tether_m >= in.params.cable_clearance_m;
    most_room = std::max(most_room, c.a.boundary_m);
  }
  if (roomy == 0)
    return string_printf("no place has room for the robot (%.2f m all round; at most %.2f m)",
                         all.front().a.footprint_radius_m, most_room);
  return string_printf(
      "of %zu places, %d have room for the robot and %d are %.2f m from cables, none both",
      all.size(), roomy, clear, in.params.cable_clearance_m);
}

}  // namespace

SiteAssessment measure_room(const SiteInputs& in, int row, int col) {
  const int idx = row * in.grid.cols + col;
  const int region = in.traversability.region_of_cell[std::size_t(idx)];
  return measure_room(in, region_obstacles(in, region), region, idx);
}

GroundDiscFit fit_ground_disc(const PointCloud& cloud, const PlaneGrid& grid, double x_m,
                              double y_m, double radius_m, double step_bin_m) {
  return fit_ground_disc(cloud, grid, CellPointIndex(cloud, grid), x_m, y_m, radius_m, step_bin_m);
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
  const std::vector<Segment> obstacles = region_obstacles(in, region);
  std::vector<Candidate> all, roomy;
  for (int idx : candidate_cells(in, region)) {
    Candidate c{measure_room(in, obstacles, t.region_of_cell[std::size_t(idx)], idx),
                centre_px2(in.grid, in.grid.cells[std::size_t(idx)])};
    (c.a.safe() ? roomy : all).push_back(c);
  }
  if (roomy.empty()) {
    site.reason = no_room_reason(in, all);
    return site;
  }
  // Most clearance first; clearances within a micrometre are ties, and the
  // cell nearer the image centre (the least distorted view) goes first.
  std::stable_sort(roomy.begin(), roomy.end(), [](const Candidate& x, const Candidate& y) {
    return x.a.clearance_m() > y.a.clearance_m();
  });
  constexpr double kTieM = 1e-6;
  const CellPointIndex index(in.cloud, in.grid, in.skip);
  std::optional<SiteAssessment> best_refused;
  int unseen = 0, tilted = 0, stepped = 0;  // why the ground was refused
  for (std::size_t first = 0; first < roomy.size();) {
    std::size_t last = first + 1;
    while (last < roomy.size() &&
           roomy[last].a.clearance_m() >= roomy[first].a.clearance_m() - kTieM)
      ++last;
    std::stable_sort(
        roomy.begin() + std::ptrdiff_t(first), roomy.begin() + std::ptrdiff_t(last),
        [](const Candidate& x, const Candidate& y) { return x.centre_px2 < y.centre_px2; });
    for (std::size_t k = first; k < last; ++k) {
      SiteAssessment& a = roomy[k].a;
      judge_ground(in, index, a);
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
    first = last;
  }
  site.reason = string_printf(
                    "no safe place for the robot: of %zu %s, the ground under the footprint "
                    "was too little seen at %d, tilted at %d and not level at %d; with the "
                    "most clearance: ",
                    roomy.size(),
                    in.params.require_room ? "with room and clear of cables" : "clear of cables",
                    unseen, tilted, stepped) +
                best_refused->failures.front();
  return site;
}

}  // namespace nadir::brute_force
