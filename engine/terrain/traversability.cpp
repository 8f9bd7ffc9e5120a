// Traversability analysis: adaptive acceptability, border steps between
// 4-neighbours, union-find regions sized by real area.
#include "engine/terrain/traversability.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "engine/terrain/cell_geometry.h"

namespace nadir {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

double normal_angle_deg(const CellPlane& p, const CellPlane& q) {
  const auto& m = p.normal;
  const auto& n = q.normal;
  const double cx = m[1] * n[2] - m[2] * n[1];
  const double cy = m[2] * n[0] - m[0] * n[2];
  const double cz = m[0] * n[1] - m[1] * n[0];
  const double dot = m[0] * n[0] + m[1] * n[1] + m[2] * n[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * kRadToDeg;
}

// Height step between cell p and its right (horizontal) or lower neighbour q
// along their shared border. Both planes are evaluated at the same x/y: the
// ground points of three pixels on the border line (its two ends and its
// middle), each taken halfway between where that pixel's ray meets the two
// planes. The planes are linear, so the ends bound the step along the whole
// border; the largest |z_p - z_q| is returned (the robot may cross anywhere).
// Without a camera model: the two planes at the midpoint of the centroids.
double border_step_m(const PlaneGrid& grid, const CellPlane& p, const CellPlane& q,
                     bool horizontal) {
  using terrain_detail::pixel_on_plane;
  using terrain_detail::plane_z_m;
  if (!grid.has_camera) {
    const double x = 0.5 * (p.centroid_x_m + q.centroid_x_m);
    const double y = 0.5 * (p.centroid_y_m + q.centroid_y_m);
    return std::abs(plane_z_m(p, x, y) - plane_z_m(q, x, y));
  }
  double step = 0;
  for (int k = 0; k <= 2; ++k) {
    const double t = 0.5 * k;
    double row = 0, col = 0;
    if (horizontal) {  // vertical border line at the left edge of q
      col = q.col0 - 0.5;
      row = (p.row0 - 0.5) + t * (p.row1 - p.row0);
    } else {  // horizontal border line at the top edge of q
      row = q.row0 - 0.5;
      col = (p.col0 - 0.5) + t * (p.col1 - p.col0);
    }
    const auto gp = pixel_on_plane(grid, p, row, col);
    const auto gq = pixel_on_plane(grid, q, row, col);
    const double x = 0.5 * (gp[0] + gq[0]), y = 0.5 * (gp[1] + gq[1]);
    step = std::max(step, std::abs(plane_z_m(p, x, y) - plane_z_m(q, x, y)));
  }
  return step;
}

// Over the scratch's vectors, so a reused scratch allocates nothing.
struct UnionFind {
  std::vector<int>& parent;
  std::vector<int>& size;
  UnionFind(std::size_t n, TraversabilityScratch& s) : parent(s.parent), size(s.size) {
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
    size.assign(n, 1);
  }
  int find(int i) {
    while (parent[std::size_t(i)] != i) {
      parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];  // path halving
      i = parent[std::size_t(i)];
    }
    return i;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (size[std::size_t(a)] < size[std::size_t(b)]) std::swap(a, b);
    parent[std::size_t(b)] = a;
    size[std::size_t(a)] += size[std::size_t(b)];
  }
};

CellVerdict verdict_of(const CellPlane& c, double slope_limit_deg, const TerrainParams& params) {
  // A cell with no valid neighbour cannot be compared with its
  // surroundings, so it is not accepted (the thesis gives it an infinite
  // neighbour angle).
  if (!c.valid) return CellVerdict::kNoPlane;
  if (c.valid_neighbors == 0) return CellVerdict::kNoNeighbour;
  const bool slope_ok = c.support_slope_deg < cell_slope_limit_deg(c, slope_limit_deg, params);
  const bool neighbour_ok = c.neighbor_test_deg < slope_limit_deg;
  if (slope_ok && neighbour_ok) return CellVerdict::kAcceptable;
  if (!slope_ok && !neighbour_ok) return CellVerdict::kSlopeAndNeighbour;
  return slope_ok ? CellVerdict::kNeighbourAngle : CellVerdict::kSlope;
}

}  // namespace

double cell_slope_limit_deg(const CellPlane& c, double slope_limit_deg,
                            const TerrainParams& params) {
  const double widening_deg =
      std::min(std::max(params.noise_tolerance_sigmas, 0.0) * c.support_slope_sigma_deg,
               std::max(params.max_noise_widening_deg, 0.0));
  return std::min(slope_limit_deg + widening_deg, params.robot_slope_limit_deg);
}

