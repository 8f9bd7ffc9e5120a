// The ground under a footprint judged on a GroundLattice: the points and
// plane of fit_ground_disc from moment sums, and its step test, either whole
// or stopping at the first bin over a limit (the bins likeliest first).
#pragma once

#include <vector>

#include "engine/terrain/ground_disc.h"
#include "engine/terrain/ground_lattice.h"

namespace nadir {

// fit_ground_disc's result without its step (step_m 0), and the plane:
// z - GroundLattice::z_ref_m = a (x - x_m) + b (y - y_m) + c.
struct LatticeDiscPlane {
  GroundDiscFit fit;
  double a = 0, b = 0, c = 0;
};

// Buffers of the step test, kept between discs.
struct DiscStepScratch {
  std::vector<float> residual_m;
  std::vector<int> bin, start, next;
  std::vector<double> estimate_m;
  std::vector<int> estimate_n, order;
};

// The points fit_ground_disc(x_m, y_m, radius_m) fits (the lattice must be
// exact()) and its plane, to the last bits (the sums are added in another
// order).
LatticeDiscPlane fit_disc_plane(const GroundLattice& lattice, double x_m, double y_m,
                                double radius_m);

// GroundDiscFit::step_m of that plane, every bin.
double disc_step_m(const GroundLattice& lattice, const LatticeDiscPlane& plane, double x_m,
                   double y_m, double radius_m, double step_bin_m, DiscStepScratch& scratch);

// Whether disc_step_m(...) > limit_m. Bins are tried in the order of an
// estimate of their median (their points' mean residual, from the lattice
// bins' sums), so a stepped disc is usually told by its first bin. When no
// bin exceeds, every bin was measured and *step_m is disc_step_m's value;
// otherwise it is the first bin's over the limit.
bool disc_step_exceeds(const GroundLattice& lattice, const LatticeDiscPlane& plane, double x_m,
                       double y_m, double radius_m, double step_bin_m, double limit_m,
                       DiscStepScratch& scratch, double* step_m);

}  // namespace nadir
