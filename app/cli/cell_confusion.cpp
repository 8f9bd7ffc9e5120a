// Per-cell confusion of a capture's verdicts against the true terrain over
// each cell's footprint (issue 11's measures).
#include "app/cli/cell_confusion.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/experiments/site_truth.h"
#include "mission/fused_capture.h"
#include "mission/robot_cell.h"

namespace nadir::cli {
namespace {

double median_depth_m(const PointCloud& cloud) {
  std::vector<float> z;
  z.reserve(cloud.points.size());
  for (const CloudPoint& p : cloud.points)
    if (std::isfinite(p.z_m)) z.push_back(p.z_m);
  if (z.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::nth_element(z.begin(), z.begin() + long(z.size() / 2), z.end());
  return z[z.size() / 2];
}

// The cell's pixel rectangle on the ground at depth z (pinhole of the
// cloud), in world east/north.
GroundQuad cell_quad_m(const CaptureOutcome& c, const CellPlane& cell, double z_m) {
  const PlaneGrid& g = c.analysis.grid;
  const CaptureGroundFrame f = capture_ground_frame(c);
  const double r0 = cell.row0 - 0.5, r1 = cell.row1 - 0.5;
  const double c0 = cell.col0 - 0.5, c1 = cell.col1 - 0.5;
  const double px[4][2] = {{r0, c0}, {r0, c1}, {r1, c1}, {r1, c0}};
  GroundQuad q;
  for (std::size_t k = 0; k < 4; ++k) {
    const double x = (px[k][1] - g.cx_px) / g.fx_px * z_m;
    const double y = (px[k][0] - g.cy_px) / g.fy_px * z_m;
    q[k] = {f.cam_e + x * f.right_e - y * f.fwd_e, f.cam_n + x * f.right_n - y * f.fwd_n};
  }
  return q;
}

bool beside_empty(const PlaneGrid& g, const CellPlane& cell) {
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const int r = cell.row + dr, col = cell.col + dc;
      if (r < 0 || col < 0 || r >= g.rows || col >= g.cols) return true;
      if (!g.at(r, col).valid) return true;
    }
  return false;
}

}  // namespace

void CellConfusionTotals::add(const CellConfusionTotals& o) {
  cells += o.cells, cells_without_points += o.cells_without_points;
  flat += o.flat, flat_with_points += o.flat_with_points, flat_rejected += o.flat_rejected;
  unsafe_with_points += o.unsafe_with_points, unsafe_accepted += o.unsafe_accepted;
  for (std::size_t k = 0; k < flat_rejected_by.size(); ++k)
    flat_rejected_by[k] += o.flat_rejected_by[k];
  rejected_partial += o.rejected_partial, rejected_beside_empty += o.rejected_beside_empty;
  rejected_near_cable += o.rejected_near_cable;
  level_slope_deg.insert(level_slope_deg.end(), o.level_slope_deg.begin(), o.level_slope_deg.end());
  level_slope_over_sigma.insert(level_slope_over_sigma.end(), o.level_slope_over_sigma.begin(),
                                o.level_slope_over_sigma.end());
  unsafe.insert(unsafe.end(), o.unsafe.begin(), o.unsafe.end());
}

double CellConfusionTotals::flat_rejected_percent() const {
  return flat_with_points > 0 ? 100.0 * flat_rejected / flat_with_points : 0.0;
}

double CellConfusionTotals::without_points_percent() const {
  return cells > 0 ? 100.0 * cells_without_points / cells : 0.0;
}

namespace {

// Whether camera point (x, y, z) of a capture is inside its image.
bool inside_image(const CaptureOutcome& c, const std::array<double, 3>& p) {
  const PlaneGrid& g = c.analysis.grid;
  if (!g.has_camera || !(p[2] > 0)) return false;
  const double col = g.fx_px * p[0] / p[2] + g.cx_px, row = g.fy_px * p[1] / p[2] + g.cy_px;
  return col >= -0.5 && row >= -0.5 && col <= g.width_px - 0.5 && row <= g.height_px - 0.5;
}

}  // namespace

std::vector<std::uint8_t> fused_cells_seen(const CaptureOutcome& map, const CaptureOutcome& first,
                                           const CaptureOutcome& second) {
  const PlaneGrid& g = map.analysis.grid;
  std::vector<std::uint8_t> seen(g.cells.size(), 0);
  const double z_m = median_depth_m(map.capture.cloud);
  if (!g.has_camera || !std::isfinite(z_m)) return seen;
  // The map is in the second view's frame; the first's is one level motion away.
  const LevelTransform to_first = capture_to_capture(second, first);
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    const CellPlane& cell = g.cells[i];
    const double col = 0.5 * (cell.col0 + cell.col1 - 1), row = 0.5 * (cell.row0 + cell.row1 - 1);
    const std::array<double, 3> p{(col - g.cx_px) / g.fx_px * z_m, (row - g.cy_px) / g.fy_px * z_m,
                                  z_m};
    seen[i] = inside_image(second, p) || inside_image(first, to_first.apply(p[0], p[1], p[2]));
  }
  return seen;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t rank = std::size_t(std::ceil(q * double(v.size())));
  return v[std::clamp<std::size_t>(rank, 1, v.size()) - 1];
}

