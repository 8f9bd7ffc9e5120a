// Plane grid fitting: one accumulation pass over the points, a centred 3x3
// least-squares solve per cell, neighbour angles, areas and the camera model.
#include "engine/terrain/plane_grid.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>

#include "engine/common/vector_clones.h"
#include "engine/terrain/cell_geometry.h"

namespace nadir {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;

// Four doubles in one AVX register, two SSE registers on the base
// instruction set (GCC/Clang vector extension): each lane rounds exactly as
// the scalar operation would, so the sums stay the same bits as a scalar loop
// while taking a fraction of the instructions.
typedef double Double4 __attribute__((vector_size(32), aligned(32)));
typedef float Float4 __attribute__((vector_size(16)));
typedef long long Int4 __attribute__((vector_size(32), aligned(32)));

// Sums of one cell's points, shifted by the cell's first point so the moments
// stay well-conditioned however far the cloud is from the camera origin.
// Lanes are x, y, z and one unused. Aligned for AVX whatever the
// instruction set this file is compiled for (the AVX2 clone assumes it).
struct alignas(32) CellSums {
  std::int64_t n = 0;
  Double4 ref{0, 0, 0, 0};                 // the shift x0, y0, z0
  Double4 s_lin{0, 0, 0, 0};               // sx, sy, sz
  Double4 s_sq{0, 0, 0, 0};                // sxx, syy, szz
  Double4 s_cross{0, 0, 0, 0};             // sxy, sxz, syz
  Double4 lo{0, 0, 0, 0}, hi{0, 0, 0, 0};  // bounding box: x_min, y_min; x_max, y_max
};

// Least-squares line u = k * (t - t_ref) + m over (t, u) pairs, for the
// pinhole fit; t is shifted by t_ref (the image centre) before summing.
struct LineSums {
  double n = 0, st = 0, su = 0, stt = 0, stu = 0, suu = 0;
  void add(double t, double u) {
    n += 1;
    st += t;
    su += u;
    stt += t * t;
    stu += t * u;
    suu += u * u;
  }
  // Fits the line; returns false when t does not vary. Residual RMS in `rms`.
  bool fit(double& k, double& m, double& rms) const {
    if (n < 2) return false;
    const double mt = st / n, mu = su / n;
    const double ctt = stt - n * mt * mt, ctu = stu - n * mt * mu, cuu = suu - n * mu * mu;
    if (!(ctt > 0)) return false;
    k = ctu / ctt;
    m = mu - k * mt;
    rms = std::sqrt(std::max(0.0, cuu - k * ctu) / n);
    return std::isfinite(k) && std::isfinite(m);
  }
};

// Pixel index -> grid index, for half-open ranges start(k) = k * size / parts.
void bin_lookup(int size, int parts, std::vector<int>& bin) {
  bin.assign(std::size_t(std::max(size, 0)), 0);
  for (int k = 0; k < parts; ++k) {
    const int begin = int(std::int64_t(k) * size / parts);
    const int end = int(std::int64_t(k + 1) * size / parts);
    for (int i = begin; i < end; ++i) bin[std::size_t(i)] = k;
  }
}

// Angle between two unit vectors; atan2 keeps small angles accurate.
double angle_between_deg(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  const double cx = p[1] * q[2] - p[2] * q[1];
  const double cy = p[2] * q[0] - p[0] * q[2];
  const double cz = p[0] * q[1] - p[1] * q[0];
  const double dot = p[0] * q[0] + p[1] * q[1] + p[2] * q[2];
  return std::atan2(std::sqrt(cx * cx + cy * cy + cz * cz), dot) * kRadToDeg;
}

// Tilt sigma (degrees, per axis) of a least-squares plane over the cell's
// points when each depth has independent noise sigma_z: the covariance of
// (a, b) is sigma_z^2 * S^-1, S the centred x/y scatter (cxx, cxy, cyy).
double slope_sigma_deg(const PlaneGrid& grid, const TerrainParams& params, double depth_m,
                       double cxx, double cxy, double cyy) {
  if (!grid.has_camera || !(params.stereo_baseline_m > 0)) return 0;
  const double sigma_z_m =
      depth_m * depth_m * params.disparity_sigma_px / (grid.fx_px * params.stereo_baseline_m);
  const double det = cxx * cyy - cxy * cxy;
  if (!(det > 0)) return 0;
  const double trace_inverse = (cxx + cyy) / det;
  const double sigma_rad = sigma_z_m * std::sqrt(0.5 * trace_inverse);
  return std::isfinite(sigma_rad) ? std::atan(sigma_rad) * kRadToDeg : 0;
}

// Solves the cell's plane from its sums; leaves it invalid when degenerate.
void solve_cell(const CellSums& s, const PlaneGrid& grid, const TerrainParams& params,
                CellPlane& cell) {
  const int min_points = params.min_points_per_cell;
  cell.points = int(s.n);
  if (s.n < std::max(min_points, 3)) return;
  const double n = double(s.n);
  const double sx = s.s_lin[0], sy = s.s_lin[1], sz = s.s_lin[2];
  const double sxx = s.s_sq[0], syy = s.s_sq[1], szz = s.s_sq[2];
  const double sxy = s.s_cross[0], sxz = s.s_cross[1], syz = s.s_cross[2];
  const double mx = sx / n, my = sy / n, mz = sz / n;
  // Centred second moments.
  const double cxx = sxx - n * mx * mx, cxy = sxy - n * mx * my, cyy = syy - n * my * my;
  const double cxz = sxz - n * mx * mz, cyz = syz - n * my * mz, czz = szz - n * mz * mz;

  // Points on a line (or one spot) do not define a plane: the x/y scatter
  // must have two clearly non-zero principal axes.
  Eigen::Matrix2d cov;
  cov << cxx, cxy, cxy, cyy;
  const Eigen::Vector2d eig =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(cov, Eigen::EigenvaluesOnly).eigenvalues();
  if (!(eig[1] > 0) || !(eig[0] > 1e-8 * eig[1])) return;

  // Normal equations in centred coordinates (x - mean_x, y - mean_y, 1): the
  // constant column decouples, so the intercept is the mean height.
  Eigen::Matrix3d m;
  m << cxx, cxy, 0, cxy, cyy, 0, 0, 0, n;
  const Eigen::Vector3d rhs(cxz, cyz, 0);
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(m);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return;
  const Eigen::Vector3d sol = ldlt.solve(rhs);
  const double a = sol[0], b = sol[1];
  if (!std::isfinite(a) || !std::isfinite(b)) return;

  cell.centroid_x_m = s.ref[0] + mx;
  cell.centroid_y_m = s.ref[1] + my;
  cell.centroid_z_m = s.ref[2] + mz;
  cell.a = a;
  cell.b = b;
  cell.c = cell.centroid_z_m - a * cell.centroid_x_m - b * cell.centroid_y_m;
  const double len = std::sqrt(a * a + b * b + 1.0);
  cell.normal = {-a / len, -b / len, 1.0 / len};
  cell.slope_deg = std::atan(std::hypot(a, b)) * kRadToDeg;
  cell.rms_residual_m = std::sqrt(std::max(0.0, czz - a * cxz - b * cyz) / n);
  cell.slope_sigma_deg = slope_sigma_deg(grid, params, cell.centroid_z_m, cxx, cxy, cyy);
  cell.x_min_m = s.lo[0];
  cell.x_max_m = s.hi[0];
  cell.y_min_m = s.lo[1];
  cell.y_max_m = s.hi[1];
  cell.points_bbox_area_m2 = (cell.x_max_m - cell.x_min_m) * (cell.y_max_m - cell.y_min_m);
  cell.valid = true;
}

// Recovers u = x/z = (col - cx)/fx and v = y/z = (row - cy)/fy from the
// points; accepted when the residual is below a quarter of a pixel.
void fit_camera(const LineSums& cols, const LineSums& rows, double col_ref, double row_ref,
                PlaneGrid& grid) {
  double ku = 0, mu = 0, ru = 0, kv = 0, mv = 0, rv = 0;
  if (!cols.fit(ku, mu, ru) || !rows.fit(kv, mv, rv)) return;
  if (!(ku > 0) || !(kv > 0)) return;
  if (ru > 0.25 * ku || rv > 0.25 * kv) return;  // residual in pixels > 0.25
  grid.fx_px = 1.0 / ku;
  grid.fy_px = 1.0 / kv;
  grid.cx_px = col_ref - mu / ku;
  grid.cy_px = row_ref - mv / kv;
  grid.has_camera = true;
}

// Ground area of a valid cell: its pixel-corner rays on its plane (shoelace).
double cell_area_m2(const PlaneGrid& grid, const CellPlane& cell) {
  if (!grid.has_camera) return cell.points_bbox_area_m2;
  const double r0 = cell.row0 - 0.5, r1 = cell.row1 - 0.5;
  const double c0 = cell.col0 - 0.5, c1 = cell.col1 - 0.5;
  const std::array<std::array<double, 2>, 4> px{{{r0, c0}, {r0, c1}, {r1, c1}, {r1, c0}}};
  std::array<std::array<double, 3>, 4> g;
  for (int k = 0; k < 4; ++k)
    g[std::size_t(k)] =
        terrain_detail::pixel_on_plane(grid, cell, px[std::size_t(k)][0], px[std::size_t(k)][1]);
  double twice = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& p = g[k];
    const auto& q = g[(k + 1) % 4];
    twice += p[0] * q[1] - q[0] * p[1];
  }
  const double area = 0.5 * std::abs(twice);
  return std::isfinite(area) ? area : cell.points_bbox_area_m2;
}

