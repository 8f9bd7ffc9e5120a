// Plane fit over a ground disc: cells by bounding box, points by distance.
#include "engine/terrain/ground_disc.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace nadir {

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

namespace {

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

}  // namespace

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

}  // namespace nadir
