// The ground lattice: which points it holds (those a disc's cell search
// reaches), the bin size, and the per-row prefix sums.
#include "engine/terrain/ground_lattice.h"

#include <limits>

namespace nadir {

namespace {

// A point's plane-grid cell as CellPointIndex finds it (by its pixel, rows
// and columns past the grid's last clamped to it).
struct PixelCell {
  std::vector<int> row_part, col_part;
  explicit PixelCell(const PlaneGrid& grid) {
    row_part.resize(std::size_t(std::max(grid.height_px, 1)));
    col_part.resize(std::size_t(std::max(grid.width_px, 1)));
    for (std::size_t r = 0; r < row_part.size(); ++r)
      row_part[r] = grid.cell_index_of_pixel(double(r), 0);
    for (std::size_t c = 0; c < col_part.size(); ++c)
      col_part[c] = grid.cell_index_of_pixel(0, double(c));
  }
  int of(int row, int col) const {
    return row_part[std::size_t(std::min(row, int(row_part.size()) - 1))] +
           col_part[std::size_t(std::min(col, int(col_part.size()) - 1))];
  }
};

}  // namespace

void LatticeLayer::build(HugeVector<LatticePoint>& points, const std::array<double, 3>& ref,
                         double points_per_bin) {
  rows_ = cols_ = 0;
  ref_ = ref;
  if (points.empty()) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf;
  for (const LatticePoint& p : points) {
    x_lo = std::min(x_lo, double(p.x_m)), x_hi = std::max(x_hi, double(p.x_m));
    y_lo = std::min(y_lo, double(p.y_m)), y_hi = std::max(y_hi, double(p.y_m));
  }
  // About points_per_bin a bin where the points spread evenly, and at most
  // a few bins a point where they do not.
  const double held = double(points.size());
  const double area = std::max((x_hi - x_lo) * (y_hi - y_lo), 1e-12);
  bin_m_ = std::max(std::sqrt(area / held * points_per_bin), 1e-6);
  while (std::ceil((x_hi - x_lo) / bin_m_ + 1) * std::ceil((y_hi - y_lo) / bin_m_ + 1) >
         4 * held + 16)
    bin_m_ *= 1.5;
  inv_bin_ = 1 / bin_m_;
  x0_ = x_lo, y0_ = y_lo;
  cols_ = int(std::floor((x_hi - x0_) * inv_bin_)) + 1;
  rows_ = int(std::floor((y_hi - y0_) * inv_bin_)) + 1;
  const auto bin_of = [&](const LatticePoint& p) {
    const int c = std::min(cols_ - 1, int((p.x_m - x0_) * inv_bin_));
    const int r = std::min(rows_ - 1, int((p.y_m - y0_) * inv_bin_));
    return std::size_t(r) * std::size_t(cols_) + std::size_t(c);
  };
  const std::size_t bins = std::size_t(rows_) * std::size_t(cols_);
  start_.assign(bins + 1, 0);
  for (const LatticePoint& p : points) ++start_[bin_of(p) + 1];
  for (std::size_t b = 1; b <= bins; ++b) start_[b] += start_[b - 1];
  points_.resize(points.size());
  pre_n_.assign(start_.begin(), start_.end() - 1);  // each bin's next free slot
  for (const LatticePoint& p : points) points_[std::size_t(pre_n_[bin_of(p)]++)] = p;
  // Per row, the prefix sums over its bins, about the reference point (near
  // every point, so the sums stay small and precise).
  pre_n_.resize(std::size_t(rows_) * std::size_t(cols_ + 1));
  pre_.resize(pre_n_.size());
  for (int j = 0; j < rows_; ++j) {
    Sums run;
    int n = 0;
    pre_n_[entry(j, 0)] = 0;
    pre_[entry(j, 0)] = run;
    for (int c = 0; c < cols_; ++c) {
      const std::size_t b = std::size_t(j) * std::size_t(cols_) + std::size_t(c);
      for (int k = start_[b]; k < start_[b + 1]; ++k) {
        const LatticePoint& p = points_[std::size_t(k)];
        const double u = p.x_m - ref_[0], v = p.y_m - ref_[1], w = p.z_m - ref_[2];
        run.su += u, run.sv += v, run.sw += w;
        run.suu += u * u, run.suv += u * v, run.svv += v * v;
        run.suw += u * w, run.svw += v * w;
      }
      n += start_[b + 1] - start_[b];
      pre_n_[entry(j, c + 1)] = n;
      pre_[entry(j, c + 1)] = run;
    }
  }
}

void GroundLattice::build(const PointCloud& cloud, const PlaneGrid& grid,
                          const std::vector<std::uint8_t>* skip, double points_per_bin) {
  exact_ = true;
  used_ = 0;
  inside_.clear();
  outside_.clear();
  const std::size_t np = cloud.points.size();
  if (grid.cells.empty() || grid.cell_index_of_pixel(0, 0) < 0 || np == 0) return;
  const bool skipping = skip && skip->size() == np;
  const PixelCell pixels(grid);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double x_lo = kInf, x_hi = -kInf, y_lo = kInf, y_hi = -kInf, z_sum = 0;
  for (std::size_t k = 0; k < np; ++k) {
    const CloudPoint& p = cloud.points[k];
    if (skipping && (*skip)[k]) continue;
    const int cell_index = pixels.of(p.row, p.col);
    const CellPlane& cell = grid.cells[std::size_t(cell_index)];
    // Points of a cell without points are never visited, nor are points
    // without a finite x/y ever within a disc.
    if (cell.points == 0 || !std::isfinite(p.x_m) || !std::isfinite(p.y_m)) continue;
    if (!std::isfinite(p.z_m) ||
        std::isnan(cell.x_min_m + cell.x_max_m + cell.y_min_m + cell.y_max_m)) {
      exact_ = false;
      return;
    }
    x_lo = std::min(x_lo, double(p.x_m)), x_hi = std::max(x_hi, double(p.x_m));
    y_lo = std::min(y_lo, double(p.y_m)), y_hi = std::max(y_hi, double(p.y_m));
    z_sum += p.z_m;
    const LatticePoint q{p.x_m, p.y_m, p.z_m};
    if (p.x_m < cell.x_min_m || p.x_m > cell.x_max_m || p.y_m < cell.y_min_m ||
        p.y_m > cell.y_max_m)
      outside_.push_back({cell_index, q});
    else
      inside_.push_back(q);
  }
  const std::size_t held = inside_.size() + outside_.size();
  if (held == 0) return;
  ref_ = {0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi), z_sum / double(held)};
  const auto box = [&](int cell) -> std::array<double, 4> {
    const CellPlane& c = grid.cells[std::size_t(cell)];
    return {c.x_min_m, c.y_min_m, c.x_max_m, c.y_max_m};
  };
  const auto add_layer = [&](HugeVector<LatticePoint>& points, const std::array<double, 4>& b) {
    if (layers_.size() <= std::size_t(used_)) layers_.resize(std::size_t(used_) + 1);
    if (boxes_.size() <= std::size_t(used_)) boxes_.resize(std::size_t(used_) + 1);
    layers_[std::size_t(used_)].build(points, ref_, points_per_bin);
    boxes_[std::size_t(used_)] = b;
    ++used_;
  };
  add_layer(inside_, {-kInf, -kInf, kInf, kInf});
  // The others a layer per cell, but the sparse cells (their box never
  // set: all at the origin) share one layer; a sort only for the rest, which
  // are rare (two cells with one box would only be two layers).
  const std::array<double, 4> unset{0, 0, 0, 0};
  const auto rest = std::partition(outside_.begin(), outside_.end(),
                                   [&](const auto& q) { return box(q.first) == unset; });
  std::sort(rest, outside_.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t first = 0; first < outside_.size();) {
    const std::array<double, 4> b = box(outside_[first].first);
    const bool sparse = first < std::size_t(rest - outside_.begin());
    const std::size_t end = sparse ? std::size_t(rest - outside_.begin()) : outside_.size();
    group_.clear();
    std::size_t last = first;
    for (; last < end && (sparse || outside_[last].first == outside_[first].first); ++last)
      group_.push_back(outside_[last].second);
    add_layer(group_, b);
    first = last;
  }
}

