// The thesis' analysis loops (Appendix A, Cloud.cpp), kept only as a
// benchmark baseline: the same loops, the same float arithmetic, the same
// allocations per call. Its defects (normal (A, B, C), the last row and
// column skipped by RangeCount, 0.07 m) are kept where they shape the loops.
#include "tests/bench/thesis_analysis.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace nadir::bench {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

struct Vec {
  float x = 0, y = 0, z = 0;
};

struct Plane {
  ThesisPoint p1, p2, p3, p4;
  Vec normal;
  float angle_from_z = 0, average_adjacent = 0;
  int subgraph = 0;
  bool r_safe = false, d_safe = false, l_safe = false, u_safe = false, marked = false;
};

float angular_difference(const Vec& u, const Vec& v) {
  return std::acos(u.x * v.x + u.y * v.y + u.z * v.z) * (180.0f / kPi);
}

// MultipleLinearRegression: every point of the cloud is tested against the
// cell's pixel bounds; the normal equations in float, inverted by cofactors.
Plane* fit_cell(const std::vector<ThesisPoint>& points, int lx, int ux, int ly, int uy) {
  float a[3][3] = {}, b[3] = {}, count = 0;
  bool bounds = false;
  float wlx = 0, wly = 0, wux = 0, wuy = 0;
  for (const ThesisPoint& p : points) {
    if (!(p.j >= lx && p.j <= ux && p.i >= ly && p.i <= uy)) continue;
    if (!bounds) {
      wlx = wux = p.x;
      wly = wuy = p.y;
      bounds = true;
    } else {
      if (p.x < wlx) wlx = p.x;
      if (p.x > wux) wux = p.x;
      if (p.y < wly) wly = p.y;
      if (p.y > wuy) wuy = p.y;
    }
    a[0][0] += p.x * p.x;
    a[0][1] += p.x * p.y;
    a[0][2] += p.x;
    a[1][1] += p.y * p.y;
    a[1][2] += p.y;
    b[0] += p.x * p.z;
    b[1] += p.y * p.z;
    b[2] += p.z;
    count += 1.0f;
  }
  if (count < 4) return nullptr;
  a[2][2] = count;
  a[1][0] = a[0][1];
  a[2][0] = a[0][2];
  a[2][1] = a[1][2];
  const float inv = 1.0f / (a[0][0] * (a[2][2] * a[1][1] - a[2][1] * a[1][2]) -
                            a[1][0] * (a[2][2] * a[0][1] - a[2][1] * a[0][2]) +
                            a[2][0] * (a[1][2] * a[0][1] - a[1][1] * a[0][2]));
  float ai[3][3];
  ai[0][0] = (a[1][1] * a[2][2] - a[1][2] * a[2][1]) * inv;
  ai[0][1] = (a[0][2] * a[2][1] - a[0][1] * a[2][2]) * inv;
  ai[0][2] = (a[0][1] * a[1][2] - a[0][2] * a[1][1]) * inv;
  ai[1][0] = (a[1][2] * a[2][0] - a[1][0] * a[2][2]) * inv;
  ai[1][1] = (a[0][0] * a[2][2] - a[0][2] * a[2][0]) * inv;
  ai[1][2] = (a[0][2] * a[1][0] - a[0][0] * a[1][2]) * inv;
  ai[2][0] = (a[1][0] * a[2][1] - a[1][1] * a[2][0]) * inv;
  ai[2][1] = (a[0][1] * a[2][0] - a[0][0] * a[2][1]) * inv;
  ai[2][2] = (a[0][0] * a[1][1] - a[0][1] * a[1][0]) * inv;
  float x[3];
  for (int r = 0; r < 3; ++r) x[r] = ai[r][0] * b[0] + ai[r][1] * b[1] + ai[r][2] * b[2];
  Plane* p = new Plane;
  const float len = std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
  p->normal = {x[0] / len, x[1] / len, x[2] / len};  // the thesis' (A, B, C) normal
  p->angle_from_z = angular_difference(p->normal, {0, 0, 1});
  const auto corner = [&](ThesisPoint& c, float cx, float cy) {
    c.x = cx;
    c.y = cy;
    c.z = x[0] * cx + x[1] * cy + x[2];
  };
  corner(p->p1, wlx, wly);
  corner(p->p2, wux, wly);
  corner(p->p3, wux, wuy);
  corner(p->p4, wlx, wuy);
  return p;
}

struct Grid {
  int rows = 0, cols = 0;
  std::vector<Plane*> planes;
  Plane*& at(int r, int c) { return planes[std::size_t(r * cols + c)]; }
  ~Grid() {
    for (Plane* p : planes) delete p;
  }
};