// Nearest valid cell to grid position (r, c) in cell units; -1 when none.
int nearest_valid_cell(const PlaneGrid& grid, int r, int c) {
  const int idx = r * grid.cols + c;
  if (grid.cells[std::size_t(idx)].valid) return idx;
  int best = -1;
  long best_d2 = std::numeric_limits<long>::max();
  for (const CellPlane& cell : grid.cells) {
    if (!cell.valid) continue;
    const long dr = cell.row - r, dc = cell.col - c;
    const long d2 = dr * dr + dc * dc;
    if (d2 < best_d2) {
      best_d2 = d2;
      best = cell.row * grid.cols + cell.col;
    }
  }
  return best;
}

}  // namespace

namespace terrain_detail {

std::array<double, 3> pixel_on_plane(const PlaneGrid& grid, const CellPlane& cell, double row_px,
                                     double col_px) {
  if (!grid.has_camera) return {cell.centroid_x_m, cell.centroid_y_m, cell.centroid_z_m};
  const double u = (col_px - grid.cx_px) / grid.fx_px;
  const double v = (row_px - grid.cy_px) / grid.fy_px;
  // (z u, z v, z) on z = a x + b y + c  =>  z = c / (1 - a u - b v).
  const double denom = 1.0 - cell.a * u - cell.b * v;
  double z = denom > 1e-9 ? cell.c / denom : -1.0;
  // A ray that misses the plane or meets it far beyond the cell's own depth
  // range (plane almost parallel to the ray) falls back to the mean depth.
  if (!(z > 0) || !std::isfinite(z) || z > 10.0 * cell.centroid_z_m) z = cell.centroid_z_m;
  return {z * u, z * v, z};
}

}  // namespace terrain_detail

