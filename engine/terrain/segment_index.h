// A spatial index of ground segments (camera x/y metres) with exact nearest
// and within-radius queries, so that site choice need not measure every cell
// against every obstacle.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace nadir {

using GroundXY = std::array<double, 2>;

// From p to q; a point when p == q.
struct GroundSegment {
  GroundXY p, q;
};

// The one formula every caller uses, so that the index's answers equal a
// loop over all segments to the bit. Squared: callers take one root at the end.
inline double distance2_to_segment_m2(const GroundXY& x, const GroundSegment& s) {
  const double dx = s.q[0] - s.p[0], dy = s.q[1] - s.p[1];
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((x[0] - s.p[0]) * dx + (x[1] - s.p[1]) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = x[0] - (s.p[0] + t * dx), ey = x[1] - (s.p[1] + t * dy);
  return ex * ex + ey * ey;
}

// Segments filed in a uniform grid of buckets over their bounding box (each
// in every bucket its own box touches), under a pyramid of 2 x 2 merges that
// holds the tight box of what lies below: a query descends only where a box
// is nearer than what it has found, so empty ground costs nothing (a cell
// half a metre from the nearest border would otherwise scan thousands of
// empty buckets). Segments with a non-finite coordinate are left out: their
// distance is never a number, and a loop over all segments skips it too.
class SegmentIndex {
 public:
  SegmentIndex() = default;
  explicit SegmentIndex(std::vector<GroundSegment> segments);

  // The segments as given (indices are into this).
  const std::vector<GroundSegment>& segments() const { return segments_; }

  // The nearest segment and its distance, the root of its
  // distance2_to_segment_m2: equal to a loop over all segments. Segment -1
  // and infinity when there is none. A hint (any segment, -1 for none) gives
  // the same answer, sooner when it is near x: the last query's, say.
  struct Nearest {
    double distance_m = std::numeric_limits<double>::infinity();
    int segment = -1;
  };
  Nearest nearest(const GroundXY& x, int hint = -1) const;

  // The same for the least distance_m(i), a distance never less than the
  // root of segment i's distance2_to_segment_m2 by more than rounding (a
  // point's std::hypot, say). Equal to a loop over all segments.
  template <typename Distance>
  Nearest least(const GroundXY& x, Distance distance_m, int hint = -1) const;

  // Calls visit(i) once for every segment i with distance2_to_segment_m2(x,
  // segment i) <= radius_m * radius_m, in no particular order.
  template <typename Visit>
  void visit_within(const GroundXY& x, double radius_m, Visit visit) const;

 private:
  struct Box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
    double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
    bool empty() const { return x0 > x1; }
  };
  struct Level {
    int nx = 0, ny = 0;
    std::vector<Box> boxes;  // row-major
  };

  static double box_distance2_m2(const Box& b, const GroundXY& x);
  // Slack on every prune, far above the rounding of the distances compared.
  double pad_m(const GroundXY& x) const {
    return 1e-9 * (std::abs(x[0]) + std::abs(x[1]) + scale_m_);
  }
  int bucket_of(double v, double v0, int n) const {
    return int(std::clamp(std::floor((v - v0) / bucket_m_), 0.0, double(n - 1)));
  }
  double outside_ring_m(const GroundXY& x, int ci, int cj, int k) const;
  bool hint_ok(int hint) const {
    return hint >= 0 && std::size_t(hint) < segments_.size() &&
           first_bucket_[std::size_t(hint)] >= 0;
  }
  template <typename Leaf>
  void search(const GroundXY& x, const double& reach2_m2, Leaf& leaf) const;
  template <typename Leaf>
  void search_near(const GroundXY& x, const double& reach2_m2, Leaf& leaf) const;
  template <typename Leaf>
  void descend(int level, int i, int j, const GroundXY& x, const double& reach2_m2,
               Leaf& leaf) const;

  std::vector<GroundSegment> segments_;
  double x0_m_ = 0, y0_m_ = 0, bucket_m_ = 1, scale_m_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<int> start_;         // per bucket, into filed_; one past the end last
  std::vector<int> filed_;         // segment indices, grouped by bucket
  std::vector<int> first_bucket_;  // per segment: where visit_within reports it
  std::vector<Level> levels_;      // [0]: the buckets; the last: one box over all
};

// --- Templates. ---------------------------------------------------------------

inline double SegmentIndex::box_distance2_m2(const Box& b, const GroundXY& x) {
  const double dx = std::max({b.x0 - x[0], 0.0, x[0] - b.x1});
  const double dy = std::max({b.y0 - x[1], 0.0, x[1] - b.y1});
  return dx * dx + dy * dy;
}

// Depth first, the nearer child first; `leaf` scans a bucket and may shrink
// reach2_m2, past which (squared box distance) nothing is visited.
template <typename Leaf>
void SegmentIndex::search(const GroundXY& x, const double& reach2_m2, Leaf& leaf) const {
  if (levels_.empty()) return;
  const Box& root = levels_.back().boxes.front();
  if (root.empty() || box_distance2_m2(root, x) > reach2_m2) return;
  if (levels_.size() == 1)
    leaf(0);
  else
    descend(int(levels_.size()) - 1, 0, 0, x, reach2_m2, leaf);
}

