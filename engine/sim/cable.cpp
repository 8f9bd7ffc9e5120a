// Cable geometry (sagging parabola or ground drape) and ray intersection.
#include "engine/sim/cable.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/sim/frames.h"
#include "engine/sim/terrain.h"

namespace nadir::sim {
namespace {
constexpr int kGroup = 8;
}

namespace {
bool intersect_sphere(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& c,
                      double r, double* t) {
  const Eigen::Vector3d oc = o - c;
  const double b = d.dot(oc), h = b * b - (oc.dot(oc) - r * r);
  if (h < 0) return false;
  *t = -b - std::sqrt(h);
  return true;
}
}  // namespace

bool intersect_capsule(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double r, double t_max, double* t_hit) {
  // Closed form for a capsule (cylinder body + sphere caps); d is unit.
  const Eigen::Vector3d ba = b - a, oa = o - a;
  const double baba = ba.dot(ba), bard = ba.dot(d), baoa = ba.dot(oa);
  const double rdoa = d.dot(oa), oaoa = oa.dot(oa);
  const double qa = baba - bard * bard;
  double t = -1;
  if (qa < 1e-12 * baba) {  // ray along the axis: only the caps can be hit first
    double t1, t2;
    const bool h1 = intersect_sphere(o, d, a, r, &t1), h2 = intersect_sphere(o, d, b, r, &t2);
    if (h1 && h2)
      t = std::min(t1, t2);
    else if (h1)
      t = t1;
    else if (h2)
      t = t2;
  } else {
    const double qb = baba * rdoa - baoa * bard;
    const double qc = baba * oaoa - baoa * baoa - r * r * baba;
    const double h = qb * qb - qa * qc;
    if (h < 0) return false;  // misses the infinite cylinder, so the capsule too
    t = (-qb - std::sqrt(h)) / qa;
    const double y = baoa + t * bard;
    if (y <= 0 || y >= baba) {
      if (!intersect_sphere(o, d, y <= 0 ? a : b, r, &t)) return false;
    }
  }
  if (t <= 0 || t > t_max) return false;
  *t_hit = t;
  return true;
}

Cable Cable::build(const CableSpec& spec, const Terrain& terrain) {
  Cable c;
  c.spec_ = spec;
  c.radius_ = 0.5 * spec.diameter_m;
  const Eigen::Vector3d dir = bearing_direction(spec.bearing_deg);
  const Eigen::Vector3d mid(spec.center_m.x(), spec.center_m.y(), 0);
  const double half = 0.5 * spec.length_m;
  if (spec.height_m > 0) {
    // A parabola (a shallow catenary) through the midspan point.
    const double z_mid = terrain.height_m(mid.x(), mid.y()) + spec.height_m;
    const int n = 64;
    for (int k = 0; k <= n; ++k) {
      const double u = double(k) / n;  // 0..1 anchor to anchor
      const double s = (u - 0.5) * spec.length_m;
      const double z = z_mid + spec.sag_m * 4.0 * (u - 0.5) * (u - 0.5);
      c.axis_.push_back(mid + s * dir + Eigen::Vector3d(0, 0, z));
    }
  } else {
    // Draped over the ground, resting on it (axis one radius up).
    const double step = 0.02;
    const int n = std::max(2, int(std::ceil(spec.length_m / step)));
    for (int k = 0; k <= n; ++k) {
      const double s = -half + spec.length_m * k / n;
      const Eigen::Vector3d p = mid + s * dir;
      c.axis_.emplace_back(p.x(), p.y(), terrain.height_m(p.x(), p.y()) + c.radius_);
    }
  }
  // Bounding capsules: chord of a run of axis points, radius = the run's
  // largest deviation from the chord plus the cable radius.
  auto bound = [&c](int first, int last) {
    Group g;
    g.first = first;
    g.last = last;
    g.a = c.axis_[size_t(first)];
    g.b = c.axis_[size_t(last)];
    double dev = 0;
    const Eigen::Vector3d ab = g.b - g.a;
    for (int k = first; k <= last; ++k) {
      const Eigen::Vector3d ap = c.axis_[size_t(k)] - g.a;
      const double t = std::clamp(ap.dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      dev = std::max(dev, (ap - t * ab).norm());
    }
    g.radius = c.radius_ + dev + 1e-6;
    return g;
  };
  const int segments = int(c.axis_.size()) - 1;
  c.whole_ = bound(0, segments);
  for (int first = 0; first < segments; first += kGroup)
    c.groups_.push_back(bound(first, std::min(segments, first + kGroup)));
  return c;
}

namespace {
// Smallest distance between segments p1-q1 and p2-q2 (Ericson, Real-Time
// Collision Detection, 5.1.9).
double segment_segment_distance(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                const Eigen::Vector3d& p2, const Eigen::Vector3d& q2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 1e-18 && e <= 1e-18) return r.norm();
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p1 + d1 * s) - (p2 + d2 * t)).norm();
}
}  // namespace

bool Cable::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t_max,
                      double* t_hit, Eigen::Vector3d* normal) const {
  // The ray as a finite segment for the bounding tests (rays longer than
  // 100 m see nothing more of a site a few metres across).
  // Cheapest rejection first: distance between the ray's line and the
  // chord's line (never more than the segment distance).
  const Eigen::Vector3d chord = whole_.b - whole_.a, n = d.cross(chord);
  const double n2 = n.squaredNorm();
  if (n2 > 1e-18 * chord.squaredNorm()) {
    const double line_dist = std::abs((o - whole_.a).dot(n)) / std::sqrt(n2);
    if (line_dist > whole_.radius) return false;
  }
  const Eigen::Vector3d end = o + d * std::min(t_max, 100.0);
  if (segment_segment_distance(o, end, whole_.a, whole_.b) > whole_.radius) return false;
  double best = t_max;
  int best_seg = -1;
  for (const Group& g : groups_) {
    if (segment_segment_distance(o, end, g.a, g.b) > g.radius) continue;
    for (int k = g.first; k < g.last; ++k) {
      double t;
      if (intersect_capsule(o, d, axis_[size_t(k)], axis_[size_t(k) + 1], radius_, best, &t)) {
        best = t;
        best_seg = k;
      }
    }
  }
  if (best_seg < 0) return false;
  *t_hit = best;
  if (normal) *normal = normal_at(best_seg, o + best * d);
  return true;
}

Eigen::Vector3d Cable::normal_at(int segment, const Eigen::Vector3d& p) const {
  const Eigen::Vector3d a = axis_[size_t(segment)], ab = axis_[size_t(segment) + 1] - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).normalized();
}

}  // namespace nadir::sim
