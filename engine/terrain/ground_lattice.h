// The ground points of a cloud on fixed square lattices of ground x/y,
// built once per site choice: per-bin counts and plane-fit moments with
// per-row prefix sums, so that a disc's whole bins cost O(1) a lattice row
// and only the bins its edge crosses visit their points.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/cloud/point_cloud.h"
#include "engine/common/huge_page_allocator.h"
#include "engine/terrain/plane_grid.h"

namespace nadir {

// Sums over the points of a disc for the plane z = a x + b y + c: x and y
// about the disc's centre, z about GroundLattice::z_ref_m.
struct DiscMoments {
  int n = 0;
  double sx = 0, sy = 0, sz = 0;
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
};

struct LatticePoint {
  float x_m = 0, y_m = 0, z_m = 0;
};

// One lattice over a set of points (see GroundLattice).
class LatticeLayer {
 public:
  // Sums of a bin's points about the reference (x, y, z) of the lattice.
  struct Sums {
    double su = 0, sv = 0, sw = 0, suu = 0, suv = 0, svv = 0, suw = 0, svw = 0;
  };

  // Bins `points` (reordered into the layer) about points_per_bin a bin.
  void build(HugeVector<LatticePoint>& points, const std::array<double, 3>& ref,
             double points_per_bin);

  std::pair<int, int> count_bounds(double x_m, double y_m, double radius_m) const;
  int count(double x_m, double y_m, double radius_m) const;
  void add_moments(double x_m, double y_m, double radius_m, DiscMoments& m) const;
  // The points of the bins meeting [x0_m, x1_m] x [y0_m, y1_m] that lie
  // within radius_m of (x_m, y_m) by a point's own test.
  template <typename Visit>
  void for_each_point(double x_m, double y_m, double radius_m, double x0_m, double x1_m,
                      double y0_m, double y1_m, Visit visit) const;
  // Each bin with points that a disc's edge crosses or lies within, as
  // (n, sums of u, v, w about the reference) — for estimates only.
  template <typename Visit>
  void for_each_bin_in_disc(double x_m, double y_m, double radius_m, Visit visit) const;

 private:
  // For each lattice row the disc meets: the row, its columns the disc
  // meets [c0, c1] and those wholly inside it [i0, i1] (i0 > i1: none).
  template <typename Row>
  void rows_of_disc(double x_m, double y_m, double radius_m, Row row) const;
  std::size_t entry(int row, int col) const {  // into the prefix arrays
    return std::size_t(row) * std::size_t(cols_ + 1) + std::size_t(col);
  }

  int rows_ = 0, cols_ = 0;
  double x0_ = 0, y0_ = 0, bin_m_ = 1, inv_bin_ = 1;
  std::array<double, 3> ref_{};
  HugeVector<int> start_;            // rows x cols + 1 offsets into points_
  HugeVector<LatticePoint> points_;  // grouped by bin, row by row
  HugeVector<int> pre_n_;            // per row, cols + 1 prefix counts
  HugeVector<Sums> pre_;             // per row, cols + 1 prefix sums
};

// The points fit_ground_disc would see through a CellPointIndex, in layers
// that answer exactly as its cell search: the points inside their cell's
// box in one layer (the disc's test alone decides them), and those outside
// it (the points of a cell too sparse for a plane, whose box is never set)
// in a layer for each such box, asked only when the box meets the disc.
class GroundLattice {
 public:
  // On `grid` less the points flagged in `skip`. The memory of an earlier
  // build is reused.
  void build(const PointCloud& cloud, const PlaneGrid& grid, const std::vector<std::uint8_t>* skip,
             double points_per_bin = 20);

  // False when a disc here could differ from fit_ground_disc's: a point
  // with a finite x/y but no finite depth, or a cell's box not a number.
  // Then nothing else may be asked.
  bool exact() const { return exact_; }
  double x_ref_m() const { return ref_[0]; }
  double y_ref_m() const { return ref_[1]; }
  double z_ref_m() const { return ref_[2]; }

  // The number of points within radius_m of (x_m, y_m) is in
  // [first, second]: whole bins inside, and those plus the bins the edge crosses.
  std::pair<int, int> count_bounds(double x_m, double y_m, double radius_m) const;
  // Exactly that number, by the test a point's own distance takes.
  int count(double x_m, double y_m, double radius_m) const;
  // The moments of those points (the same points, summed in another order).
  DiscMoments moments(double x_m, double y_m, double radius_m) const;
  // Those of them in a bin that meets [x0_m, x1_m] x [y0_m, y1_m] (a
  // superset of the points in it).
  template <typename Visit>
  void for_each_point(double x_m, double y_m, double radius_m, double x0_m, double x1_m,
                      double y0_m, double y1_m, Visit visit) const;
  template <typename Visit>
  void for_each_bin_in_disc(double x_m, double y_m, double radius_m, Visit visit) const;

 private:
  // The layers the cell search reaches for a disc: the first always, the
  // others when their box meets it (by the cell search's arithmetic).
  template <typename Layer>
  void for_each_layer(double x_m, double y_m, double radius_m, Layer layer) const;

