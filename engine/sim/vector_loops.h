// Vectorised normalisation of arrays of 3-vectors held as structure of
// arrays, and reciprocals, for the renderer's per-pixel loops (rays, terrain
// normals, slab tests). Same
// values as the plain scalar loops: IEEE square roots and divisions, no FMA.
#pragma once

namespace nadir::sim {

// o[c] = w / |w| with w = a * xs[c] + b, for c in [0, n): one row of unit rays.
void unit_rays(const double* xs, int n, const double a[3], const double b[3], double* ox,
               double* oy, double* oz);

// The unit normal (-gx, -gy, 1) / |(-gx, -gy, 1)| of height gradients, in
// place: nx, ny hold gx, gy on entry; nz is written.
void unit_normals_from_gradients(double* nx, double* ny, double* nz, int n);

// inv[k] = 1 / d[k], or 0 where |d[k]| < 1e-15 (an axis the ray does not
// move along): the reciprocal directions of slab tests.
void safe_reciprocals(const double* d, int n, double* inv);

// Per ray (unit direction z component dz) from height oz: the part inside
// the height range [min_h, max_h] within t_max, as Terrain::intersect
// computes it; t_hi < t_lo when there is none.
void height_range_intervals(const double* dz, int n, double oz, double min_h, double max_h,
                            double t_max, double* t_lo, double* t_hi);

}  // namespace nadir::sim
