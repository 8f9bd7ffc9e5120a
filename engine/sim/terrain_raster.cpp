// Projected-cell terrain visibility (see terrain_raster.h). Per band: the
// cells the band's rays can reach (the band's slice of the view frustum
// through the terrain's height range, narrowed once by the heights found
// there), their corners projected row by row, and per pixel in each cell's
// box the exact ray / patch root of Terrain::intersect_tile.
#include "engine/sim/terrain_raster.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/sim/patch_root.h"
#include "engine/sim/vector_loops.h"

namespace nadir::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMarginPx = 1e-3;  // projected boxes grow by this (rounding)

using Span = TerrainRasterScratch::Span;
// The cells a band's rays can hit between heights z_lo and z_hi: per cell
// row, the columns that the band's footprint reaches. The footprint is the
// convex hull of the 8 points where the band's corner rays (columns
// -1..cols, rows row_lo..row_hi) cross the two heights; every such hit lies
// in it. False when a corner ray does not go down to the heights.
using Footprint = TerrainRasterScratch::Footprint;

// Convex hull of a few points (monotone chain), counter-clockwise.
std::vector<Eigen::Vector2d> hull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k > 1 ? k - 1 : k);
  return h;
}

bool footprint(const Terrain::Grid& g, const Pinhole& cam, const CameraPose& pose, double row_lo,
               double row_hi, double z_lo, double z_hi, Footprint* f) {
  const Eigen::Vector3d& o = pose.position_m;
  if (!(o.z() > z_hi)) return false;
  std::vector<Eigen::Vector2d> pts;
  for (const double col : {-1.0, double(cam.width_px)}) {
    for (const double row : {row_lo, row_hi}) {
      const Eigen::Vector3d d = pose.world_from_camera * cam.ray(col, row);
      if (!(d.z() < -1e-9 * d.norm())) return false;
      for (const double z : {z_lo, z_hi}) {
        const double t = (z - o.z()) / d.z();
        pts.emplace_back(o.x() + t * d.x(), o.y() + t * d.y());
      }
    }
  }
  const std::vector<Eigen::Vector2d> h = hull(pts);
  double y_lo = kInf, y_hi = -kInf;
  for (const Eigen::Vector2d& q : h) {
    y_lo = std::min(y_lo, q.y());
    y_hi = std::max(y_hi, q.y());
  }
  // One cell of slack on each side covers rounding at cell borders.
  auto index = [](double v, double v0, double cell, int n_cells) {
    return int(std::clamp(std::floor((v - v0) / cell), -2.0, double(n_cells + 1)));
  };
  f->i0 = std::max(0, index(y_lo, g.y0_m, g.cell_m, g.ny - 1) - 1);
  const int i1 = std::min(g.ny - 2, index(y_hi, g.y0_m, g.cell_m, g.ny - 1) + 1);
  f->rows.assign(size_t(std::max(0, i1 - f->i0 + 1)), Span{});
  for (int i = f->i0; i <= i1; ++i) {
    // The hull's x extent over the cell row's y range.
    const double ya = g.y0_m + i * g.cell_m, yb = ya + g.cell_m;
    double x_lo = kInf, x_hi = -kInf;
    for (size_t k = 0; k < h.size(); ++k) {
      const Eigen::Vector2d &a = h[k], &b = h[(k + 1) % h.size()];
      const double lo = std::max(ya, std::min(a.y(), b.y())),
                   hi = std::min(yb, std::max(a.y(), b.y()));
      if (lo > hi) continue;
      for (const double y : {lo, hi}) {
        const double x =
            a.y() == b.y() ? a.x() : a.x() + (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y());
        x_lo = std::min({x_lo, x, a.y() == b.y() ? b.x() : x});
        x_hi = std::max({x_hi, x, a.y() == b.y() ? b.x() : x});
      }
    }
    if (x_lo > x_hi) continue;
    Span& sp = f->rows[size_t(i - f->i0)];
    sp.j0 = std::max(0, index(x_lo, g.x0_m, g.cell_m, g.nx - 1) - 1);
    sp.j1 = std::min(g.nx - 2, index(x_hi, g.x0_m, g.cell_m, g.nx - 1) + 1);
  }
  return true;
}