std::pair<int, int> LatticeLayer::count_bounds(double x, double y, double r) const {
  int inner = 0, edge = 0;
  rows_of_disc(x, y, r, [&](int j, int c0, int c1, int i0, int i1) {
    const int all = pre_n_[entry(j, c1 + 1)] - pre_n_[entry(j, c0)];
    const int in = i0 <= i1 ? pre_n_[entry(j, i1 + 1)] - pre_n_[entry(j, i0)] : 0;
    inner += in;
    edge += all - in;
  });
  return {inner, inner + edge};
}

namespace {

// The points of bins [c0, c1] of a row, less [i0, i1]: the edge's bins.
template <typename Visit>
void visit_edge(const LatticePoint* points, const int* row_start, int c0, int c1, int i0, int i1,
                Visit visit) {
  const auto run = [&](int a, int b) {  // bins [a, b]
    for (int k = row_start[a]; k < row_start[b + 1]; ++k) visit(points[k]);
  };
  if (i0 > i1) {
    run(c0, c1);
    return;
  }
  if (c0 < i0) run(c0, i0 - 1);
  if (i1 < c1) run(i1 + 1, c1);
}

}  // namespace

int LatticeLayer::count(double x, double y, double r) const {
  int n = 0;
  rows_of_disc(x, y, r, [&](int j, int c0, int c1, int i0, int i1) {
    if (i0 <= i1) n += pre_n_[entry(j, i1 + 1)] - pre_n_[entry(j, i0)];
    const int* row_start = start_.data() + std::size_t(j) * std::size_t(cols_);
    visit_edge(points_.data(), row_start, c0, c1, i0, i1, [&](const LatticePoint& p) {
      const double dx = p.x_m - x, dy = p.y_m - y;
      n += dx * dx + dy * dy <= r * r;
    });
  });
  return n;
}

