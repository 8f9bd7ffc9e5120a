// Fitting a cable's straight vertical projection and parabolic height to its
// own points, and sampling it across the ground.
#include "engine/analysis/cable_line.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace nadir {
namespace {

constexpr double kMinTrimM = 0.02;         // stereo's own scatter on a cable ~1 cm
constexpr double kMinParabolaSpanM = 0.6;  // shorter: the curvature is noise
constexpr int kMinParabolaPoints = 30;
constexpr double kMinSlopeSpanM = 0.2;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Residuals beyond 3 robust sigmas (1.4826 MAD), or floor_m, are outliers.
double trim_limit(const std::vector<double>& residuals, double floor_m) {
  std::vector<double> a(residuals.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::abs(residuals[i]);
  return std::max(floor_m, 3 * 1.4826 * median_of(std::move(a)));
}

struct Axis {
  double mx = 0, my = 0, dx = 1, dy = 0;
};

// The principal axis of the points where keep is set.
Axis principal_axis(const std::vector<CablePoint>& p, const std::vector<char>& keep) {
  Axis ax;
  double n = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (keep[i]) ax.mx += p[i].x_m, ax.my += p[i].y_m, ++n;
  ax.mx /= n, ax.my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!keep[i]) continue;
    const double x = p[i].x_m - ax.mx, y = p[i].y_m - ax.my;
    sxx += x * x, sxy += x * y, syy += y * y;
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  ax.dx = std::cos(angle), ax.dy = std::sin(angle);
  return ax;
}

// Least squares h = a s^2 + b s + c (degree 2, 1 or 0) over the kept points.
std::array<double, 3> fit_height(const std::vector<double>& s, const std::vector<double>& h,
                                 const std::vector<char>& keep, int degree) {
  // Normal equations in (s^2, s, 1), solved by Gaussian elimination.
  double m[3][4] = {};
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!keep[i]) continue;
    const double basis[3] = {s[i] * s[i], s[i], 1};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += basis[r] * basis[c];
      m[r][3] += basis[r] * h[i];
    }
  }
  const int first = 2 - degree;  // unknowns first..2 of (a, b, c)
  std::array<double, 3> x{0, 0, 0};
  for (int col = first; col < 3; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::abs(m[r][col]) > std::abs(m[pivot][col])) pivot = r;
    for (int c = 0; c < 4; ++c) std::swap(m[col][c], m[pivot][c]);
    if (std::abs(m[col][col]) < 1e-12) return fit_height(s, h, keep, degree - 1);
    for (int r = col + 1; r < 3; ++r) {
      const double f = m[r][col] / m[col][col];
      for (int c = col; c < 4; ++c) m[r][c] -= f * m[col][c];
    }
  }
  for (int r = 2; r >= first; --r) {
    double v = m[r][3];
    for (int c = r + 1; c < 3; ++c) v -= m[r][c] * x[std::size_t(c)];
    x[std::size_t(r)] = v / m[r][r];
  }
  return x;
}

void fit_line(const std::vector<CablePoint>& p, std::vector<char>& keep, CableLine& line) {
  std::vector<double> d(p.size());
  Axis ax;
  for (int round = 0; round < 3; ++round) {
    ax = principal_axis(p, keep);
    std::vector<double> kept;
    for (std::size_t i = 0; i < p.size(); ++i) {
      d[i] = -(p[i].x_m - ax.mx) * ax.dy + (p[i].y_m - ax.my) * ax.dx;
      if (keep[i]) kept.push_back(d[i]);
    }
    const double limit = trim_limit(kept, kMinTrimM);
    for (std::size_t i = 0; i < p.size(); ++i) keep[i] = std::abs(d[i]) <= limit;
  }
  ax = principal_axis(p, keep);
  double s_min = 1e30, s_max = -1e30, sum2 = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!keep[i]) continue;
    const double s = (p[i].x_m - ax.mx) * ax.dx + (p[i].y_m - ax.my) * ax.dy;
    const double r = -(p[i].x_m - ax.mx) * ax.dy + (p[i].y_m - ax.my) * ax.dx;
    s_min = std::min(s_min, s), s_max = std::max(s_max, s), sum2 += r * r, ++line.points;
  }
  const double mid = 0.5 * (s_min + s_max);
  line.x0_m = ax.mx + mid * ax.dx, line.y0_m = ax.my + mid * ax.dy;
  line.dir_x = ax.dx, line.dir_y = ax.dy;
  line.s_min_m = s_min - mid, line.s_max_m = s_max - mid;
  line.rms_m = std::sqrt(sum2 / line.points);
}

