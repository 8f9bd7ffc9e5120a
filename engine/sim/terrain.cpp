// Terrain queries (height, normal and albedo are inline in the header) and
// exact ray intersection with the bilinear height field, using the coarse
// min/max mip to skip empty space. Generation is in terrain_generate.cpp.
#include "engine/sim/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/sim/frames.h"
#include "engine/sim/noise.h"
#include "engine/sim/patch_root.h"
#include "engine/sim/vector_loops.h"

namespace nadir::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Visits the cells of a uniform grid crossed by the 2-D projection of a ray,
// in order, over t in [t0, t1]. visit(j, i, ta, tb) returns true to stop.
template <typename Visit>
bool walk_grid(double ox, double oy, double dx, double dy, double t0, double t1, double gx0,
               double gy0, double size, int ncols, int nrows, Visit&& visit) {
  if (t1 <= t0 || ncols <= 0 || nrows <= 0) return false;
  const double tm = t0 + 1e-9 * std::max(1.0, t1 - t0);
  int j = std::clamp(int(std::floor((ox + dx * tm - gx0) / size)), 0, ncols - 1);
  int i = std::clamp(int(std::floor((oy + dy * tm - gy0) / size)), 0, nrows - 1);
  const int sj = dx > 0 ? 1 : -1, si = dy > 0 ? 1 : -1;
  double tx = std::abs(dx) > 1e-15 ? (gx0 + (j + (dx > 0)) * size - ox) / dx : kInf;
  double ty = std::abs(dy) > 1e-15 ? (gy0 + (i + (dy > 0)) * size - oy) / dy : kInf;
  const double dtx = std::abs(dx) > 1e-15 ? size / std::abs(dx) : kInf;
  const double dty = std::abs(dy) > 1e-15 ? size / std::abs(dy) : kInf;
  double t = t0;
  while (true) {
    const double te = std::min({tx, ty, t1});
    if (te > t && visit(j, i, t, te)) return true;
    if (te >= t1) return false;
    t = te;
    if (tx < ty) {
      j += sj;
      tx += dtx;
    } else {
      i += si;
      ty += dty;
    }
    if (j < 0 || j >= ncols || i < 0 || i >= nrows) return false;
  }
}

}  // namespace

Terrain::Grid Terrain::grid() const {
  Grid g;
  if (h_.empty()) return g;
  g.nx = nx_;
  g.ny = ny_;
  g.x0_m = x0_;
  g.y0_m = y0_;
  g.cell_m = spec_.cell_m;
  g.h = h_.data();
  g.tile_cells = kTile;
  g.tiles_x = tiles_x_;
  g.tiles_y = tiles_y_;
  g.tile_max = tile_max_.data();
  g.tile_min = tile_min_.data();
  return g;
}

void Terrain::SurfaceBatch::resize(size_t n) {
  for (auto* v : {&x_m, &y_m, &nx, &ny, &nz}) v->resize(n);
  albedo.resize(n);
  border.resize(n);
}

void Terrain::surfaces(SurfaceBatch& b) const {
  const size_t n = b.x_m.size();
  // Pass 1: the height gradient where the normal's four samples are inside
  // (normal()'s value from the precomputed differences), and the albedo.
  for (size_t k = 0; k < n; ++k) {
    const double x_m = b.x_m[k], y_m = b.y_m[k];
    const double fx = (x_m - x0_) * inv_cell_, fy = (y_m - y0_) * inv_cell_;
    b.border[k] = h_.empty() || !(fx >= 1 && fy >= 1 && fx < nx_ - 2 && fy < ny_ - 2);
    double gx = 0, gy = 0;
    if (!b.border[k]) {
      // normal()'s differences of bilinear heights, as the bilinear blend
      // of the samples' differences (equal but for rounding).
      const int j = int(fx), i = int(fy);
      const double u = fx - j, v = fy - i;
      const double* d0 = &diff_m_[2 * (size_t(i) * nx_ + j)];
      const double* d1 = d0 + 2 * size_t(nx_);
      const double half_inv = 0.5 * inv_cell_;
      gx = ((1 - v) * ((1 - u) * d0[0] + u * d0[2]) + v * ((1 - u) * d1[0] + u * d1[2])) * half_inv;
      gy = ((1 - v) * ((1 - u) * d0[1] + u * d0[3]) + v * ((1 - u) * d1[1] + u * d1[3])) * half_inv;
    }
    b.nx[k] = gx;
    b.ny[k] = gy;
    b.albedo[k] = surface_albedo(x_m, y_m);
  }
  // Pass 2: normalise (vectorised).
  double *nx = b.nx.data(), *ny = b.ny.data(), *nz = b.nz.data();
  unit_normals_from_gradients(nx, ny, nz, int(n));
  // Pass 3: the few points near the grid's border, by normal()'s rules.
  for (size_t k = 0; k < n; ++k)
    if (b.border[k]) {
      const Eigen::Vector3d nk = normal(b.x_m[k], b.y_m[k]);
      nx[k] = nk.x();
      ny[k] = nk.y();
      nz[k] = nk.z();
    }
}