// Height bounds of the surface over a footprint's cells, from the mip tiles.
void height_bounds(const Terrain::Grid& g, const Footprint& f, double* z_lo, double* z_hi) {
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  const int n = int(f.rows.size());
  for (int r = 0; r < n;) {
    // The cell rows of one tile row, their spans merged.
    const int ti = (f.i0 + r) / g.tile_cells;
    int j0 = g.nx, j1 = -1;
    for (; r < n && (f.i0 + r) / g.tile_cells == ti; ++r)
      if (!f.rows[size_t(r)].empty()) {
        j0 = std::min(j0, f.rows[size_t(r)].j0);
        j1 = std::max(j1, f.rows[size_t(r)].j1);
      }
    for (int tj = j1 < j0 ? 1 : j0 / g.tile_cells; tj <= j1 / g.tile_cells && j1 >= j0; ++tj) {
      lo = std::min(lo, g.tile_min[size_t(ti) * g.tiles_x + tj]);
      hi = std::max(hi, g.tile_max[size_t(ti) * g.tiles_x + tj]);
    }
  }
  *z_lo = lo;
  *z_hi = hi;
}

// Both footprints hold every hit: keep what both allow.
void intersect_footprints(Footprint* a, const Footprint& b) {
  for (size_t r = 0; r < a->rows.size(); ++r) {
    const int i = a->i0 + int(r), rb = i - b.i0;
    Span& s = a->rows[r];
    if (rb < 0 || rb >= int(b.rows.size())) {
      s = Span{};
      continue;
    }
    s.j0 = std::max(s.j0, b.rows[size_t(rb)].j0);
    s.j1 = std::min(s.j1, b.rows[size_t(rb)].j1);
  }
}

// Projects the samples of grid row i, columns j0..j0 + n - 1; false if one
// is not in front of the camera.
bool project_row(const Terrain::Grid& g, const Pinhole& cam, const Eigen::Matrix3d& cam_from_world,
                 const Eigen::Vector3d& o, int i, int j0, int n, double* u, double* v) {
  const double y = g.y0_m + i * g.cell_m - o.y();
  const float* h = g.h + size_t(i) * g.nx + j0;
  const Eigen::Matrix3d& m = cam_from_world;
  for (int k = 0; k < n; ++k) {
    const double x = g.x0_m + (j0 + k) * g.cell_m - o.x(), z = double(h[k]) - o.z();
    const double pz = m(2, 0) * x + m(2, 1) * y + m(2, 2) * z;
    if (!(pz > 1e-6)) return false;
    const double inv = cam.f_px / pz;
    u[k] = cam.cx_px + (m(0, 0) * x + m(0, 1) * y + m(0, 2) * z) * inv;
    v[k] = cam.cy_px + (m(1, 0) * x + m(1, 1) * y + m(1, 2) * z) * inv;
  }
  return true;
}

// The ray's first contact with a cell's patch, if before t[p]: the algebra
// of Terrain::intersect_tile with the cell's interval [ta, tb] from a slab
// test instead of the grid walk. The band's arrays are held as restrict
// pointers so they stay in registers across the stores to t.
struct CellTest {
  double ox, oy, oz, cell_m, inv_cell;
  const double* __restrict dx, * __restrict dy, * __restrict dz;
  const double* __restrict t_lo, * __restrict t_hi, * __restrict inv_dx, * __restrict inv_dy;

  CellTest(const RayBand& rays, const TerrainRasterScratch& s, double cell)
      : ox(rays.origin.x()),
        oy(rays.origin.y()),
        oz(rays.origin.z()),
        cell_m(cell),
        inv_cell(1.0 / cell),
        dx(rays.dx.data()),
        dy(rays.dy.data()),
        dz(rays.dz.data()),
        t_lo(s.t_lo.data()),
        t_hi(s.t_hi.data()),
        inv_dx(s.inv_dx.data()),
        inv_dy(s.inv_dy.data()) {}

