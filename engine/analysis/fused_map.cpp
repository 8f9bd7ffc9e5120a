// Two views on one canvas: the target's pixels kept, the other's points
// projected into the holes and the border around them.
#include "engine/analysis/fused_map.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/common/stopwatch.h"

namespace nadir {
namespace {

bool kept(const std::vector<std::uint8_t>& skip, std::size_t k) {
  return skip.size() != 0 ? k < skip.size() && skip[k] == 0 : true;
}

// The target's pinhole model and where a moved point of the other view
// falls on the target's (unextended) image.
struct Projector {
  double fx, fy, cx, cy;
  const LevelTransform& t;

  // Pixel (col, row) and depth of a point of the other view; z <= 0 when it
  // lies behind the camera.
  std::array<double, 3> project(const CloudPoint& p) const {
    const std::array<double, 3> q = t.apply(p.x_m, p.y_m, p.z_m);
    if (!(q[2] > 0)) return {0, 0, -1};
    return {fx * q[0] / q[2] + cx, fy * q[1] / q[2] + cy, q[2]};
  }
};

// Pixels a cell unit spans: the fewest whole cells whose width in pixels is
// a whole number (640 px in 30 cells: 3 cells, 64 px), so that the canvas's
// grid has the target's cells exactly where the target has them.
struct CellUnit {
  int cells, px;
};
CellUnit cell_unit(int image_px, int cells) {
  const int g = std::gcd(image_px, cells);
  const int unit_cells = cells / std::max(1, g);
  return {unit_cells, unit_cells * image_px / std::max(1, cells)};
}

// Whole units covering `need_px` beyond the image, at most `max_px`.
int units_for(double need_px, const CellUnit& u, double max_px) {
  if (!(need_px > 0) || u.px <= 0) return 0;
  const double px = std::min(need_px, max_px);
  return int(std::ceil(px / u.px));
}

struct Canvas {
  int left = 0, top = 0, width = 0, height = 0, rows = 0, cols = 0;
};

// How far the other view's points reach beyond the target image.
Canvas plan_canvas(const PointCloud& target, const TerrainParams& terrain, const PointCloud& other,
                   const std::vector<std::uint8_t>& other_skip, const Projector& proj) {
  double lo_c = 0, hi_c = target.width - 1, lo_r = 0, hi_r = target.height - 1;
  for (std::size_t k = 0; k < other.points.size(); ++k) {
    if (!kept(other_skip, k)) continue;
    const auto [c, r, z] = proj.project(other.points[k]);
    if (!(z > 0) || !std::isfinite(c) || !std::isfinite(r)) continue;
    lo_c = std::min(lo_c, c), hi_c = std::max(hi_c, c);
    lo_r = std::min(lo_r, r), hi_r = std::max(hi_r, r);
  }
  const int grid_rows = std::clamp(terrain.grid_rows, 1, 4096);
  const int grid_cols = std::clamp(terrain.grid_cols, 1, 4096);
  const CellUnit uc = cell_unit(target.width, grid_cols), ur = cell_unit(target.height, grid_rows);
  const double max_c = kMaxCanvasGrowth * target.width, max_r = kMaxCanvasGrowth * target.height;
  const int left = units_for(-lo_c + 0.5, uc, max_c),
            right = units_for(hi_c + 0.5 - target.width + 1, uc, max_c);
  const int top = units_for(-lo_r + 0.5, ur, max_r),
            bottom = units_for(hi_r + 0.5 - target.height + 1, ur, max_r);
  Canvas cv;
  cv.left = left * uc.px;
  cv.top = top * ur.px;
  cv.width = target.width + (left + right) * uc.px;
  cv.height = target.height + (top + bottom) * ur.px;
  cv.cols = grid_cols + (left + right) * uc.cells;
  cv.rows = grid_rows + (top + bottom) * ur.cells;
  return cv;
}

// The target image at its place on the canvas, black around it.
RgbImage canvas_image(const PointCloud& target, const Canvas& cv) {
  RgbImage img;
  img.width = cv.width;
  img.height = cv.height;
  img.rgb.assign(std::size_t(cv.width) * std::size_t(cv.height) * 3, 0);
  if (target.image.width != target.width || target.image.height != target.height) return img;
  const std::size_t row_bytes = std::size_t(target.width) * 3;
  for (int r = 0; r < target.height; ++r)
    std::copy_n(target.image.rgb.begin() + std::ptrdiff_t(std::size_t(r) * row_bytes), row_bytes,
                img.rgb.begin() + std::ptrdiff_t((std::size_t(r + cv.top) * std::size_t(cv.width) +
                                                  std::size_t(cv.left)) *
                                                 3));
  return img;
}

}  // namespace

FusedCloud fuse_clouds(const PointCloud& target, const std::vector<std::uint8_t>& target_skip,
                       const PlaneGrid& target_grid, const PointCloud& other,
                       const std::vector<std::uint8_t>& other_skip,
                       const LevelTransform& other_to_target, const TerrainParams& terrain) {
  FusedCloud out;
  Canvas cv{0,
            0,
            target.width,
            target.height,
            std::clamp(terrain.grid_rows, 1, 4096),
            std::clamp(terrain.grid_cols, 1, 4096)};
  const Projector proj{target_grid.fx_px, target_grid.fy_px, target_grid.cx_px, target_grid.cy_px,
                       other_to_target};
  out.fused = target_grid.has_camera && target.width > 0 && target.height > 0;
  if (out.fused) cv = plan_canvas(target, terrain, other, other_skip, proj);
  out.offset_col_px = cv.left;
  out.offset_row_px = cv.top;
  out.grid_rows = cv.rows;
  out.grid_cols = cv.cols;
  PointCloud& fused = out.cloud;
  fused.width = cv.width;
  fused.height = cv.height;
  fused.time = target.time;
  fused.image = canvas_image(target, cv);

  // Which point holds each canvas pixel: the target's first, then the
  // nearest of the other's.
  constexpr int kNone = -1;
  std::vector<int> owner(std::size_t(cv.width) * std::size_t(cv.height), kNone);
  fused.points.reserve(target.points.size() + (out.fused ? other.points.size() : 0));
  for (std::size_t k = 0; k < target.points.size(); ++k) {
    if (!kept(target_skip, k)) continue;
    CloudPoint p = target.points[k];
    if (p.row >= target.height || p.col >= target.width) continue;
    p.row = std::uint16_t(p.row + cv.top);
    p.col = std::uint16_t(p.col + cv.left);
    owner[std::size_t(p.row) * std::size_t(cv.width) + p.col] = int(fused.points.size());
    fused.points.push_back(p);
  }
  out.target_points = int(fused.points.size());
  if (!out.fused) return out;

  const double cx = proj.cx + cv.left, cy = proj.cy + cv.top;
  for (std::size_t k = 0; k < other.points.size(); ++k) {
    if (!kept(other_skip, k)) continue;
    const auto [c, r, z] = proj.project(other.points[k]);
    if (!(z > 0)) continue;
    const double col = std::floor(c + cv.left + 0.5), row = std::floor(r + cv.top + 0.5);
    if (!(col >= 0 && row >= 0 && col < cv.width && row < cv.height)) continue;
    int& slot = owner[std::size_t(row) * std::size_t(cv.width) + std::size_t(col)];
    if (slot != kNone && (slot < out.target_points || fused.points[std::size_t(slot)].z_m <= z))
      continue;
    CloudPoint p = other.points[k];
    p.row = std::uint16_t(row);
    p.col = std::uint16_t(col);
    p.z_m = float(z);
    p.x_m = float(z * (col - cx) / proj.fx);
    p.y_m = float(z * (row - cy) / proj.fy);
    if (slot == kNone) {
      slot = int(fused.points.size());
      fused.points.push_back(p);
    } else {
      fused.points[std::size_t(slot)] = p;
    }
  }
  out.other_points = int(fused.points.size()) - out.target_points;
  // The other view's colours where the target image has none to show.
  for (std::size_t k = std::size_t(out.target_points); k < fused.points.size(); ++k) {
    const CloudPoint& p = fused.points[k];
    const bool inside_target = p.row >= cv.top && p.row < cv.top + target.height &&
                               p.col >= cv.left && p.col < cv.left + target.width &&
                               !target.image.empty();
    if (inside_target) continue;
    std::uint8_t* px = &fused.image.rgb[(std::size_t(p.row) * std::size_t(cv.width) + p.col) * 3];
    px[0] = p.r, px[1] = p.g, px[2] = p.b;
  }
  return out;
}

SiteAnalysis analyze_fused_cloud(const FusedCloud& fused, const AnalysisParams& params,
                                 std::vector<CableGround> cables, AnalysisWorkspace* workspace) {
  AnalysisWorkspace own;
  AnalysisWorkspace& ws = workspace ? *workspace : own;
  TerrainParams terrain = params.terrain;
  terrain.grid_rows = fused.grid_rows;
  terrain.grid_cols = fused.grid_cols;
  SiteAnalysis result;
  const double cpu0 = thread_cpu_ms();
  const Stopwatch total;
  Stopwatch step;
  result.grid = fit_plane_grid(fused.cloud, terrain, ws.planes);
  result.timings.planes_ms = step.elapsed_ms();
  result.cable_grounds = std::move(cables);
  judge_ground(result, {fused.cloud, nullptr}, terrain, params.site, ws);
  result.timings.total_ms = total.elapsed_ms();
  result.timings.total_cpu_ms = thread_cpu_ms() - cpu0;
  return result;
}

}  // namespace nadir
