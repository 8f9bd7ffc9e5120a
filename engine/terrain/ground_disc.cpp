// Plane fit over a ground disc: cells by bounding box (found a grid row at
// a time), points by distance.
#include "engine/terrain/ground_disc.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace nadir {

namespace {

// PlaneGrid::cell_index_of_pixel once per pixel row and column (it walks
// from a guess by integer divisions): a point's cell is then two look-ups.
// Row r's part is the index of (r, 0), column c's that of (0, c).
struct PixelCells {
  bool none = true;  // the grid has no cells
  std::vector<int> row_part, col_part;
  int of(int row, int col) const {
    return row_part[std::size_t(std::min(row, int(row_part.size()) - 1))] +
           col_part[std::size_t(std::min(col, int(col_part.size()) - 1))];
  }
};

PixelCells pixel_cells(const PlaneGrid& grid) {
  PixelCells t;
  t.none = grid.cell_index_of_pixel(0, 0) < 0;
  if (t.none) return t;
  t.row_part.resize(std::size_t(std::max(grid.height_px, 1)));
  t.col_part.resize(std::size_t(std::max(grid.width_px, 1)));
  for (std::size_t r = 0; r < t.row_part.size(); ++r)
    t.row_part[r] = grid.cell_index_of_pixel(double(r), 0);
  for (std::size_t c = 0; c < t.col_part.size(); ++c)
    t.col_part[c] = grid.cell_index_of_pixel(0, double(c));
  return t;
}

// The first of columns [0, n) where `is` holds, n when none: it holds from
// some column on.
template <typename Pred>
int first_column(int n, Pred is) {
  int lo = 0;
  for (int hi = n; lo < hi;) {
    const int mid = (lo + hi) / 2;
    is(mid) ? hi = mid : lo = mid + 1;
  }
  return lo;
}

bool nan_box(const CellPlane& c) {
  return std::isnan(c.x_min_m) || std::isnan(c.x_max_m) || std::isnan(c.y_min_m) ||
         std::isnan(c.y_max_m);
}

}  // namespace

CellPointIndex::CellPointIndex(const PointCloud& cloud, const PlaneGrid& grid,
                               const std::vector<std::uint8_t>* skip)
    : start_(grid.cells.size() + 1, 0) {
  const bool skipping = skip && skip->size() == cloud.points.size();
  const PixelCells pixels = pixel_cells(grid);
  // Two look-ups again rather than a cell a point stored: 1.2 MB of fresh
  // memory a call at 640 x 480 cost more in page faults than the look-ups.
  const auto cell_of = [&](std::size_t k) {
    if (grid.cells.empty() || pixels.none || (skipping && (*skip)[k])) return -1;
    return pixels.of(cloud.points[k].row, cloud.points[k].col);
  };
  for (std::size_t k = 0; k < cloud.points.size(); ++k)
    if (const int c = cell_of(k); c >= 0) ++start_[std::size_t(c) + 1];
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  std::vector<int> next(start_.begin(), start_.end() - 1);
  order_.reserve(std::size_t(start_.back()));  // every entry written below
  constexpr float kInf = std::numeric_limits<float>::infinity();
  box_.assign(grid.cells.size(), {kInf, kInf, -kInf, -kInf});
  boxed_.assign(grid.cells.size(), 1);
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const int c = cell_of(k);
    if (c < 0) continue;
    order_[std::size_t(next[std::size_t(c)]++)] = int(k);
    const CloudPoint& p = cloud.points[k];
    std::array<float, 4>& b = box_[std::size_t(c)];
    b = {std::min(b[0], p.x_m), std::min(b[1], p.y_m), std::max(b[2], p.x_m),
         std::max(b[3], p.y_m)};
    boxed_[std::size_t(c)] &= std::isfinite(p.x_m) && std::isfinite(p.y_m);
  }
  index_rows(grid);
}

bool CellPointIndex::matches(const PlaneGrid& grid) const {
  return rows_ > 0 && grid.rows == rows_ && grid.cols == cols_ &&
         grid.cells.size() == std::size_t(rows_) * std::size_t(cols_);
}