const CellPlane& PlaneGrid::at(int r, int c) const {
  static const CellPlane kOutside{};
  if (r < 0 || c < 0 || r >= rows || c >= cols) return kOutside;
  const std::size_t idx = std::size_t(r) * std::size_t(cols) + std::size_t(c);
  return idx < cells.size() ? cells[idx] : kOutside;
}

int PlaneGrid::cell_index_of_pixel(double row_px, double col_px) const {
  if (rows <= 0 || cols <= 0 || cells.size() != std::size_t(rows) * std::size_t(cols)) return -1;
  if (!std::isfinite(row_px) || !std::isfinite(col_px)) return -1;
  // Walk from the proportional guess to the cell whose half-open pixel range
  // holds the (rounded, clamped) pixel.
  const auto locate = [](double px, int size, int parts) {
    if (size <= 0) return 0;
    const double clamped = std::clamp(std::floor(px + 0.5), 0.0, double(size - 1));
    const std::int64_t i = std::int64_t(clamped);
    int k = int(std::clamp<std::int64_t>(i * parts / size, 0, parts - 1));
    while (k > 0 && std::int64_t(k) * size / parts > i) --k;
    while (k + 1 < parts && std::int64_t(k + 1) * size / parts <= i) ++k;
    return k;
  };
  return locate(row_px, height_px, rows) * cols + locate(col_px, width_px, cols);
}

