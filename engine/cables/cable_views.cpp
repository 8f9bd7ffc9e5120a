// Cross-view cable matching modulo 180 deg, smallest orientation error first.
#include "engine/cables/cable_views.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace nadir {
namespace {

// a mod 180 in [0, 180).
double wrap180(double a) {
  double r = std::fmod(a, 180.0);
  if (r < 0) r += 180.0;
  return r >= 180.0 ? 0.0 : r;
}

// |a - b| modulo 180, in [0, 90].
double orientation_error(double a, double b) {
  const double d = wrap180(a - b);
  return std::min(d, 180.0 - d);
}

}  // namespace

CableViewComparison compare_cable_views(const std::vector<Cable>& first,
                                        const std::vector<Cable>& second,
                                        const CableMatchParams& params) {
  CableViewComparison out;
  const double rotation = params.expected_rotation_deg;
  std::vector<std::tuple<double, int, int>> pairs;  // error, first, second
  for (int a = 0; a < int(first.size()); ++a)
    for (int b = 0; b < int(second.size()); ++b) {
      const double err = orientation_error(second[std::size_t(b)].orientation_deg,
                                           first[std::size_t(a)].orientation_deg + rotation);
      // NaN orientations (bad data) never match.
      if (err <= params.tolerance_deg) pairs.emplace_back(err, a, b);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used_first(first.size(), false), used_second(second.size(), false);
  for (const auto& [err, a, b] : pairs) {
    if (used_first[std::size_t(a)] || used_second[std::size_t(b)]) continue;
    used_first[std::size_t(a)] = used_second[std::size_t(b)] = true;
    out.matches.push_back({a, b, err});
  }
  for (int a = 0; a < int(first.size()); ++a) {
    if (used_first[std::size_t(a)]) continue;
    const double o = first[std::size_t(a)].orientation_deg;
    out.hidden.push_back({1, a, o, wrap180(o + rotation)});
  }
  for (int b = 0; b < int(second.size()); ++b) {
    if (used_second[std::size_t(b)]) continue;
    const double o = second[std::size_t(b)].orientation_deg;
    out.hidden.push_back({2, b, o, wrap180(o - rotation)});
  }
  return out;
}

}  // namespace nadir