  [[gnu::always_inline]] inline void operator()(const Patch& c, int p, double* t) const {
    double ta = t_lo[p], tb = std::min(t_hi[p], t[p]);
    if (const double ix = inv_dx[p]; ix != 0) {
      double t0 = (c.xa - ox) * ix, t1 = (c.xa + cell_m - ox) * ix;
      if (t0 > t1) std::swap(t0, t1);
      ta = std::max(ta, t0);
      tb = std::min(tb, t1);
    } else if (ox < c.xa || ox > c.xa + cell_m) {
      return;
    }
    if (const double iy = inv_dy[p]; iy != 0) {
      double t0 = (c.ya - oy) * iy, t1 = (c.ya + cell_m - oy) * iy;
      if (t0 > t1) std::swap(t0, t1);
      ta = std::max(ta, t0);
      tb = std::min(tb, t1);
    } else if (oy < c.ya || oy > c.ya + cell_m) {
      return;
    }
    if (!(tb > ta)) return;
    const double o[3] = {ox, oy, oz}, d[3] = {dx[p], dy[p], dz[p]};
    double hit;
    if (patch_hit(c, inv_cell, o, d, ta, tb, &hit)) t[p] = std::min(t[p], hit);
  }
};

// floor / ceil of a value clamped to a few pixels around the image (no libm
// call: without SSE4.1 std::floor is a function call per cell).
int floor_px(double x, double lo, double hi) {
  x = std::clamp(x, lo, hi);
  const int f = int(x);
  return f > x ? f - 1 : f;
}
int ceil_px(double x, double lo, double hi) {
  x = std::clamp(x, lo, hi);
  const int c = int(x);
  return c < x ? c + 1 : c;
}

// The pixels of the band inside a cell's projected corners: their convex
// hull (grown by the margin) row by row when the four make a convex quad,
// else the box around them.
void test_cell(const CellTest& test, const RayBand& rays, const Terrain::Grid& g, int j, int i,
               const double* u, const double* v, double* t) {
  const double u_lo = std::min({u[0], u[1], u[2], u[3]}), u_hi = std::max({u[0], u[1], u[2], u[3]});
  const double v_lo = std::min({v[0], v[1], v[2], v[3]}), v_hi = std::max({v[0], v[1], v[2], v[3]});
  const int last_row = rays.row0 + rays.rows - 1;
  if (v_hi + kMarginPx < rays.row0 || v_lo - kMarginPx > last_row) return;
  if (u_hi + kMarginPx < 0 || u_lo - kMarginPx > rays.cols - 1) return;
  const int c0 = ceil_px(u_lo - kMarginPx, 0, rays.cols - 1);
  const int c1 = floor_px(u_hi + kMarginPx, 0, rays.cols - 1);
  const int q0 = ceil_px(v_lo - kMarginPx, rays.row0, last_row);
  const int q1 = floor_px(v_hi + kMarginPx, rays.row0, last_row);
  if (c0 > c1 || q0 > q1) return;
  const float* r0 = g.h + size_t(i) * g.nx + j;
  const Patch cell(r0, r0 + g.nx, g.x0_m + j * g.cell_m, g.y0_m + i * g.cell_m);
  // Around the quad: corners (j, i), (j + 1, i), (j + 1, i + 1), (j, i + 1).
  const double px[4] = {u[0], u[1], u[3], u[2]}, py[4] = {v[0], v[1], v[3], v[2]};
  double ex[4], ey[4];
  for (int k = 0; k < 4; ++k) {
    ex[k] = px[(k + 1) & 3] - px[k];
    ey[k] = py[(k + 1) & 3] - py[k];
  }
  int turns = 0;
  for (int k = 0; k < 4; ++k) {
    const double c = ex[k] * ey[(k + 1) & 3] - ey[k] * ex[(k + 1) & 3];
    turns += c > 0 ? 1 : c < 0 ? -1 : 0;
  }
  if (turns != 4 && turns != -4) {  // not a strictly convex quad: the box
    for (int row = q0; row <= q1; ++row) {
      const int base = (row - rays.row0) * rays.cols;
      for (int col = c0; col <= c1; ++col) test(cell, base + col, t);
    }
    return;
  }
  // Inside edge k: a_k x + b_k(y) >= -margin |e_k| (a positive cross
  // product with the edge for a counter-clockwise quad).
  const double sign = turns > 0 ? 1.0 : -1.0;
  double a[4], inv_a[4], m[4];
  for (int k = 0; k < 4; ++k) {
    a[k] = -sign * ey[k];
    inv_a[k] = a[k] != 0 ? 1.0 / a[k] : 0.0;
    m[k] = kMarginPx * (std::abs(ex[k]) + std::abs(ey[k]));  // >= margin |e_k|
  }
  for (int row = q0; row <= q1; ++row) {
    double x_lo = c0, x_hi = c1;
    for (int k = 0; k < 4; ++k) {
      // a x + b >= -m with b = sign (ex (y - py) + ey px).
      const double b = sign * (ex[k] * (row - py[k]) + ey[k] * px[k]);
      if (a[k] > 0) {
        x_lo = std::max(x_lo, (-m[k] - b) * inv_a[k] - kMarginPx);
      } else if (a[k] < 0) {
        x_hi = std::min(x_hi, (-m[k] - b) * inv_a[k] + kMarginPx);
      } else if (b < -m[k]) {
        x_hi = -1;
      }
    }
    if (x_lo > x_hi) continue;
    const int base = (row - rays.row0) * rays.cols;
    const int lo = ceil_px(x_lo, c0, c1), hi = floor_px(x_hi, c0, c1);
    for (int col = lo; col <= hi; ++col) test(cell, base + col, t);
  }
}