// A cell's points as centred moments (means and centred second moments), so
// the moments of several cells combine exactly (parallel axis theorem).
struct Moments {
  double n = 0, mx = 0, my = 0, mz = 0;
  double cxx = 0, cxy = 0, cyy = 0, cxz = 0, cyz = 0;
};

struct PlaneGridScratch::Buffers {
  std::vector<int> row_bin, col_bin;  // pixel row/column -> grid row/column
  std::vector<CellSums> sums;
  std::vector<Moments> moments;
  std::vector<double> m2, m4;  // kurtosis moments
};

PlaneGridScratch::PlaneGridScratch() : buffers_(std::make_unique<Buffers>()) {}
PlaneGridScratch::PlaneGridScratch(PlaneGridScratch&&) noexcept = default;
PlaneGridScratch& PlaneGridScratch::operator=(PlaneGridScratch&&) noexcept = default;
PlaneGridScratch::~PlaneGridScratch() = default;

namespace {

// The grid's shape and each cell's pixel bounds; every cell invalid.
void init_cells(const PointCloud& cloud, const TerrainParams& params, PlaneGrid& grid) {
  // At most 4096 cells a side (one a pixel for any camera we use), so a wild
  // parameter cannot ask for an impossible allocation.
  grid.rows = std::clamp(params.grid_rows, 1, 4096);
  grid.cols = std::clamp(params.grid_cols, 1, 4096);
  grid.width_px = std::max(0, cloud.width);
  grid.height_px = std::max(0, cloud.height);
  grid.cells.resize(std::size_t(grid.rows) * std::size_t(grid.cols));
  for (int r = 0; r < grid.rows; ++r)
    for (int c = 0; c < grid.cols; ++c) {
      CellPlane& cell = grid.cells[std::size_t(r) * std::size_t(grid.cols) + std::size_t(c)];
      cell.row = r;
      cell.col = c;
      cell.row0 = int(std::int64_t(r) * grid.height_px / grid.rows);
      cell.row1 = int(std::int64_t(r + 1) * grid.height_px / grid.rows);
      cell.col0 = int(std::int64_t(c) * grid.width_px / grid.cols);
      cell.col1 = int(std::int64_t(c + 1) * grid.width_px / grid.cols);
      cell.kurtosis = std::numeric_limits<double>::quiet_NaN();
    }
}

void add_run(CellSums& s, const CellSums& run) {
  s.n += run.n;
  s.s_lin += run.s_lin;
  s.s_sq += run.s_sq;
  s.s_cross += run.s_cross;
  s.lo = run.lo < s.lo ? run.lo : s.lo;  // std::min(s.lo, run.lo) per lane
  s.hi = s.hi < run.hi ? run.hi : s.hi;  // std::max(s.hi, run.hi) per lane
}

// The point's first 16 bytes are x, y, z and the disparity (read as one).
static_assert(offsetof(CloudPoint, y_m) == 4 && offsetof(CloudPoint, z_m) == 8 &&
              offsetof(CloudPoint, disparity_px) == 12);

// Adds point v (x, y, z, 0) to a run's sums.
#define NADIR_ADD_POINT(run, v)                                                            \
  do {                                                                                     \
    const Double4 d_ = (v) - (run).ref;                                                    \
    ++(run).n;                                                                             \
    (run).s_lin += d_;                                                                     \
    (run).s_sq += d_ * d_;                                                                 \
    (run).s_cross +=                                                                       \
        __builtin_shuffle(d_, Int4{0, 0, 1, 3}) * __builtin_shuffle(d_, Int4{1, 2, 2, 3}); \
    (run).lo = (v) < (run).lo ? (v) : (run).lo;                                            \
    (run).hi = (run).hi < (v) ? (v) : (run).hi;                                            \
  } while (0)

// The single pass. Points of one cell usually come in runs (a cell row of
// pixels), so sums are kept in locals for the current run and added to the
// cell when the run ends: the hot loop then never round-trips memory. A
// point inside the current run's cell is recognised by its pixel bounds,
// without the lookup tables, and added without a finiteness check: a NaN or
// infinity makes the run's sums non-finite (finite floats cannot), and such
// a run is summed again from its first point with the check.
NADIR_VECTOR_CLONES
void accumulate(const PointCloud& cloud, const std::uint8_t* skip, PlaneGrid& grid,
                PlaneGridScratch::Buffers& b) {
  const std::size_t ncells = grid.cells.size();
  bin_lookup(grid.height_px, grid.rows, b.row_bin);
  bin_lookup(grid.width_px, grid.cols, b.col_bin);
  b.sums.assign(ncells, CellSums{});
  const int* row_bin = b.row_bin.data();
  const int* col_bin = b.col_bin.data();
  CellSums* sums = b.sums.data();
  LineSums cam_cols, cam_rows;
  const double col_ref = 0.5 * grid.width_px, row_ref = 0.5 * grid.height_px;
  const std::size_t cols = std::size_t(grid.cols);
  const int width = grid.width_px, height = grid.height_px;
  const CloudPoint* points = cloud.points.data();
  const std::size_t np = cloud.points.size();
  // x, y, z as doubles; lane 3 gets the disparity, never read (its sums are
  // not used, so whatever it holds cannot reach a result).
  const auto load = [&](std::size_t k, Double4& v) {
    Float4 f;
    std::memcpy(&f, &points[k].x_m, sizeof f);
    v = __builtin_convertvector(f, Double4);
  };
  const auto finite = [](const Double4& v) { return std::isfinite(v[0] + v[1] + v[2]); };
  std::size_t cur = ncells;                            // cell of the current run; ncells = none
  std::size_t first = 0;                               // the run's first point
  unsigned row0 = 0, rows = 0, col0 = 0, cols_px = 0;  // its cell's pixel bounds
  const auto inside = [&](const CloudPoint& p) {
    return (int(unsigned(p.row) - row0 < rows) & int(unsigned(p.col) - col0 < cols_px)) != 0;
  };
  CellSums run;                                 // the run's sums, shifted by its cell's reference
  const auto end_run = [&](std::size_t last) {  // points [first, last) were the run
    if (!finite(run.s_lin)) {  // it took a NaN or an infinity: again, with the check
      Double4 v;
      load(first, v);
      const Double4 ref = run.ref;
      run = CellSums{};
      run.ref = ref;
      run.lo = run.hi = v;
      for (std::size_t k = first; k < last; ++k) {
        load(k, v);
        if (inside(points[k]) && finite(v)) NADIR_ADD_POINT(run, v);
      }
    }
    add_run(sums[cur], run);
  };
  for (std::size_t k = 0; k < np; ++k) {
    const CloudPoint& p = points[k];
    if (skip && skip[k]) {  // a skipped point ends the run; the next one starts another
      if (cur != ncells) end_run(k);
      cur = ncells;
      rows = cols_px = 0;
      continue;
    }
    Double4 v;
    load(k, v);
    if (!inside(p)) {
      if (p.row >= height || p.col >= width || !finite(v)) continue;
      if (cur != ncells) end_run(k);
      cur = std::size_t(row_bin[p.row]) * cols + std::size_t(col_bin[p.col]);
      first = k;
      const CellPlane& bounds = grid.cells[cur];
      row0 = unsigned(bounds.row0);
      rows = unsigned(bounds.row1 - bounds.row0);
      col0 = unsigned(bounds.col0);
      cols_px = unsigned(bounds.col1 - bounds.col0);
      CellSums& s = sums[cur];
      if (s.n == 0) s.ref = s.lo = s.hi = v;  // the cell's first point becomes its shift
      run = CellSums{};
      run.ref = s.ref;
      run.lo = run.hi = v;
      // The camera fit needs far fewer samples than there are points: one a
      // run (about 15 000 on a dense cloud) keeps the division out of the loop.
      const double x = v[0], y = v[1], z = v[2];
      if (z > 0) {
        cam_cols.add(p.col - col_ref, x / z);
        cam_rows.add(p.row - row_ref, y / z);
      }
    }
    NADIR_ADD_POINT(run, v);
  }
  if (cur != ncells) end_run(np);
  fit_camera(cam_cols, cam_rows, col_ref, row_ref, grid);
}
#undef NADIR_ADD_POINT

// Angles to the valid 8-neighbours of every valid cell: their mean (the
// thesis' neighbour angle, shown to the operator), and the statistic the
// neighbour test uses: each angle less what the noise of the two planes
// explains, then the median (one odd neighbour cannot move it) or the mean.
void neighbour_angles(PlaneGrid& grid, const TerrainParams& params) {
  const double k = std::max(params.noise_tolerance_sigmas, 0.0);
  const double widening_cap_deg = std::max(params.max_noise_widening_deg, 0.0);
  for (CellPlane& cell : grid.cells) {
    if (!cell.valid) continue;
    double total = 0, excess_total = 0;
    double excess[8];
    int count = 0;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        if (dr == 0 && dc == 0) continue;
        const CellPlane& other = grid.at(cell.row + dr, cell.col + dc);
        if (!other.valid) continue;
        const double angle = angle_between_deg(cell.normal, other.normal);
        const double noise_deg =
            std::min(k * std::hypot(cell.slope_sigma_deg, other.slope_sigma_deg), widening_cap_deg);
        total += angle;
        excess[count] = std::max(angle - noise_deg, 0.0);
        excess_total += excess[count];
        ++count;
      }
    cell.valid_neighbors = count;
    cell.neighbor_angle_deg = count > 0 ? total / count : 0.0;
    if (count == 0) {
      cell.neighbor_test_deg = 0;
    } else if (params.median_neighbor_angle) {
      std::sort(excess, excess + count);
      cell.neighbor_test_deg =
          count % 2 ? excess[count / 2] : 0.5 * (excess[count / 2 - 1] + excess[count / 2]);
    } else {
      cell.neighbor_test_deg = excess_total / count;
    }
  }
}

