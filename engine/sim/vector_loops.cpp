// Vectorised per-pixel loops (see vector_loops.h). This file is built without
// errno and FP traps (engine/CMakeLists.txt): the square roots' arguments
// are sums of squares, never negative, and divisions under a condition may
// then be computed for every lane; only so does GCC vectorise them. Neither
// flag changes a value.
#include "engine/sim/vector_loops.h"

#include <algorithm>
#include <cmath>

#include "engine/common/vector_clones.h"

namespace nadir::sim {

NADIR_VECTOR_CLONES
void unit_rays(const double* __restrict xs, int n, const double a[3], const double b[3],
               double* __restrict ox, double* __restrict oy, double* __restrict oz) {
  const double ax = a[0], ay = a[1], az = a[2], bx = b[0], by = b[1], bz = b[2];
  for (int c = 0; c < n; ++c) {
    const double wx = ax * xs[c] + bx, wy = ay * xs[c] + by, wz = az * xs[c] + bz;
    const double inv = 1.0 / std::sqrt(wx * wx + wy * wy + wz * wz);
    ox[c] = wx * inv;
    oy[c] = wy * inv;
    oz[c] = wz * inv;
  }
}

NADIR_VECTOR_CLONES
void unit_normals_from_gradients(double* __restrict nx, double* __restrict ny,
                                 double* __restrict nz, int n) {
  for (int k = 0; k < n; ++k) {
    const double inv_norm = 1.0 / std::sqrt(nx[k] * nx[k] + ny[k] * ny[k] + 1);
    nx[k] = -nx[k] * inv_norm;
    ny[k] = -ny[k] * inv_norm;
    nz[k] = inv_norm;
  }
}

NADIR_VECTOR_CLONES
void safe_reciprocals(const double* __restrict d, int n, double* __restrict inv) {
  for (int k = 0; k < n; ++k) {
    const double r = 1.0 / d[k];
    inv[k] = std::abs(d[k]) < 1e-15 ? 0.0 : r;
  }
}

NADIR_VECTOR_CLONES
void height_range_intervals(const double* __restrict dz, int n, double oz, double min_h,
                            double max_h, double t_max, double* __restrict t_lo,
                            double* __restrict t_hi) {
  for (int p = 0; p < n; ++p) {
    const double d = dz[p];
    double ta = 0, tb = t_max;
    if (d < 0) {
      if (oz > max_h) ta = (max_h - oz) / d;
      tb = std::min(tb, (min_h - oz) / d);
    } else if (oz > max_h) {
      tb = -1;
    } else if (d > 0) {
      tb = std::min(tb, (max_h - oz) / d);
    }
    t_lo[p] = ta;
    t_hi[p] = tb;
  }
}

}  // namespace nadir::sim
