// Ray / height-field cell: along a ray crossing one bilinear cell, (surface
// height - ray height) is a quadratic in the distance s from where the ray
// enters the cell; its first root is the hit.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace nadir::sim {

// Smallest root of c2 s^2 + c1 s + c0 in [0, s_max]; s = 0 when c0 >= 0
// (the ray enters the cell at or below the surface).
inline bool first_root(double c2, double c1, double c0, double s_max, double* s) {
  if (c0 >= 0) {
    *s = 0;
    return true;
  }
  double r[2];
  int n = 0;
  if (std::abs(c2) < 1e-12) {
    if (std::abs(c1) < 1e-15) return false;
    r[n++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4 * c2 * c0;
    if (disc < 0) return false;
    const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
    r[n++] = q / c2;
    if (q != 0) r[n++] = c0 / q;
  }
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double best = kInf;
  for (int k = 0; k < n; ++k)
    if (r[k] >= 0 && r[k] <= s_max) best = std::min(best, r[k]);
  if (best == kInf) return false;
  *s = best;
  return true;
}

// One cell's bilinear patch: h(u, v) = A + B u + C v + D u v over the unit
// square from the corner (xa, ya), and its highest corner.
struct Patch {
  double xa, ya, A, B, C, D, z_max;
  // Corner heights r0[0], r0[1] (row at ya) and r1[0], r1[1] (row at ya + cell).
  Patch(const float* r0, const float* r1, double xa_m, double ya_m)
      : xa(xa_m),
        ya(ya_m),
        A(r0[0]),
        B(r0[1] - r0[0]),  // in float, as the reference
        C(r1[0] - r0[0]),
        D(r0[0] - r0[1] - r1[0] + r1[1]),
        z_max(std::max({r0[0], r0[1], r1[0], r1[1]})) {}
};

// First t in [ta, tb] (tb > ta, the ray inside the cell's square) where the
// ray o + t d meets the patch. The algebra of Terrain::intersect_tile.
inline bool patch_hit(const Patch& c, double inv_cell, const double o[3], const double d[3],
                      double ta, double tb, double* t) {
  const double za = o[2] + d[2] * ta, zb = o[2] + d[2] * tb;
  if (std::min(za, zb) > c.z_max) return false;
  const double u0 = (o[0] + d[0] * ta - c.xa) * inv_cell, v0 = (o[1] + d[1] * ta - c.ya) * inv_cell;
  const double du = d[0] * inv_cell, dv = d[1] * inv_cell;
  const double c2 = c.D * du * dv;
  const double c1 = c.B * du + c.C * dv + c.D * (u0 * dv + v0 * du) - d[2];
  const double c0 = c.A + c.B * u0 + c.C * v0 + c.D * u0 * v0 - za;
  double s;
  if (!first_root(c2, c1, c0, tb - ta, &s)) return false;
  *t = ta + s;
  return true;
}

inline bool patch_hit(const float* r0, const float* r1, double xa, double ya, double inv_cell,
                      const double o[3], const double d[3], double ta, double tb, double* t) {
  return patch_hit(Patch(r0, r1, xa, ya), inv_cell, o, d, ta, tb, t);
}

}  // namespace nadir::sim