void fit_heights(const std::vector<CablePoint>& p, std::vector<char> keep, CableLine& line) {
  std::vector<double> s(p.size()), h(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    s[i] = (p[i].x_m - line.x0_m) * line.dir_x + (p[i].y_m - line.y0_m) * line.dir_y;
    h[i] = p[i].height_m;
  }
  const int degree = line.length_m() >= kMinParabolaSpanM && line.points >= kMinParabolaPoints ? 2
                     : line.length_m() >= kMinSlopeSpanM                                       ? 1
                                                                                               : 0;
  std::array<double, 3> k = fit_height(s, h, keep, degree);
  std::vector<double> r;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (keep[i]) r.push_back(h[i] - (k[0] * s[i] * s[i] + k[1] * s[i] + k[2]));
  const double limit = trim_limit(r, kMinTrimM);
  for (std::size_t i = 0; i < p.size(); ++i)
    keep[i] = keep[i] && std::abs(h[i] - (k[0] * s[i] * s[i] + k[1] * s[i] + k[2])) <= limit;
  k = fit_height(s, h, keep, degree);
  line.a = k[0], line.b = k[1], line.c = k[2];
  const double half = 0.5 * line.length_m();
  line.sag_m = line.a * half * half;
}

}  // namespace

double CableLine::height_at_m(double s_m) const {
  const double s = std::clamp(s_m, s_min_m, s_max_m);
  return std::max(0.0, a * s * s + b * s + c);
}

double CableLine::min_height_m() const {
  double h = std::min(height_at_m(s_min_m), height_at_m(s_max_m));
  if (a > 0) h = std::min(h, height_at_m(-b / (2 * a)));  // the vertex, when inside the span
  return h;
}

CableLine fit_cable_line(const std::vector<CablePoint>& points, int min_points) {
  CableLine line;
  if (int(points.size()) < std::max(2, min_points)) return line;
  std::vector<char> keep(points.size(), 1);
  fit_line(points, keep, line);
  if (line.points < std::max(2, min_points)) return CableLine{};
  fit_heights(points, keep, line);
  line.fitted = true;
  return line;
}

bool same_cable(const CableLine& p, const CableLine& q, double max_angle_deg, double max_offset_m,
                double max_height_m) {
  if (!p.fitted || !q.fitted) return false;
  const double cos_angle = std::abs(p.dir_x * q.dir_x + p.dir_y * q.dir_y);
  const auto offset = [](const CableLine& l, double x, double y) {
    return std::abs(-(x - l.x0_m) * l.dir_y + (y - l.y0_m) * l.dir_x);
  };
  return cos_angle >= std::cos(max_angle_deg * M_PI / 180) &&
         offset(p, q.x0_m, q.y0_m) <= max_offset_m && offset(q, p.x0_m, p.y0_m) <= max_offset_m &&
         std::abs(p.height_at_m(0) - q.height_at_m(0)) <= max_height_m;
}

CableLine transformed(const CableLine& line, const LevelTransform& t) {
  CableLine out = line;
  const std::array<double, 3> p = t.apply(line.x0_m, line.y0_m, 0);
  const std::array<double, 2> d = t.rotate(line.dir_x, line.dir_y);
  const double norm = std::hypot(d[0], d[1]);
  out.x0_m = p[0], out.y0_m = p[1];
  if (norm > 0) out.dir_x = d[0] / norm, out.dir_y = d[1] / norm;
  return out;
}

std::vector<GroundPoint> sample_cable_line(const CableLine& line, const GroundBox& box,
                                           double spacing_m) {
  std::vector<GroundPoint> out;
  if (!line.fitted || !(spacing_m > 0) || !(box.x_min_m <= box.x_max_m) ||
      !(box.y_min_m <= box.y_max_m))
    return out;
  // Liang-Barsky: the stretch of the infinite line inside the box.
  double t0 = -1e30, t1 = 1e30;
  const double origin[2] = {line.x0_m, line.y0_m}, dir[2] = {line.dir_x, line.dir_y};
  const double lo[2] = {box.x_min_m, box.y_min_m}, hi[2] = {box.x_max_m, box.y_max_m};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(dir[k]) < 1e-12) {
      if (origin[k] < lo[k] || origin[k] > hi[k]) return out;
      continue;
    }
    double a = (lo[k] - origin[k]) / dir[k], b = (hi[k] - origin[k]) / dir[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  if (t0 > t1) return out;
  const int n = int(std::floor((t1 - t0) / spacing_m)) + 1;
  out.reserve(std::size_t(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(t1, t0 + i * spacing_m);
    out.push_back({line.x0_m + s * line.dir_x, line.y0_m + s * line.dir_y, line.height_at_m(s)});
    if (s >= t1) break;
  }
  return out;
}

}  // namespace nadir