Eigen::Vector3f Terrain::albedo_beyond(double x_m, double y_m) const {
  // Plain soil from hashed noise at a few scales.
  const float n = 0.5f * value_noise(x_m / 0.15, y_m / 0.15, seed_) +
                  0.3f * value_noise(x_m / 0.03, y_m / 0.03, seed_ + 1) +
                  0.3f * value_noise(x_m / 0.008, y_m / 0.008, seed_ + 2);
  return Eigen::Vector3f(0.46f, 0.36f, 0.26f) * (1.0f + 0.45f * n);
}

bool Terrain::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                        double* t_hit) const {
  // The part of the ray inside the height range [min_h, max_h].
  double ta = 0, tb = t_max;
  if (d.z() < 0) {
    if (o.z() > max_h_) ta = (max_h_ - o.z()) / d.z();
    tb = std::min(tb, (min_h_ - o.z()) / d.z());
  } else if (o.z() > max_h_) {
    return false;
  } else if (d.z() > 0) {
    tb = std::min(tb, (max_h_ - o.z()) / d.z());
  }
  if (ta > tb) return false;
  double best = kInf;
  // The plane Z = 0 beyond the grid.
  if (d.z() < 0 && o.z() > 0) {
    const double tp = -o.z() / d.z();
    const double px = o.x() + tp * d.x(), py = o.y() + tp * d.y();
    const bool outside = h_.empty() || px < x0_ || py < y0_ ||
                         px > x0_ + (nx_ - 1) * spec_.cell_m || py > y0_ + (ny_ - 1) * spec_.cell_m;
    if (outside && tp > 0 && tp <= t_max) best = tp;
  }
  if (!h_.empty()) {
    // Clip to the grid's XY box.
    double g0 = ta, g1 = tb;
    const double lo[2] = {x0_, y0_};
    const double hi[2] = {x0_ + (nx_ - 1) * spec_.cell_m, y0_ + (ny_ - 1) * spec_.cell_m};
    for (int k = 0; k < 2 && g0 <= g1; ++k) {
      if (std::abs(d[k]) < 1e-15) {
        if (o[k] < lo[k] || o[k] > hi[k]) g1 = -1;
      } else {
        double t0 = (lo[k] - o[k]) / d[k], t1 = (hi[k] - o[k]) / d[k];
        if (t0 > t1) std::swap(t0, t1);
        g0 = std::max(g0, t0);
        g1 = std::min(g1, t1);
      }
    }
    double tg;
    if (g0 <= g1 && g0 < best && intersect_grid(o, d, g0, std::min(g1, best), &tg))
      best = std::min(best, tg);
  }
  if (best == kInf) return false;
  *t_hit = best;
  return true;
}

bool Terrain::intersect_grid(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0,
                             double t1, double* t_hit) const {
  const double tile_m = kTile * spec_.cell_m;
  return walk_grid(o.x(), o.y(), d.x(), d.y(), t0, t1, x0_, y0_, tile_m, tiles_x_, tiles_y_,
                   [&](int tj, int ti, double ta, double tb) {
                     const double zmin = std::min(o.z() + d.z() * ta, o.z() + d.z() * tb);
                     if (zmin > tile_max_[size_t(ti) * tiles_x_ + tj]) return false;
                     return intersect_tile(tj, ti, o, d, ta, tb, t_hit);
                   });
}

bool Terrain::intersect_tile(int tj, int ti, const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                             double t0, double t1, double* t_hit) const {
  const double cell = spec_.cell_m;
  const int j0 = tj * kTile, i0 = ti * kTile;
  const int ncols = std::min(kTile, nx_ - 1 - j0), nrows = std::min(kTile, ny_ - 1 - i0);
  return walk_grid(o.x(), o.y(), d.x(), d.y(), t0, t1, x0_ + j0 * cell, y0_ + i0 * cell, cell,
                   ncols, nrows, [&](int lj, int li, double ta, double tb) {
                     const int j = j0 + lj, i = i0 + li;
                     const float* r0 = &h_[size_t(i) * nx_ + j];
                     const float* r1 = r0 + nx_;
                     const double za = o.z() + d.z() * ta, zb = o.z() + d.z() * tb;
                     if (std::min(za, zb) > std::max({r0[0], r0[1], r1[0], r1[1]})) return false;
                     const double A = r0[0], B = r0[1] - r0[0], C = r1[0] - r0[0],
                                  D = r0[0] - r0[1] - r1[0] + r1[1];
                     const double u0 = (o.x() + d.x() * ta - (x0_ + j * cell)) / cell;
                     const double v0 = (o.y() + d.y() * ta - (y0_ + i * cell)) / cell;
                     const double du = d.x() / cell, dv = d.y() / cell;
                     const double c2 = D * du * dv;
                     const double c1 = B * du + C * dv + D * (u0 * dv + v0 * du) - d.z();
                     const double c0 = A + B * u0 + C * v0 + D * u0 * v0 - za;
                     double s;
                     if (!first_root(c2, c1, c0, tb - ta, &s)) return false;
                     *t_hit = ta + s;
                     return true;
                   });
}

}  // namespace nadir::sim