float compare_normals(Grid& g, int r, int c, int tr, int tc, float& count) {
  if (tr < 0 || tc < 0 || tr >= g.rows || tc >= g.cols) return 0;
  Plane* x = g.at(r, c);
  Plane* y = g.at(tr, tc);
  if (!x || !y) return 0;
  ++count;
  return angular_difference(x->normal, y->normal);
}

void proximity_evaluation(Grid& g) {
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      Plane* p = g.at(r, c);
      if (!p) continue;
      float count = 0, sum = 0;
      for (int dr = -1; dr <= 1; ++dr)
        for (int dc = -1; dc <= 1; ++dc)
          if (dr || dc) sum += compare_normals(g, r, c, r + dr, c + dc, count);
      p->average_adjacent = count == 0 ? std::numeric_limits<float>::infinity() : sum / count;
    }
}

// RangeCount: green cells join their right neighbour's subgraph by relabelling
// the whole grid, and give theirs to the cell below.
int range_count(Grid& g, std::size_t point_count) {
  constexpr float kMaxDropoff = 7, kMaxZDiff = 0.07f;
  std::vector<float> size(std::size_t(g.rows * g.cols), 0.0f);
  const float density = float(point_count / std::size_t(g.rows * g.cols));
  const float steep = 2100 / density, adjacent = 2100 / density;
  int next_id = 1;
  for (int r = 0; r < g.rows - 1; ++r)
    for (int c = 0; c < g.cols - 1; ++c) {
      Plane* p = g.at(r, c);
      if (!p) continue;
      if (p->angle_from_z < steep && p->average_adjacent < adjacent) {
        if (p->subgraph == 0) p->subgraph = next_id++;
        size[std::size_t(p->subgraph)] += (p->p2.x - p->p1.x) * (p->p3.y - p->p1.y);
        const int current = p->subgraph;
        Plane* right = g.at(r, c + 1);
        Plane* down = g.at(r + 1, c);
        if (right && right->angle_from_z < steep &&
            angular_difference(p->normal, right->normal) < kMaxDropoff &&
            std::abs((p->p2.z + p->p3.z) / 2.0 - (right->p4.z + right->p1.z) / 2.0) < kMaxZDiff &&
            right->average_adjacent < adjacent) {
          if (right->subgraph != 0 && right->subgraph != p->subgraph) {
            for (Plane* q : g.planes)
              if (q && q->subgraph == current) q->subgraph = right->subgraph;
            size[std::size_t(right->subgraph)] += size[std::size_t(current)];
            size[std::size_t(current)] = 0;
          } else {
            right->subgraph = p->subgraph;
          }
          p->r_safe = right->l_safe = true;
        }
        if (down && down->angle_from_z < steep &&
            angular_difference(p->normal, down->normal) < kMaxDropoff &&
            std::abs((p->p4.z + p->p3.z) / 2.0 - (down->p2.z + down->p1.z) / 2.0) < kMaxZDiff &&
            down->average_adjacent < adjacent) {
          down->subgraph = p->subgraph;
          p->d_safe = down->u_safe = true;
        }
      }
      p->marked = true;
    }
  int largest = 0;
  for (std::size_t i = 1; i < size.size(); ++i)
    if (size[i] > size[std::size_t(largest)]) largest = int(i);
  return largest;
}

}  // namespace

std::vector<ThesisPoint> thesis_points(const PointCloud& cloud) {
  std::vector<ThesisPoint> out;
  out.reserve(cloud.points.size());
  for (const CloudPoint& p : cloud.points) {
    ThesisPoint t;
    t.x = p.x_m;
    t.y = p.y_m;
    t.z = p.z_m;
    t.r = p.r;
    t.g = p.g;
    t.b = p.b;
    t.i = p.row;
    t.j = p.col;
    t.d = int(p.disparity_px);
    out.push_back(t);
  }
  return out;
}

ThesisAnalysis thesis_planes_and_regions(const std::vector<ThesisPoint>& points, int width,
                                         int height) {
  ThesisAnalysis out;
  Grid g;
  g.rows = g.cols = 30;
  g.planes.assign(900, nullptr);
  const float dx = float(width) / float(g.cols), dy = float(height) / float(g.rows);
  for (int r = 0; r < g.rows; ++r)
    for (int c = 0; c < g.cols; ++c) {
      const int lx = int(c * dx), ly = int(r * dy);
      g.at(r, c) = fit_cell(points, lx, int(lx + dx), ly, int(ly + dy));
      out.valid_planes += g.at(r, c) != nullptr;
    }
  proximity_evaluation(g);
  out.largest_subgraph = range_count(g, points.size());
  return out;
}

