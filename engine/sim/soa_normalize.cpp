// Vectorised normalisation (see soa_normalize.h). This file is built without
// errno (engine/CMakeLists.txt): the square roots' arguments are sums of
// squares, never negative, and only then does GCC vectorise sqrt.
#include "engine/sim/soa_normalize.h"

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

}  // namespace nadir::sim
