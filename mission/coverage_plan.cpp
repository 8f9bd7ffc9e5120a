// Interval arithmetic on orientations modulo 180 degrees: each view's blind
// cone, their intersection, and the yaw whose cone misses what is left.
#include "mission/coverage_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/common/angles.h"

namespace nadir {
namespace {

using Intervals = std::vector<OrientationInterval>;

double mod180(double a_deg) {
  const double m = std::fmod(a_deg, 180.0);
  return m < 0 ? m + 180.0 : m;
}

// The blind cone of a view at `yaw_deg`, split where it wraps past 0/180.
Intervals blind_cone(double yaw_deg, double half_width_deg) {
  if (half_width_deg >= 90) return {{0, 180}};
  if (half_width_deg <= 0) return {};
  const double lo = mod180(yaw_deg) - half_width_deg, hi = mod180(yaw_deg) + half_width_deg;
  Intervals out;
  if (lo < 0) out.push_back({lo + 180, 180});
  if (hi > 180) out.push_back({0, hi - 180});
  out.push_back({std::max(lo, 0.0), std::min(hi, 180.0)});
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.from_deg < b.from_deg; });
  return out;
}

// Both sets sorted and disjoint: their common part, sorted.
Intervals intersect(const Intervals& a, const Intervals& b) {
  Intervals out;
  for (const OrientationInterval& x : a)
    for (const OrientationInterval& y : b) {
      const double from = std::max(x.from_deg, y.from_deg), to = std::min(x.to_deg, y.to_deg);
      if (to - from > 1e-9) out.push_back({from, to});
    }
  std::sort(out.begin(), out.end(),
            [](const auto& p, const auto& q) { return p.from_deg < q.from_deg; });
  return out;
}

Intervals uncovered_by(const std::vector<double>& yaws_deg, double half_width_deg) {
  Intervals left = {{0, 180}};
  for (double yaw : yaws_deg) left = intersect(left, blind_cone(yaw, half_width_deg));
  return left;
}

double total_width_deg(const Intervals& set) {
  double w = 0;
  for (const OrientationInterval& i : set) w += i.width_deg();
  return w;
}

// The centre of the uncovered set along the circle of orientations: the
// pieces straddling 0/180 are joined (b..180 then 0..a), so the centre of
// one cone-shaped gap is its true middle, not 90 degrees away from it.
double centre_deg(const Intervals& set) {
  const bool wraps =
      set.size() > 1 && set.front().from_deg < 1e-9 && set.back().to_deg > 180 - 1e-9;
  // Unroll: the pieces after the wrap come after 180.
  double lo = 1e9, hi = -1e9;
  for (const OrientationInterval& i : set) {
    const bool after_wrap = wraps && i.from_deg < 90;
    lo = std::min(lo, i.from_deg + (after_wrap ? 180 : 0));
    hi = std::max(hi, i.to_deg + (after_wrap ? 180 : 0));
  }
  return mod180((lo + hi) / 2);
}

// Of the two headings that give one baseline orientation (yaw and yaw+180),
// the one nearer `from_deg`: the shorter turn.
double nearer_heading_deg(double orientation_deg, double from_deg) {
  const double a = wrap_heading_deg(orientation_deg), b = wrap_heading_deg(orientation_deg + 180);
  return std::abs(wrap_heading_deg(a - from_deg)) <= std::abs(wrap_heading_deg(b - from_deg)) ? a
                                                                                              : b;
}

}  // namespace

double CoveragePlan::uncovered_width_deg() const { return total_width_deg(uncovered); }

CoveragePlan plan_coverage(const std::vector<double>& capture_yaws_deg,
                           double blind_half_width_deg) {
  CoveragePlan plan;
  plan.uncovered = uncovered_by(capture_yaws_deg, blind_half_width_deg);
  if (plan.uncovered.empty()) return plan;
  // A view sees best square to its baseline: its baseline 90 degrees from the
  // middle of the gap puts the whole gap (at most the cone wide) as far from
  // its own blind cone as it can be.
  const double last_yaw_deg = capture_yaws_deg.empty() ? 0 : capture_yaws_deg.back();
  plan.extra_yaw_deg = nearer_heading_deg(centre_deg(plan.uncovered) + 90, last_yaw_deg);
  std::vector<double> with_extra = capture_yaws_deg;
  with_extra.push_back(*plan.extra_yaw_deg);
  plan.uncovered_after_extra = uncovered_by(with_extra, blind_half_width_deg);
  return plan;
}

std::string describe_orientations(const std::vector<OrientationInterval>& intervals) {
  std::string out;
  for (std::size_t k = 0; k < intervals.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f-%.1f", intervals[k].from_deg, intervals[k].to_deg);
    out += (k == 0 ? "" : k + 1 == intervals.size() ? " and " : ", ") + std::string(buf);
  }
  return out.empty() ? "none" : out + " deg";
}

}  // namespace nadir