ThesisAnalysis thesis_line_detect(std::vector<ThesisPoint>& points) {
  ThesisAnalysis out;
  constexpr unsigned kTheta = 90, kRho = 300;
  const float edge_threshold = 60;
  const unsigned min_points = 130;
  unsigned accumulator[kTheta][kRho];  // on the stack, as in the thesis (108 KB)
  for (auto& row : accumulator)
    for (unsigned& a : row) a = 0;
  const float angle_div = kPi * (2 / float(kTheta));
  int max_i = 0, max_j = 0, min_i = 500, min_j = 500;
  float max_z = 0, mean_z = 0;
  for (const ThesisPoint& p : points) {
    if (p.i > max_i) max_i = p.i;
    if (p.j > max_j) max_j = p.j;
    if (p.i < min_i) min_i = p.i;
    if (p.j < min_j) min_j = p.j;
    if (p.z > max_z) max_z = p.z;
  }
  ++max_j;
  ++max_i;
  const float max_rho = float(std::sqrt(std::pow(max_j, 2.0) + std::pow(max_i, 2.0)));
  const float divisor = max_rho / kRho;
  std::vector<ThesisPoint> td(std::size_t(max_i) * std::size_t(max_j));
  for (std::size_t i = 0; i < points.size(); ++i)
    mean_z = mean_z * (float(i) / (float(i) + 1)) + points[i].z / (float(i) + 1);
  for (ThesisPoint& t : td) {
    t.z = 0.5f;
    t.ref = -1;
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    ThesisPoint& t = td[std::size_t(points[i].i * max_j + points[i].j)];
    t = points[i];
    t.ref = long(i);
    t.h = (mean_z - t.z) * 30;
    if (t.h < -10) t.h = -10;
  }
  unsigned holes = 0;
  for (const ThesisPoint& t : td) holes += t.z == 0.5f;
  (void)holes;
  for (int i = min_i + 3; i < max_i - 1; ++i)
    for (int j = min_j + 3; j < max_j - 1; ++j) {
      const long c = long(i) * max_j + j, w = max_j;
      const auto h = [&](long k) { return td[std::size_t(k)].h; };
      const int gx = int(h(c + w - 1) + 2 * h(c + w) + h(c + 1 + w) -
                         (h(c - 1 - w) + 2 * h(c - w) + h(c - w + 1)));
      const int gy = int(h(c - w + 1) + 2 * h(c + 1) + h(c + 1 + w) -
                         (h(c - 1 - w) + 2 * h(c - 1) + h(c + w - 1)));
      td[std::size_t(c)].grade = float(std::abs(std::abs(gx) + std::abs(gy)));
      if (td[std::size_t(c)].grade > edge_threshold) {
        ++out.edge_pixels;
        for (unsigned t = 0; t < kTheta; ++t) {
          const int rho =
              int((j * std::cos(t * angle_div) + i * std::sin(t * angle_div)) / divisor);
          if (rho < int(kRho) && rho >= 0) ++accumulator[t][rho];
        }
        td[std::size_t(c)].on_edge = true;
      }
    }
  unsigned most = 0;
  for (unsigned t = 0; t < kTheta; ++t)
    for (unsigned r = 0; r < kRho; ++r)
      if (accumulator[t][r] > most) {
        most = accumulator[t][r];
        out.most_t = int(t);
        out.most_r = int(r);
      }
  for (unsigned t = 0; t < kTheta; ++t)
    for (unsigned r = 0; r < kRho; ++r) {
      int diff_t = std::abs(int(t) - out.most_t);
      const int diff_r = std::abs(int(r) - out.most_r);
      if (diff_t > int(kTheta / 2))
        diff_t = out.most_t < int(kTheta / 2) ? int(kTheta - t) + out.most_t
                                              : int(kTheta) - out.most_t + int(t);
      const unsigned a = accumulator[t][r];
      if (!(a > min_points && ((a > most * 4 / 7 && diff_r > 50) || a > most * 5 / 6))) continue;
      ++out.accepted_lines;
      const float alt = (diff_r > 50 || diff_t > 20) ? 255.0f : 0.0f;
      // Every pixel of the image is tested against the line, trigonometry included.
      for (int i = 0; i < max_i; ++i)
        for (int j = 0; j < max_j; ++j)
          if (int(r) ==
              int((j * std::cos(t * angle_div) + i * std::sin(t * angle_div)) / divisor)) {
            ThesisPoint& p = td[std::size_t(i * max_j + j)];
            p.r = 255;
            p.g = 0;
            p.b = alt;
          }
    }
  return out;
}

ThesisAnalysis thesis_whole_analysis(std::vector<ThesisPoint>& points, int width, int height) {
  ThesisAnalysis out = thesis_planes_and_regions(points, width, height);
  const ThesisAnalysis lines = thesis_line_detect(points);
  out.edge_pixels = lines.edge_pixels;
  out.most_t = lines.most_t;
  out.most_r = lines.most_r;
  out.accepted_lines = lines.accepted_lines;
  return out;
}

}  // namespace nadir::bench