void LatticeLayer::add_moments(double x, double y, double r, DiscMoments& out) const {
  // Whole bins' sums about the reference, moved to the disc's centre below;
  // the edge's points straight about the centre.
  Sums in;
  int n_in = 0;
  DiscMoments& m = out;
  rows_of_disc(x, y, r, [&](int j, int c0, int c1, int i0, int i1) {
    if (i0 <= i1) {
      const Sums& a = pre_[entry(j, i1 + 1)];
      const Sums& b = pre_[entry(j, i0)];
      n_in += pre_n_[entry(j, i1 + 1)] - pre_n_[entry(j, i0)];
      in.su += a.su - b.su, in.sv += a.sv - b.sv, in.sw += a.sw - b.sw;
      in.suu += a.suu - b.suu, in.suv += a.suv - b.suv, in.svv += a.svv - b.svv;
      in.suw += a.suw - b.suw, in.svw += a.svw - b.svw;
    }
    const int* row_start = start_.data() + std::size_t(j) * std::size_t(cols_);
    visit_edge(points_.data(), row_start, c0, c1, i0, i1, [&](const LatticePoint& p) {
      const double dx = p.x_m - x, dy = p.y_m - y;
      if (!(dx * dx + dy * dy <= r * r)) return;
      const double w = p.z_m - ref_[2];
      ++m.n;
      m.sx += dx, m.sy += dy, m.sz += w;
      m.sxx += dx * dx, m.sxy += dx * dy, m.syy += dy * dy;
      m.sxz += dx * w, m.syz += dy * w;
    });
  });
  // u = dx + X with X the centre about the reference.
  const double X = x - ref_[0], Y = y - ref_[1], n = n_in;
  const double sx = in.su - n * X, sy = in.sv - n * Y;
  m.n += n_in;
  m.sx += sx, m.sy += sy, m.sz += in.sw;
  m.sxx += in.suu - 2 * X * in.su + n * X * X;
  m.syy += in.svv - 2 * Y * in.sv + n * Y * Y;
  m.sxy += in.suv - X * in.sv - Y * in.su + n * X * Y;
  m.sxz += in.suw - X * in.sw;
  m.syz += in.svw - Y * in.sw;
}

std::pair<int, int> GroundLattice::count_bounds(double x, double y, double r) const {
  std::pair<int, int> n{0, 0};
  for_each_layer(x, y, r, [&](const LatticeLayer& l) {
    const auto [least, most] = l.count_bounds(x, y, r);
    n.first += least, n.second += most;
  });
  return n;
}

int GroundLattice::count(double x, double y, double r) const {
  int n = 0;
  for_each_layer(x, y, r, [&](const LatticeLayer& l) { n += l.count(x, y, r); });
  return n;
}

DiscMoments GroundLattice::moments(double x, double y, double r) const {
  DiscMoments m;
  for_each_layer(x, y, r, [&](const LatticeLayer& l) { l.add_moments(x, y, r, m); });
  return m;
}

}  // namespace nadir