Moments moments_of(const CellSums& s) {
  Moments m;
  if (s.n <= 0) return m;
  m.n = double(s.n);
  const double mx = s.s_lin[0] / m.n, my = s.s_lin[1] / m.n, mz = s.s_lin[2] / m.n;
  m.cxx = s.s_sq[0] - m.n * mx * mx;
  m.cyy = s.s_sq[1] - m.n * my * my;
  m.cxy = s.s_cross[0] - m.n * mx * my;
  m.cxz = s.s_cross[1] - m.n * mx * mz;
  m.cyz = s.s_cross[2] - m.n * my * mz;
  m.mx = s.ref[0] + mx, m.my = s.ref[1] + my, m.mz = s.ref[2] + mz;
  return m;
}

// The slope test's plane of every valid cell: least squares over its own
// points and those of the valid cells within the support radius, from the
// cells' moments combined about their common centroid.
void support_planes(PlaneGrid& grid, const TerrainParams& params,
                    const std::vector<Moments>& moments) {
  const int radius = std::clamp(params.slope_support_radius_cells, 0, 5);
  for (CellPlane& cell : grid.cells) {
    if (!cell.valid) continue;
    cell.support_slope_deg = cell.slope_deg;
    cell.support_slope_sigma_deg = cell.slope_sigma_deg;
    if (radius == 0) continue;
    // The moments of the valid cells within the radius, twice: for their
    // common mean, then their scatter about it.
    const auto for_each_support = [&](auto visit) {
      for (int dr = -radius; dr <= radius; ++dr)
        for (int dc = -radius; dc <= radius; ++dc) {
          const CellPlane& o = grid.at(cell.row + dr, cell.col + dc);
          if (o.valid)
            visit(moments[std::size_t(o.row) * std::size_t(grid.cols) + std::size_t(o.col)]);
        }
    };
    double n = 0, sx = 0, sy = 0, sz = 0;
    for_each_support(
        [&](const Moments& m) { n += m.n, sx += m.n * m.mx, sy += m.n * m.my, sz += m.n * m.mz; });
    const double mx = sx / n, my = sy / n, mz = sz / n;
    double cxx = 0, cxy = 0, cyy = 0, cxz = 0, cyz = 0;
    for_each_support([&](const Moments& m) {
      const double dx = m.mx - mx, dy = m.my - my, dz = m.mz - mz;
      cxx += m.cxx + m.n * dx * dx, cxy += m.cxy + m.n * dx * dy, cyy += m.cyy + m.n * dy * dy;
      cxz += m.cxz + m.n * dx * dz, cyz += m.cyz + m.n * dy * dz;
    });
    const double det = cxx * cyy - cxy * cxy;
    if (!(det > 0)) continue;
    const double a = (cxz * cyy - cyz * cxy) / det, b = (cyz * cxx - cxz * cxy) / det;
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    cell.support_slope_deg = std::atan(std::hypot(a, b)) * kRadToDeg;
    cell.support_slope_sigma_deg = slope_sigma_deg(grid, params, mz, cxx, cxy, cyy);
  }
}

