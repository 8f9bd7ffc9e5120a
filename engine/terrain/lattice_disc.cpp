// The disc's plane from the lattice's moment sums; its step bins measured as
// fit_ground_disc measures them (the same bins, residuals and medians).
#include "engine/terrain/lattice_disc.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace nadir {

LatticeDiscPlane fit_disc_plane(const GroundLattice& lattice, double x, double y, double r) {
  LatticeDiscPlane plane;
  const DiscMoments m = lattice.moments(x, y, r);
  plane.fit.points = m.n;
  if (m.n < 3) return plane;
  Eigen::Matrix3d ata;
  ata << m.sxx, m.sxy, m.sx, m.sxy, m.syy, m.sy, m.sx, m.sy, double(m.n);
  const Eigen::Vector3d atz(m.sxz, m.syz, m.sz);
  // The same tests as fit_ground_disc's, on the same matrix (to the last bits).
  const Eigen::LDLT<Eigen::Matrix3d> solve(ata);
  if (solve.info() != Eigen::Success || std::abs(ata.determinant()) < 1e-18) return plane;
  const Eigen::Vector3d abc = solve.solve(atz);
  if (!abc.allFinite()) return plane;
  plane.fit.fitted = true;
  plane.fit.tilt_deg = std::atan(std::hypot(abc[0], abc[1])) * 180 / M_PI;
  plane.a = abc[0], plane.b = abc[1], plane.c = abc[2];
  return plane;
}

namespace {

// fit_ground_disc's square bins of the disc's bounding square.
struct StepBins {
  double x, y, r, bin;
  int side;
  StepBins(double x_m, double y_m, double r_m, double step_bin_m)
      : x(x_m), y(y_m), r(r_m), bin(std::max(step_bin_m, 1e-3)) {
    side = std::max(1, int(std::ceil(2 * r / bin)));
  }
  int col(double px) const { return std::clamp(int((px - x + r) / bin), 0, side - 1); }
  int row(double py) const { return std::clamp(int((py - y + r) / bin), 0, side - 1); }
};

float residual_m(const LatticeDiscPlane& plane, double z_ref, const StepBins& s,
                 const LatticePoint& p) {
  return float(p.z_m - z_ref - (plane.a * (p.x_m - s.x) + plane.b * (p.y_m - s.y) + plane.c));
}

// |median| of a bin's residuals; -1 below kMinBinPoints.
double bin_step_m(float* first, float* last) {
  if (last - first < kMinBinPoints) return -1;
  float* mid = first + (last - first) / 2;
  std::nth_element(first, mid, last);
  return std::abs(double(*mid));
}

}  // namespace

double disc_step_m(const GroundLattice& lattice, const LatticeDiscPlane& plane, double x, double y,
                   double r, double step_bin_m, DiscStepScratch& s) {
  const StepBins bins(x, y, r, step_bin_m);
  const std::size_t nb = std::size_t(bins.side) * std::size_t(bins.side);
  s.bin.clear();
  s.residual_m.clear();
  s.start.assign(nb + 1, 0);
  lattice.for_each_point(x, y, r, x - r, x + r, y - r, y + r, [&](const LatticePoint& p) {
    const int b = bins.row(p.y_m) * bins.side + bins.col(p.x_m);
    s.bin.push_back(b);
    s.residual_m.push_back(residual_m(plane, lattice.z_ref_m(), bins, p));
    ++s.start[std::size_t(b) + 1];
  });
  for (std::size_t b = 1; b <= nb; ++b) s.start[b] += s.start[b - 1];
  s.next.assign(s.start.begin(), s.start.end() - 1);
  // Residuals grouped by bin, in a second buffer after the first.
  const std::size_t n = s.residual_m.size();
  s.residual_m.resize(2 * n);
  for (std::size_t k = 0; k < n; ++k)
    s.residual_m[n + std::size_t(s.next[std::size_t(s.bin[k])]++)] = s.residual_m[k];
  double step = 0;
  float* grouped = s.residual_m.data() + n;
  for (std::size_t b = 0; b < nb; ++b)
    step = std::max(step, bin_step_m(grouped + s.start[b], grouped + s.start[b + 1]));
  return step;
}

bool disc_step_exceeds(const GroundLattice& lattice, const LatticeDiscPlane& plane, double x,
                       double y, double r, double step_bin_m, double limit_m, DiscStepScratch& s,
                       double* step_m) {
  const StepBins bins(x, y, r, step_bin_m);
  const std::size_t nb = std::size_t(bins.side) * std::size_t(bins.side);
  // Each step bin's mean residual, estimated from the lattice bins whose
  // points' mean falls in it.
  s.estimate_m.assign(nb, 0.0);
  s.estimate_n.assign(nb, 0);
  const double xr = lattice.x_ref_m(), yr = lattice.y_ref_m();
  const double X = x - xr, Y = y - yr;
  lattice.for_each_bin_in_disc(x, y, r, [&](int n, double su, double sv, double sw) {
    const double mx = xr + su / n, my = yr + sv / n;
    const int b = bins.row(my) * bins.side + bins.col(mx);
    s.estimate_m[std::size_t(b)] +=
        sw - plane.a * (su - n * X) - plane.b * (sv - n * Y) - plane.c * n;
    s.estimate_n[std::size_t(b)] += n;
  });
  s.order.resize(nb);
  std::iota(s.order.begin(), s.order.end(), 0);
  const auto estimate = [&](int b) {
    const int n = s.estimate_n[std::size_t(b)];
    return n > 0 ? std::abs(s.estimate_m[std::size_t(b)]) / n : -1.0;
  };
  std::sort(s.order.begin(), s.order.end(), [&](int p, int q) {
    return estimate(p) > estimate(q) || (estimate(p) == estimate(q) && p < q);
  });
  double step = 0;
  for (const int b : s.order) {
    const int bx = b % bins.side, by = b / bins.side;
    const double x0 = x - r + bx * bins.bin, y0 = y - r + by * bins.bin;
    s.residual_m.clear();
    // The clamped edge bins reach to the disc's edge.
    const double x1 = bx == bins.side - 1 ? x + r : x0 + bins.bin;
    const double y1 = by == bins.side - 1 ? y + r : y0 + bins.bin;
    lattice.for_each_point(
        x, y, r, bx == 0 ? x - r : x0, x1, by == 0 ? y - r : y0, y1, [&](const LatticePoint& p) {
          if (bins.col(p.x_m) == bx && bins.row(p.y_m) == by)
            s.residual_m.push_back(residual_m(plane, lattice.z_ref_m(), bins, p));
        });
    const double bin_step =
        bin_step_m(s.residual_m.data(), s.residual_m.data() + s.residual_m.size());
    if (bin_step > limit_m) {
      if (step_m) *step_m = bin_step;
      return true;
    }
    step = std::max(step, bin_step);
  }
  if (step_m) *step_m = step;
  return false;
}

}  // namespace nadir
