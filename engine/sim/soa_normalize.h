// Vectorised normalisation of arrays of 3-vectors held as structure of
// arrays, for the renderer's per-pixel loops (rays, terrain normals). Same
// values as the plain scalar loops: IEEE square roots and divisions, no FMA.
#pragma once

namespace nadir::sim {

// o[c] = w / |w| with w = a * xs[c] + b, for c in [0, n): one row of unit rays.
void unit_rays(const double* xs, int n, const double a[3], const double b[3], double* ox,
               double* oy, double* oz);

// The unit normal (-gx, -gy, 1) / |(-gx, -gy, 1)| of height gradients, in
// place: nx, ny hold gx, gy on entry; nz is written.
void unit_normals_from_gradients(double* nx, double* ny, double* nz, int n);

}  // namespace nadir::sim