template <typename Leaf>
void SegmentIndex::descend(int level, int i, int j, const GroundXY& x, const double& reach2_m2,
                           Leaf& leaf) const {
  const Level& down = levels_[std::size_t(level) - 1];
  struct Kid {
    double d2;
    int i, j;
  };
  std::array<Kid, 4> kids;
  int n = 0;
  for (int cj = 2 * j; cj < std::min(2 * j + 2, down.ny); ++cj)
    for (int ci = 2 * i; ci < std::min(2 * i + 2, down.nx); ++ci) {
      const Box& b = down.boxes[std::size_t(cj * down.nx + ci)];
      if (b.empty()) continue;
      const Kid kid{box_distance2_m2(b, x), ci, cj};
      int k = n++;
      for (; k > 0 && kids[std::size_t(k) - 1].d2 > kid.d2; --k)
        kids[std::size_t(k)] = kids[std::size_t(k) - 1];
      kids[std::size_t(k)] = kid;
    }
  for (int k = 0; k < n; ++k) {
    const Kid& kid = kids[std::size_t(k)];
    if (kid.d2 > reach2_m2) break;  // sorted, and reach only shrinks
    if (level == 1)
      leaf(kid.j * nx_ + kid.i);
    else
      descend(level - 1, kid.i, kid.j, x, reach2_m2, leaf);
  }
}

// Nearest-first queries look at the rings of buckets around x's own first:
// where segments are dense (a cell's nearest obstacle a cell or two away)
// that settles it without the pyramid's descent, which then skips the
// ground that is empty.
template <typename Leaf>
void SegmentIndex::search_near(const GroundXY& x, const double& reach2_m2, Leaf& leaf) const {
  constexpr int kRings = 2;
  if (nx_ == 0 || !std::isfinite(x[0]) || !std::isfinite(x[1])) return search(x, reach2_m2, leaf);
  const int ci = bucket_of(x[0], x0_m_, nx_), cj = bucket_of(x[1], y0_m_, ny_);
  const Level& leaves = levels_.front();
  const auto offer = [&](int i, int j) {
    if (i < 0 || i >= nx_ || j < 0 || j >= ny_) return;
    const Box& b = leaves.boxes[std::size_t(j * nx_ + i)];
    if (!b.empty() && box_distance2_m2(b, x) <= reach2_m2) leaf(j * nx_ + i);
  };
  for (int k = 0; k <= kRings; ++k) {
    for (int i = ci - k; i <= ci + k; ++i) offer(i, cj - k);
    for (int j = cj - k + 1; j < cj + k; ++j) offer(ci - k, j), offer(ci + k, j);
    if (k > 0)
      for (int i = ci - k; i <= ci + k; ++i) offer(i, cj + k);
    const double outside = outside_ring_m(x, ci, cj, k);
    if (outside * outside > reach2_m2) return;
  }
  search(x, reach2_m2, leaf);
}

template <typename Distance>
SegmentIndex::Nearest SegmentIndex::least(const GroundXY& x, Distance distance_m, int hint) const {
  Nearest best;
  double reach2 = std::numeric_limits<double>::infinity();
  double worth2 = reach2;  // beyond this squared distance an item cannot be nearer
  const double pad = pad_m(x);
  const auto offer = [&](int i) {
    if (distance2_to_segment_m2(x, segments_[std::size_t(i)]) > worth2) return;
    const double d = distance_m(i);
    if (d < best.distance_m) {
      best = {d, i};
      reach2 = (d + pad) * (d + pad);
      worth2 = d * d * (1 + 1e-9);
    }
  };
  if (hint_ok(hint)) offer(hint);
  auto leaf = [&](int b) {
    for (int k = start_[std::size_t(b)]; k < start_[std::size_t(b) + 1]; ++k)
      offer(filed_[std::size_t(k)]);
  };
  search_near(x, reach2, leaf);
  return best;
}

template <typename Visit>
void SegmentIndex::visit_within(const GroundXY& x, double radius_m, Visit visit) const {
  const double r2 = radius_m * radius_m;
  const double reach = radius_m + pad_m(x);
  const double reach2 = reach * reach;
  auto leaf = [&](int b) {
    for (int k = start_[std::size_t(b)]; k < start_[std::size_t(b) + 1]; ++k) {
      const int i = filed_[std::size_t(k)];
      // Each segment once, from its first bucket: every bucket's box holds the
      // boxes of its segments, so that one is visited whenever it is in reach.
      if (first_bucket_[std::size_t(i)] != b) continue;
      if (distance2_to_segment_m2(x, segments_[std::size_t(i)]) <= r2) visit(i);
    }
  };
  search(x, reach2, leaf);
}

}  // namespace nadir
