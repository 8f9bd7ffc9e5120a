// Cross-view cable matching modulo 180 deg: the most matches with the smallest
// summed orientation error (exact for small views, greedy beyond).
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

// Views this small are matched exactly (every assignment tried): up to
// CableParams' default 4 cables a view this is at most a few hundred steps.
constexpr std::size_t kExactUpTo = 6;

struct Assignment {
  std::vector<int> second_of;  // per first cable: its second-view match or -1
  int matched = 0;
  double error = 0;
};

// Best assignment from first cable a on: most matches, then the smallest
// summed error.
void search(const std::vector<std::vector<double>>& err, std::size_t a, std::vector<bool>& used,
            Assignment& now, Assignment& best) {
  if (a == err.size()) {
    if (now.matched > best.matched || (now.matched == best.matched && now.error < best.error))
      best = now;
    return;
  }
  now.second_of[a] = -1;
  search(err, a + 1, used, now, best);
  for (std::size_t b = 0; b < used.size(); ++b) {
    if (used[b] || !(err[a][b] >= 0)) continue;
    used[b] = true;
    now.second_of[a] = int(b);
    ++now.matched;
    now.error += err[a][b];
    search(err, a + 1, used, now, best);
    now.error -= err[a][b];
    --now.matched;
    used[b] = false;
  }
  now.second_of[a] = -1;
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
  std::vector<bool> used_first(first.size(), false), used_second(second.size(), false);
  if (first.size() <= kExactUpTo && second.size() <= kExactUpTo) {
    // Greedy smallest-error-first can pair a cable with the wrong partner
    // and leave two cables hidden that an exact assignment matches (three
    // or four cables a view, some within the tolerance of two others).
    std::vector<std::vector<double>> err(first.size(), std::vector<double>(second.size(), -1));
    for (const auto& [e, a, b] : pairs) err[std::size_t(a)][std::size_t(b)] = e;
    Assignment now, best;
    now.second_of.assign(first.size(), -1);
    best = now;
    search(err, 0, used_second, now, best);
    std::fill(used_second.begin(), used_second.end(), false);
    for (std::size_t a = 0; a < first.size(); ++a) {
      const int b = best.second_of[a];
      if (b < 0) continue;
      used_first[a] = used_second[std::size_t(b)] = true;
      out.matches.push_back({int(a), b, err[a][std::size_t(b)]});
    }
    std::sort(out.matches.begin(), out.matches.end(), [](const CableMatch& x, const CableMatch& y) {
      return x.orientation_error_deg < y.orientation_error_deg;
    });
  } else {
    std::sort(pairs.begin(), pairs.end());
    for (const auto& [e, a, b] : pairs) {
      if (used_first[std::size_t(a)] || used_second[std::size_t(b)]) continue;
      used_first[std::size_t(a)] = used_second[std::size_t(b)] = true;
      out.matches.push_back({a, b, e});
    }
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