CellConfusionTotals capture_cell_confusion(const sim::World& world, const CaptureOutcome& c,
                                           const CellTruthLimits& limits, std::uint64_t seed,
                                           int view, const std::vector<std::uint8_t>* analysed) {
  CellConfusionTotals out;
  const PlaneGrid& g = c.analysis.grid;
  const Traversability& t = c.analysis.traversability;
  const double z_median_m = median_depth_m(c.capture.cloud);
  if (!g.has_camera || !std::isfinite(z_median_m) || t.verdict.size() != g.cells.size()) return out;
  SiteTruthRule rule;
  rule.sample_m = limits.sample_m;
  rule.max_slope_deg = t.slope_limit_deg;
  rule.max_step_m = limits.flat_step_m;
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    if (analysed && (i >= analysed->size() || !(*analysed)[i])) continue;
    const CellPlane& cell = g.cells[i];
    const double z_m = cell.valid ? cell.centroid_z_m : z_median_m;
    const SiteTruth truth = quad_terrain_truth(world, cell_quad_m(c, cell, z_m), rule);
    const bool flat = truth.safe;
    const bool unsafe =
        truth.slope_deg > limits.unsafe_slope_deg || truth.step_m > limits.unsafe_step_m;
    const CellVerdict verdict = t.verdict[i];
    ++out.cells;
    out.flat += flat;
    if (!cell.valid) {
      ++out.cells_without_points;
      continue;
    }
    if (unsafe) {
      ++out.unsafe_with_points;
      if (verdict == CellVerdict::kAcceptable) {
        ++out.unsafe_accepted;
        out.unsafe.push_back({seed, view, cell.row, cell.col, cell.points, truth.slope_deg,
                              truth.step_m, cell.slope_deg});
      }
    }
    if (!flat) continue;
    ++out.flat_with_points;
    if (truth.slope_deg < 1.0) {
      out.level_slope_deg.push_back(cell.slope_deg);
      if (cell.slope_sigma_deg > 0)
        out.level_slope_over_sigma.push_back(cell.slope_deg / cell.slope_sigma_deg);
    }
    if (verdict == CellVerdict::kAcceptable) continue;
    ++out.flat_rejected;
    ++out.flat_rejected_by[std::size_t(verdict)];
    out.rejected_partial += cell.points < limits.partial_points;
    out.rejected_beside_empty += beside_empty(g, cell);
    const WorldPoint p = cell_world_position(c, cell.row, cell.col);
    out.rejected_near_cable +=
        horizontal_cable_distance_m(world, p.east_m, p.north_m) < limits.near_cable_m;
  }
  return out;
}

}  // namespace nadir::cli
