// The truth rule of a deployment site (issue 10, item 5): the true terrain's
// plane fit in the footprint disc and the distance to the elevated cables.
#include "engine/experiments/site_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace nadir {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

struct DiscSample {
  double dx_m, dy_m, z_m;  // offset from the centre, true height
};

std::vector<DiscSample> sample_disc(const sim::Terrain& terrain, double x_m, double y_m,
                                    double radius_m, double sample_m) {
  std::vector<DiscSample> out;
  if (!(sample_m > 0)) sample_m = SiteTruthRule{}.sample_m;
  const int n = int(std::floor(std::max(radius_m, 0.0) / sample_m + 1e-9));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j) {
      const double dx = j * sample_m, dy = i * sample_m;
      if (dx * dx + dy * dy <= radius_m * radius_m + 1e-12)
        out.push_back({dx, dy, terrain.height_m(x_m + dx, y_m + dy)});
    }
  return out;
}

// Least-squares plane z = a dx + b dy + c (centred sums); the slope and the
// largest |residual|.
void fit_plane(const std::vector<DiscSample>& s, SiteTruth* t) {
  const double n = double(s.size());
  double mx = 0, my = 0, mz = 0;
  for (const DiscSample& p : s) mx += p.dx_m, my += p.dy_m, mz += p.z_m;
  mx /= n, my /= n, mz /= n;
  double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
  for (const DiscSample& p : s) {
    const double x = p.dx_m - mx, y = p.dy_m - my, z = p.z_m - mz;
    sxx += x * x, sxy += x * y, syy += y * y, sxz += x * z, syz += y * z;
  }
  const double det = sxx * syy - sxy * sxy;
  const double a = det > 0 ? (sxz * syy - syz * sxy) / det : 0;
  const double b = det > 0 ? (syz * sxx - sxz * sxy) / det : 0;
  t->slope_deg = std::atan(std::hypot(a, b)) * kDegPerRad;
  t->step_m = 0;
  for (const DiscSample& p : s)
    t->step_m = std::max(t->step_m, std::abs(p.z_m - mz - a * (p.dx_m - mx) - b * (p.dy_m - my)));
}

double segment_distance_m(double px, double py, const Eigen::Vector3d& a,
                          const Eigen::Vector3d& b) {
  const double ux = b.x() - a.x(), uy = b.y() - a.y();
  const double len2 = ux * ux + uy * uy;
  const double t =
      len2 > 0 ? std::clamp(((px - a.x()) * ux + (py - a.y()) * uy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - a.x() - t * ux, py - a.y() - t * uy);
}

}  // namespace

SiteTruthRule site_truth_rule_for_robot(double length_m, double width_m) {
  SiteTruthRule rule;
  rule.disc_radius_m = 0.5 * std::hypot(length_m, width_m);
  return rule;
}

SiteTruthRule site_truth_rule_for_robot(const sim::World& world) {
  const Eigen::Vector3d& size = world.robot.spec().size_m;
  return site_truth_rule_for_robot(size.x(), size.y());
}

double horizontal_cable_distance_m(const sim::World& world, double x_m, double y_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const sim::Cable& cable : world.cables) {
    if (!cable.elevated()) continue;
    const std::vector<Eigen::Vector3d>& axis = cable.axis();
    if (axis.size() == 1) best = std::min(best, std::hypot(x_m - axis[0].x(), y_m - axis[0].y()));
    for (std::size_t k = 0; k + 1 < axis.size(); ++k)
      best = std::min(best, segment_distance_m(x_m, y_m, axis[k], axis[k + 1]));
  }
  return best;
}

SiteTruth terrain_truth(const sim::World& world, double x_m, double y_m,
                        const SiteTruthRule& rule) {
  SiteTruth t;
  t.cable_distance_m = std::numeric_limits<double>::infinity();
  if (world.terrain)
    fit_plane(sample_disc(*world.terrain, x_m, y_m, rule.disc_radius_m, rule.sample_m), &t);
  t.safe = t.slope_deg <= rule.max_slope_deg && t.step_m <= rule.max_step_m;
  return t;
}

SiteTruth quad_terrain_truth(const sim::World& world, const GroundQuad& q,
                             const SiteTruthRule& rule) {
  SiteTruth t;
  t.cable_distance_m = std::numeric_limits<double>::infinity();
  const double sample_m = rule.sample_m > 0 ? rule.sample_m : SiteTruthRule{}.sample_m;
  double longest_m = 0;
  for (std::size_t k = 0; k < 4; ++k)
    longest_m =
        std::max(longest_m, std::hypot(q[(k + 1) % 4][0] - q[k][0], q[(k + 1) % 4][1] - q[k][1]));
  if (!world.terrain || !std::isfinite(longest_m)) return t;
  // Samples on a bilinear (s, u) lattice, offsets from the first corner.
  const int n = std::clamp(int(std::ceil(longest_m / sample_m)), 1, 1000);
  std::vector<DiscSample> samples;
  samples.reserve(std::size_t(n + 1) * std::size_t(n + 1));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double s = double(j) / n, u = double(i) / n;
      double p[2];
      for (int d = 0; d < 2; ++d)
        p[d] = (1 - s) * (1 - u) * q[0][std::size_t(d)] + s * (1 - u) * q[1][std::size_t(d)] +
               s * u * q[2][std::size_t(d)] + (1 - s) * u * q[3][std::size_t(d)];
      samples.push_back({p[0] - q[0][0], p[1] - q[0][1], world.terrain->height_m(p[0], p[1])});
    }
  fit_plane(samples, &t);
  t.safe = t.slope_deg <= rule.max_slope_deg && t.step_m <= rule.max_step_m;
  return t;
}

SiteTruth site_truth(const sim::World& world, double x_m, double y_m, const SiteTruthRule& rule) {
  SiteTruth t = terrain_truth(world, x_m, y_m, rule);
  t.cable_distance_m = horizontal_cable_distance_m(world, x_m, y_m);
  t.safe = t.safe && t.cable_distance_m >= rule.min_cable_distance_m;
  return t;
}

}  // namespace nadir