const char* cell_verdict_name(CellVerdict v) {
  switch (v) {
    case CellVerdict::kAcceptable:
      return "acceptable";
    case CellVerdict::kNoPlane:
      return "no plane";
    case CellVerdict::kNoNeighbour:
      return "no valid neighbour";
    case CellVerdict::kSlope:
      return "slope";
    case CellVerdict::kNeighbourAngle:
      return "neighbour angle";
    case CellVerdict::kSlopeAndNeighbour:
      return "slope and neighbour angle";
  }
  return "unknown";
}

Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params,
                                      TraversabilityScratch& scratch) {
  Traversability t;
  const std::size_t n = grid.cells.size();
  const bool shaped =
      n == std::size_t(std::max(grid.rows, 0)) * std::size_t(std::max(grid.cols, 0));
  const double adaptive = grid.mean_points_per_cell > 0
                              ? params.density_limit_base / grid.mean_points_per_cell
                              : params.robot_slope_limit_deg;
  t.slope_limit_deg = std::min(adaptive, params.robot_slope_limit_deg);
  t.acceptable.assign(n, false);
  t.verdict.assign(n, CellVerdict::kNoPlane);
  t.safe.assign(n, SafeMoves{});
  t.region_of_cell.assign(n, -1);
  if (!shaped || n == 0) return t;

  for (std::size_t i = 0; i < n; ++i) {
    t.verdict[i] = verdict_of(grid.cells[i], t.slope_limit_deg, params);
    t.acceptable[i] = t.verdict[i] == CellVerdict::kAcceptable;
  }

  UnionFind uf(n, scratch);
  const int cols = grid.cols;
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int i = r * cols + c;
      const CellPlane& p = grid.cells[std::size_t(i)];
      if (!p.valid) continue;
      for (const bool horizontal : {true, false}) {  // right, then down
        const int rr = horizontal ? r : r + 1, cc = horizontal ? c + 1 : c;
        if (rr >= grid.rows || cc >= cols) continue;
        const int j = rr * cols + cc;
        const CellPlane& q = grid.cells[std::size_t(j)];
        if (!q.valid) continue;
        // A drop-off is recorded between any two planes the robot could stand
        // on, acceptable or not: a box's top and the ground beside it are
        // both often rejected on stereo noise, and the footprint must still
        // not straddle the edge. A steeper plane, extrapolated to the border,
        // says little about a step.
        if (!(p.slope_deg <= params.robot_slope_limit_deg &&
              q.slope_deg <= params.robot_slope_limit_deg))
          continue;
        const double step = border_step_m(grid, p, q, horizontal);
        if (!(step < params.max_border_dropoff_m)) {
          t.dropoffs.push_back({i, j, step});
          continue;
        }
        if (!t.acceptable[std::size_t(i)] || !t.acceptable[std::size_t(j)]) continue;
        if (!(normal_angle_deg(p, q) < params.max_normal_difference_deg)) continue;
        uf.unite(i, j);
        if (horizontal) {
          t.safe[std::size_t(i)].right = true;
          t.safe[std::size_t(j)].left = true;
        } else {
          t.safe[std::size_t(i)].down = true;
          t.safe[std::size_t(j)].up = true;
        }
      }
    }

  // Collect components of acceptable cells (ascending cell order inside each).
  std::vector<int>& root_region = scratch.root_region;
  root_region.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    if (!t.acceptable[i]) continue;
    const std::size_t root = std::size_t(uf.find(int(i)));
    if (root_region[root] < 0) {
      root_region[root] = int(t.regions.size());
      t.regions.push_back({});
    }
    Region& region = t.regions[std::size_t(root_region[root])];
    region.cells.push_back(int(i));
    region.area_m2 += grid.cells[i].area_m2;
  }
  // Largest area first; equal areas keep the order of their first cell.
  std::stable_sort(t.regions.begin(), t.regions.end(),
                   [](const Region& a, const Region& b) { return a.area_m2 > b.area_m2; });
  for (std::size_t k = 0; k < t.regions.size(); ++k) {
    t.regions[k].id = int(k);
    for (int cell : t.regions[k].cells) t.region_of_cell[std::size_t(cell)] = int(k);
  }
  t.largest_region = t.regions.empty() ? -1 : 0;
  return t;
}

Traversability analyze_traversability(const PlaneGrid& grid, const TerrainParams& params) {
  TraversabilityScratch scratch;
  return analyze_traversability(grid, params, scratch);
}

}  // namespace nadir