// Second pass: excess kurtosis of the residuals (their mean is zero for a
// least-squares plane with intercept, so raw moments suffice).
void kurtosis(const PointCloud& cloud, const std::uint8_t* skip, PlaneGrid& grid,
              PlaneGridScratch::Buffers& b) {
  const std::size_t ncells = grid.cells.size();
  b.m2.assign(ncells, 0.0);
  b.m4.assign(ncells, 0.0);
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    const CloudPoint& p = cloud.points[k];
    if ((skip && skip[k]) || p.row >= grid.height_px || p.col >= grid.width_px) continue;
    if (!std::isfinite(p.x_m) || !std::isfinite(p.y_m) || !std::isfinite(p.z_m)) continue;
    const std::size_t i =
        std::size_t(b.row_bin[p.row]) * std::size_t(grid.cols) + std::size_t(b.col_bin[p.col]);
    const CellPlane& cell = grid.cells[i];
    if (!cell.valid) continue;
    const double e = (p.z_m - cell.centroid_z_m) - cell.a * (p.x_m - cell.centroid_x_m) -
                     cell.b * (p.y_m - cell.centroid_y_m);
    const double e2 = e * e;
    b.m2[i] += e2;
    b.m4[i] += e2 * e2;
  }
  for (std::size_t i = 0; i < ncells; ++i) {
    CellPlane& cell = grid.cells[i];
    if (!cell.valid) continue;
    const double n = cell.points;
    const double var = b.m2[i] / n;
    if (var > 0) cell.kurtosis = (b.m4[i] / n) / (var * var) - 3.0;
  }
}

}  // namespace