// Fills t from the projected cells; false when the band cannot be done this
// way (the caller then marches the rays).
bool raster_grid(const Terrain& terrain, const Pinhole& cam, const CameraPose& pose,
                 const RayBand& rays, TerrainRasterScratch& s, double* t) {
  const Terrain::Grid g = terrain.grid();
  const double row_lo = rays.row0 - 1.0, row_hi = rays.row0 + rays.rows;
  Footprint& f = s.footprint;
  double z_lo = terrain.min_height_m(), z_hi = terrain.max_height_m();
  if (!footprint(g, cam, pose, row_lo, row_hi, z_lo, z_hi, &f)) return false;
  if (f.rows.empty()) return true;
  height_bounds(g, f, &z_lo, &z_hi);
  if (z_lo > z_hi) return true;  // the footprint has no cells
  Footprint& narrow = s.narrow;
  if (!footprint(g, cam, pose, row_lo, row_hi, z_lo, z_hi, &narrow)) return false;
  intersect_footprints(&f, narrow);

  const Eigen::Matrix3d cam_from_world = pose.world_from_camera.transpose();
  const Eigen::Vector3d& o = pose.position_m;
  const CellTest test(rays, s, g.cell_m);
  // Sample row r is projected over the columns both cell rows r - 1 and r
  // use (u/v_prev: row i, u/v_cur: row i + 1, from column base_prev/cur).
  auto samples = [&](int r) {
    Span v;
    v.j0 = g.nx;
    for (const int i : {r - 1, r}) {
      const int k = i - f.i0;
      if (k < 0 || k >= int(f.rows.size()) || f.rows[size_t(k)].empty()) continue;
      v.j0 = std::min(v.j0, f.rows[size_t(k)].j0);
      v.j1 = std::max(v.j1, f.rows[size_t(k)].j1 + 1);
    }
    return v;
  };
  auto project = [&](int r, Span v, std::vector<double>& u, std::vector<double>& vv) {
    if (v.empty()) return true;
    u.resize(size_t(v.j1 - v.j0 + 1));
    vv.resize(u.size());
    return project_row(g, cam, cam_from_world, o, r, v.j0, int(u.size()), u.data(), vv.data());
  };
  Span prev = samples(f.i0);
  if (!project(f.i0, prev, s.u_prev, s.v_prev)) return false;
  for (size_t k = 0; k < f.rows.size(); ++k) {
    const int i = f.i0 + int(k);
    const Span cur = samples(i + 1);
    if (!project(i + 1, cur, s.u_cur, s.v_cur)) return false;
    const Span& cells = f.rows[k];
    for (int j = cells.j0; j <= cells.j1; ++j) {
      const size_t a = size_t(j - prev.j0), b = size_t(j - cur.j0);
      const double u[4] = {s.u_prev[a], s.u_prev[a + 1], s.u_cur[b], s.u_cur[b + 1]};
      const double v[4] = {s.v_prev[a], s.v_prev[a + 1], s.v_cur[b], s.v_cur[b + 1]};
      test_cell(test, rays, g, j, i, u, v, t);
    }
    std::swap(s.u_prev, s.u_cur);
    std::swap(s.v_prev, s.v_cur);
    prev = cur;
  }
  return true;
}

}  // namespace

