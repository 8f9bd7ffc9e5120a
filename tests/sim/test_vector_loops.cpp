// The renderer's vectorised per-pixel loops (engine/sim/vector_loops.h)
// against the plain scalar formulas they replace: equal to the bit, edge
// cases included (rays along an axis, level rays, a camera inside or above
// the height range), over more values than one vector step.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/sim/vector_loops.h"

namespace nadir::sim {
namespace {

// Directions with the special values first, then random unit vectors.
std::vector<double> components(int n, std::uint32_t seed) {
  std::vector<double> v = {0.0, -0.0, 1e-16, -1e-16, 1e-15, -1e-15, 1.0, -1.0, 0.5, -0.5, 1e-300};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  while (int(v.size()) < n) v.push_back(u(rng));
  return v;
}

TEST(VectorLoops, UnitRaysMatchScalarFormula) {
  const int n = 1283;  // not a multiple of the vector width
  std::vector<double> xs(n);
  for (int c = 0; c < n; ++c) xs[size_t(c)] = (c - 640.3) / 1108.7;
  const double a[3] = {0.7071, -0.7071, 0.01}, b[3] = {0.2, 0.3, -0.93};
  std::vector<double> ox(n), oy(n), oz(n);
  unit_rays(xs.data(), n, a, b, ox.data(), oy.data(), oz.data());
  for (int c = 0; c < n; ++c) {
    const double wx = a[0] * xs[size_t(c)] + b[0], wy = a[1] * xs[size_t(c)] + b[1],
                 wz = a[2] * xs[size_t(c)] + b[2];
    const double inv = 1.0 / std::sqrt(wx * wx + wy * wy + wz * wz);
    ASSERT_EQ(ox[size_t(c)], wx * inv) << c;
    ASSERT_EQ(oy[size_t(c)], wy * inv) << c;
    ASSERT_EQ(oz[size_t(c)], wz * inv) << c;
  }
}

TEST(VectorLoops, UnitNormalsMatchScalarFormula) {
  const int n = 1001;
  std::vector<double> gx = components(n, 1), gy = components(n, 2), nz(n);
  std::vector<double> nx = gx, ny = gy;
  unit_normals_from_gradients(nx.data(), ny.data(), nz.data(), n);
  for (int k = 0; k < n; ++k) {
    const double inv =
        1.0 / std::sqrt(gx[size_t(k)] * gx[size_t(k)] + gy[size_t(k)] * gy[size_t(k)] + 1);
    ASSERT_EQ(nx[size_t(k)], -gx[size_t(k)] * inv) << k;
    ASSERT_EQ(ny[size_t(k)], -gy[size_t(k)] * inv) << k;
    ASSERT_EQ(nz[size_t(k)], inv) << k;
  }
}

TEST(VectorLoops, SafeReciprocalsMatchScalarFormula) {
  const int n = 517;
  const std::vector<double> d = components(n, 3);
  std::vector<double> inv(n);
  safe_reciprocals(d.data(), n, inv.data());
  for (int k = 0; k < n; ++k) {
    const double expect = std::abs(d[size_t(k)]) < 1e-15 ? 0.0 : 1.0 / d[size_t(k)];
    ASSERT_EQ(inv[size_t(k)], expect) << d[size_t(k)];
  }
}

// Terrain::intersect's clipping of a ray to the height range, as it was
// written per pixel.
void scalar_interval(double dz, double oz, double min_h, double max_h, double t_max, double* lo,
                     double* hi) {
  double ta = 0, tb = t_max;
  if (dz < 0) {
    if (oz > max_h) ta = (max_h - oz) / dz;
    tb = std::min(tb, (min_h - oz) / dz);
  } else if (oz > max_h) {
    tb = -1;
  } else if (dz > 0) {
    tb = std::min(tb, (max_h - oz) / dz);
  }
  *lo = ta;
  *hi = tb;
}

TEST(VectorLoops, HeightRangeIntervalsMatchScalarFormula) {
  const int n = 771;
  const std::vector<double> dz = components(n, 4);
  std::vector<double> lo(n), hi(n);
  for (const double oz : {2.5, 0.3, 0.05, -0.2, 1e-3}) {  // above, inside and below [-0.1, 0.2]
    height_range_intervals(dz.data(), n, oz, -0.1, 0.2, 1e4, lo.data(), hi.data());
    for (int k = 0; k < n; ++k) {
      double el, eh;
      scalar_interval(dz[size_t(k)], oz, -0.1, 0.2, 1e4, &el, &eh);
      ASSERT_EQ(lo[size_t(k)], el) << oz << " " << dz[size_t(k)];
      ASSERT_EQ(hi[size_t(k)], eh) << oz << " " << dz[size_t(k)];
    }
  }
}

}  // namespace
}  // namespace nadir::sim