PlaneGrid fit_plane_grid(const PointCloud& cloud, const TerrainParams& params,
                         PlaneGridScratch& scratch, const std::vector<std::uint8_t>* skip) {
  const std::uint8_t* skipped =
      skip && skip->size() == cloud.points.size() ? skip->data() : nullptr;
  PlaneGridScratch::Buffers& b = *scratch.buffers_;
  PlaneGrid grid;
  init_cells(cloud, params, grid);
  accumulate(cloud, skipped, grid, b);
  int valid = 0;
  double valid_points = 0;
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    solve_cell(b.sums[i], grid, params, grid.cells[i]);
    if (grid.cells[i].valid) {
      ++valid;
      valid_points += grid.cells[i].points;
      grid.cells[i].area_m2 = cell_area_m2(grid, grid.cells[i]);
    }
  }
  grid.mean_points_per_cell = valid > 0 ? valid_points / valid : 0.0;
  neighbour_angles(grid, params);
  b.moments.resize(grid.cells.size());
  for (std::size_t i = 0; i < grid.cells.size(); ++i)
    b.moments[i] = grid.cells[i].valid ? moments_of(b.sums[i]) : Moments{};
  support_planes(grid, params, b.moments);
  if (params.compute_kurtosis) kurtosis(cloud, skipped, grid, b);
  return grid;
}

PlaneGrid fit_plane_grid(const PointCloud& cloud, const TerrainParams& params) {
  PlaneGridScratch scratch;
  return fit_plane_grid(cloud, params, scratch);
}

std::optional<std::array<double, 2>> pixel_to_ground_m(const PlaneGrid& grid, double row_px,
                                                       double col_px) {
  const int idx = grid.cell_index_of_pixel(row_px, col_px);
  if (idx < 0) return std::nullopt;
  const int cell = nearest_valid_cell(grid, idx / grid.cols, idx % grid.cols);
  if (cell < 0) return std::nullopt;
  const auto g =
      terrain_detail::pixel_on_plane(grid, grid.cells[std::size_t(cell)], row_px, col_px);
  return std::array<double, 2>{g[0], g[1]};
}

}  // namespace nadir