void CellPointIndex::index_rows(const PlaneGrid& grid) {
  if (grid.rows <= 0 || grid.cells.size() != std::size_t(grid.rows) * std::size_t(grid.cols))
    return;  // rows_ stays 0: matches nothing, every cell is asked
  rows_ = grid.rows;
  cols_ = grid.cols;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  row_y0_.assign(std::size_t(rows_), kInf);
  row_y1_.assign(std::size_t(rows_), -kInf);
  row_nan_.assign(std::size_t(rows_), 0);
  max_x1_.resize(grid.cells.size());
  min_x0_.resize(grid.cells.size());
  for (int r = 0; r < rows_; ++r) {
    const std::size_t row = std::size_t(r), first = row * std::size_t(cols_);
    double run = -kInf;
    for (std::size_t i = first; i < first + std::size_t(cols_); ++i) {
      const CellPlane& c = grid.cells[i];
      if (c.points > 0) {
        row_nan_[row] |= nan_box(c);
        row_y0_[row] = std::min(row_y0_[row], c.y_min_m);
        row_y1_[row] = std::max(row_y1_[row], c.y_max_m);
        run = std::max(run, c.x_max_m);
      }
      max_x1_[i] = run;
    }
    run = kInf;
    for (std::size_t i = first + std::size_t(cols_); i-- > first;) {
      if (grid.cells[i].points > 0) run = std::min(run, grid.cells[i].x_min_m);
      min_x0_[i] = run;
    }
  }
}

std::pair<int, int> CellPointIndex::columns_near(int row, double x_m, double y_m,
                                                 double radius_m) const {
  const std::size_t r = std::size_t(row);
  if (row_nan_[r]) return {0, cols_ - 1};
  const double r2 = radius_m * radius_m;
  const double dy = std::max({row_y0_[r] - y_m, 0.0, y_m - row_y1_[r]});
  if (dy * dy > r2) return {0, -1};
  // Cells up to c lie left of the disc when even the rightmost box edge so
  // far does (the box test's dx is at least x - that edge); alike on the right.
  const double* x1 = max_x1_.data() + r * std::size_t(cols_);
  const double* x0 = min_x0_.data() + r * std::size_t(cols_);
  const auto far = [r2](double d) { return d > 0 && d * d > r2; };
  const int first = first_column(cols_, [&](int c) { return !far(x_m - x1[c]); });
  const int beyond = first_column(cols_, [&](int c) { return far(x0[c] - x_m); });
  return {first, beyond - 1};
}

bool CellPointIndex::cell_within(int cell, double x_m, double y_m, double radius_m) const {
  if (!boxed_[std::size_t(cell)]) return false;
  const std::array<float, 4>& b = box_[std::size_t(cell)];
  const double dx = std::max(std::abs(b[0] - x_m), std::abs(b[2] - x_m));
  const double dy = std::max(std::abs(b[1] - y_m), std::abs(b[3] - y_m));
  return dx * dx + dy * dy <= radius_m * radius_m;
}

namespace {

bool box_meets_disc(const CellPlane& c, double x, double y, double r) {
  const double dx = std::max({c.x_min_m - x, 0.0, x - c.x_max_m});
  const double dy = std::max({c.y_min_m - y, 0.0, y - c.y_max_m});
  return dx * dx + dy * dy <= r * r;
}

// The cells with points whose box meets the disc, in index order (the sums
// of a fit are then added in the same order, whichever way they are found).
template <typename Visit>
void for_each_cell_in_disc(const PlaneGrid& grid, const CellPointIndex& index, double x, double y,
                           double r, Visit visit) {
  const auto consider = [&](std::size_t c) {
    const CellPlane& cell = grid.cells[c];
    if (cell.points > 0 && box_meets_disc(cell, x, y, r)) visit(int(c));
  };
  if (!index.matches(grid)) {
    for (std::size_t c = 0; c < grid.cells.size(); ++c) consider(c);
    return;
  }
  for (int row = 0; row < grid.rows; ++row) {
    const auto [first, last] = index.columns_near(row, x, y, r);
    for (int col = first; col <= last; ++col)
      consider(std::size_t(row) * std::size_t(grid.cols) + std::size_t(col));
  }
}

template <typename Visit>
void for_each_point_in_disc(const PointCloud& cloud, const PlaneGrid& grid,
                            const CellPointIndex& index, double x, double y, double r,
                            Visit visit) {
  for_each_cell_in_disc(grid, index, x, y, r, [&](int c) {
    for (const int* k = index.begin(c); k != index.end(c); ++k) {
      const CloudPoint& p = cloud.points[std::size_t(*k)];
      const double dx = p.x_m - x, dy = p.y_m - y;
      if (dx * dx + dy * dy <= r * r) visit(p);
    }
  });
}

}  // namespace

int count_ground_disc_points(const PointCloud& cloud, const PlaneGrid& grid,
                             const CellPointIndex& index, double x_m, double y_m, double radius_m) {
  int n = 0;
  for_each_cell_in_disc(grid, index, x_m, y_m, radius_m, [&](int c) {
    if (index.cell_within(c, x_m, y_m, radius_m)) {
      n += int(index.end(c) - index.begin(c));
      return;
    }
    for (const int* k = index.begin(c); k != index.end(c); ++k) {
      const CloudPoint& p = cloud.points[std::size_t(*k)];
      const double dx = p.x_m - x_m, dy = p.y_m - y_m;
      n += dx * dx + dy * dy <= radius_m * radius_m;
    }
  });
  return n;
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

}  // namespace nadir