void RayBand::fill(const Pinhole& cam, const CameraPose& pose, int first_row, int row_count) {
  row0 = first_row;
  rows = row_count;
  cols = cam.width_px;
  origin = pose.position_m;
  for (auto* v : {&dx, &dy, &dz}) v->resize(size_t(size()));
  // Pinhole::ray's column term once per column; the rest as one plain loop
  // the compiler vectorises (the reference's rays to rounding).
  col_x.resize(size_t(cols));
  for (int c = 0; c < cols; ++c) col_x[size_t(c)] = (c - cam.cx_px) / cam.f_px;
  const Eigen::Matrix3d& m = pose.world_from_camera;
  for (int r = 0; r < rows; ++r) {
    const double y = (row0 + r - cam.cy_px) / cam.f_px;
    const double bx = m(0, 1) * y + m(0, 2), by = m(1, 1) * y + m(1, 2), bz = m(2, 1) * y + m(2, 2);
    const size_t base = size_t(r) * cols;
    const double a[3] = {m(0, 0), m(1, 0), m(2, 0)}, b[3] = {bx, by, bz};
    unit_rays(col_x.data(), cols, a, b, dx.data() + base, dy.data() + base, dz.data() + base);
  }
}

void terrain_hits(const Terrain& terrain, const Pinhole& cam, const CameraPose& pose,
                  const RayBand& rays, double t_max, TerrainRasterScratch& s, double* t) {
  const int n = rays.size();
  const Eigen::Vector3d& o = rays.origin;
  const double min_h = terrain.min_height_m(), max_h = terrain.max_height_m();
  for (auto* v : {&s.t_lo, &s.t_hi, &s.inv_dx, &s.inv_dy}) v->resize(size_t(n));
  height_range_intervals(rays.dz.data(), n, o.z(), min_h, max_h, t_max, s.t_lo.data(),
                         s.t_hi.data());
  safe_reciprocals(rays.dx.data(), n, s.inv_dx.data());
  safe_reciprocals(rays.dy.data(), n, s.inv_dy.data());
  std::fill(t, t + n, kInf);
  const Terrain::Grid g = terrain.grid();
  if (g.h && !raster_grid(terrain, cam, pose, rays, s, t)) {
    for (int p = 0; p < n; ++p) {
      const Eigen::Vector3d d(rays.dx[size_t(p)], rays.dy[size_t(p)], rays.dz[size_t(p)]);
      double th;
      t[p] = terrain.intersect(o, d, t_max, &th) ? th : kInf;
    }
    return;
  }
  // The plane Z = 0 beyond the grid, as Terrain::intersect; not reached when
  // the band's whole footprint on it is inside the grid.
  if (!(o.z() > 0)) return;
  if (g.h) {
    Footprint& on_plane = s.narrow;
    const double row_lo = rays.row0 - 1.0, row_hi = rays.row0 + rays.rows;
    bool inside = footprint(g, cam, pose, row_lo, row_hi, 0, 0, &on_plane) && on_plane.i0 > 0 &&
                  on_plane.i0 + int(on_plane.rows.size()) - 1 < g.ny - 2;
    for (const Span& sp : on_plane.rows)
      inside = inside && (sp.empty() || (sp.j0 > 0 && sp.j1 < g.nx - 2));
    if (inside) return;
  }
  for (int p = 0; p < n; ++p) {
    const double dz = rays.dz[size_t(p)];
    if (!(dz < 0) || s.t_lo[size_t(p)] > s.t_hi[size_t(p)]) continue;
    const double tp = -o.z() / dz;
    const double px = o.x() + tp * rays.dx[size_t(p)], py = o.y() + tp * rays.dy[size_t(p)];
    const bool outside = !g.h || px < g.x0_m || py < g.y0_m ||
                         px > g.x0_m + (g.nx - 1) * g.cell_m || py > g.y0_m + (g.ny - 1) * g.cell_m;
    if (outside && tp > 0 && tp <= t_max) t[p] = std::min(t[p], tp);
  }
}

}  // namespace nadir::sim