  bool exact_ = true;
  std::array<double, 3> ref_{};
  std::vector<LatticeLayer> layers_;          // [0]: the points inside their box
  std::vector<std::array<double, 4>> boxes_;  // per layer: x_min, y_min, x_max, y_max
  int used_ = 0;                              // layers of this build
  // Scratch of the build.
  HugeVector<LatticePoint> inside_;
  HugeVector<std::pair<int, LatticePoint>> outside_;  // (cell, point)
  HugeVector<LatticePoint> group_;
};

template <typename Row>
void LatticeLayer::rows_of_disc(double x, double y, double r, Row row) const {
  if (rows_ == 0 || !(r >= 0) || !std::isfinite(x) || !std::isfinite(y)) return;
  // A bin counts as inside (or outside) only with this much to spare, far
  // more than the rounding of a point's bin or of its distance.
  const double eps = 1e-9 * (1 + std::abs(x) + std::abs(y) + r);
  const auto col_floor = [&](double xv) {
    return int(std::clamp(std::floor((xv - x0_) * inv_bin_), -1.0, double(cols_)));
  };
  const int j0 = std::max(0, int(std::max(-1.0, std::floor((y - r - eps - y0_) * inv_bin_))));
  const int j1 =
      std::min(rows_ - 1, int(std::min(double(rows_), std::floor((y + r + eps - y0_) * inv_bin_))));
  for (int j = j0; j <= j1; ++j) {
    const double yl = y0_ + j * bin_m_, yh = yl + bin_m_;
    const double near = std::max(0.0, std::max(yl - y, y - yh) - eps);
    const double far = std::max(std::abs(yl - y), std::abs(yh - y)) + eps;
    const double out2 = r * r - near * near;
    if (out2 < 0) continue;
    const double w_out = std::sqrt(out2) + eps;
    const int c0 = std::max(0, col_floor(x - w_out)),
              c1 = std::min(cols_ - 1, col_floor(x + w_out));
    if (c0 > c1) continue;
    int i0 = 1, i1 = 0;
    const double in2 = r * r - far * far;
    if (in2 > 0) {
      const double w_in = std::sqrt(in2) - eps;
      if (w_in > 0) {
        // Bins whose both edges lie within x -+ w_in.
        i0 = std::max(
            c0, int(std::ceil(std::clamp((x - w_in - x0_) * inv_bin_, -1.0, double(cols_) + 1))));
        i1 = std::min(c1, col_floor(x + w_in) - 1);
      }
    }
    row(j, c0, c1, i0, i1);
  }
}

template <typename Visit>
void LatticeLayer::for_each_point(double x, double y, double r, double x0, double x1, double y0,
                                  double y1, Visit visit) const {
  if (rows_ == 0 || !(x0 <= x1) || !(y0 <= y1)) return;
  const auto index = [&](double v, double origin, int n) {
    return int(std::clamp(std::floor((v - origin) * inv_bin_), -1.0, double(n)));
  };
  const int c0 = std::max(0, index(x0, x0_, cols_) - 1);
  const int c1 = std::min(cols_ - 1, index(x1, x0_, cols_) + 1);
  const int j0 = std::max(0, index(y0, y0_, rows_) - 1);
  const int j1 = std::min(rows_ - 1, index(y1, y0_, rows_) + 1);
  if (c0 > c1) return;
  for (int j = j0; j <= j1; ++j) {
    const std::size_t b0 = std::size_t(j) * std::size_t(cols_);
    const LatticePoint* p = points_.data() + start_[b0 + std::size_t(c0)];
    const LatticePoint* end = points_.data() + start_[b0 + std::size_t(c1) + 1];
    for (; p != end; ++p) {
      const double dx = p->x_m - x, dy = p->y_m - y;
      if (dx * dx + dy * dy <= r * r) visit(*p);
    }
  }
}

template <typename Visit>
void LatticeLayer::for_each_bin_in_disc(double x, double y, double r, Visit visit) const {
  rows_of_disc(x, y, r, [&](int j, int c0, int c1, int, int) {
    for (int c = c0; c <= c1; ++c) {
      const int n = pre_n_[entry(j, c + 1)] - pre_n_[entry(j, c)];
      if (n == 0) continue;
      const Sums& a = pre_[entry(j, c + 1)];
      const Sums& b = pre_[entry(j, c)];
      visit(n, a.su - b.su, a.sv - b.sv, a.sw - b.sw);
    }
  });
}

template <typename Layer>
void GroundLattice::for_each_layer(double x, double y, double r, Layer layer) const {
  for (int k = 0; k < used_; ++k) {
    if (k > 0) {
      // CellPointIndex's cell test (box_meets_disc), on the cell's box.
      const std::array<double, 4>& b = boxes_[std::size_t(k)];
      const double dx = std::max({b[0] - x, 0.0, x - b[2]});
      const double dy = std::max({b[1] - y, 0.0, y - b[3]});
      if (!(dx * dx + dy * dy <= r * r)) continue;
    }
    layer(layers_[std::size_t(k)]);
  }
}

template <typename Visit>
void GroundLattice::for_each_point(double x, double y, double r, double x0, double x1, double y0,
                                   double y1, Visit visit) const {
  for_each_layer(x, y, r,
                 [&](const LatticeLayer& l) { l.for_each_point(x, y, r, x0, x1, y0, y1, visit); });
}

template <typename Visit>
void GroundLattice::for_each_bin_in_disc(double x, double y, double r, Visit visit) const {
  for_each_layer(x, y, r, [&](const LatticeLayer& l) { l.for_each_bin_in_disc(x, y, r, visit); });
}

}  // namespace nadir
