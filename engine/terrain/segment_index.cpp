// The segment index: buckets sized from the data, a pyramid of tight boxes
// over them, and the nearest-distance query.
#include "engine/terrain/segment_index.h"

#include <utility>

namespace nadir {
namespace {

constexpr int kMaxSide = 1024;  // buckets a side

bool finite(const GroundSegment& s) {
  return std::isfinite(s.p[0]) && std::isfinite(s.p[1]) && std::isfinite(s.q[0]) &&
         std::isfinite(s.q[1]);
}

double median_length_m(const std::vector<GroundSegment>& segments, const std::vector<int>& kept) {
  std::vector<double> len;
  len.reserve(kept.size());
  for (int i : kept) {
    const GroundSegment& s = segments[std::size_t(i)];
    len.push_back(std::hypot(s.q[0] - s.p[0], s.q[1] - s.p[1]));
  }
  const auto mid = len.begin() + std::ptrdiff_t(len.size() / 2);
  std::nth_element(len.begin(), mid, len.end());
  return *mid;
}

// About one segment a bucket over the extent, and no smaller than the
// typical segment, which would then be filed in many buckets.
double bucket_size_m(double w, double h, std::size_t n, double median_m) {
  double s = w * h > 0 ? std::sqrt(w * h / double(n)) : std::max(w, h) / double(n);
  s = std::max({s, median_m, std::max(w, h) / (kMaxSide - 1)});
  return std::isfinite(s) && s > 0 ? s : 1.0;
}

int side_buckets(double extent_m, double bucket_m) {
  return int(std::clamp(std::floor(extent_m / bucket_m) + 1, 1.0, double(kMaxSide)));
}

}  // namespace

SegmentIndex::SegmentIndex(std::vector<GroundSegment> segments)
    : segments_(std::move(segments)), first_bucket_(segments_.size(), -1) {
  std::vector<int> kept;
  Box extent;
  const auto grow = [](Box& b, const GroundSegment& s) {
    b.x0 = std::min({b.x0, s.p[0], s.q[0]});
    b.x1 = std::max({b.x1, s.p[0], s.q[0]});
    b.y0 = std::min({b.y0, s.p[1], s.q[1]});
    b.y1 = std::max({b.y1, s.p[1], s.q[1]});
  };
  for (std::size_t i = 0; i < segments_.size(); ++i)
    if (finite(segments_[i])) {
      kept.push_back(int(i));
      grow(extent, segments_[i]);
    }
  if (kept.empty()) return;
  x0_m_ = extent.x0;
  y0_m_ = extent.y0;
  scale_m_ = std::abs(extent.x0) + std::abs(extent.x1) + std::abs(extent.y0) + std::abs(extent.y1);
  const double w = extent.x1 - extent.x0, h = extent.y1 - extent.y0;
  bucket_m_ = bucket_size_m(w, h, kept.size(), median_length_m(segments_, kept));
  nx_ = side_buckets(w, bucket_m_);
  ny_ = side_buckets(h, bucket_m_);

  // Counting sort of the segments into every bucket their box touches.
  const auto bucket = [this](double v, double v0, int n) { return bucket_of(v, v0, n); };
  struct Range {
    int i0, i1, j0, j1;
  };
  std::vector<Range> ranges;
  ranges.reserve(kept.size());
  start_.assign(std::size_t(nx_) * std::size_t(ny_) + 1, 0);
  for (int i : kept) {
    const GroundSegment& s = segments_[std::size_t(i)];
    const Range r{
        bucket(std::min(s.p[0], s.q[0]), x0_m_, nx_), bucket(std::max(s.p[0], s.q[0]), x0_m_, nx_),
        bucket(std::min(s.p[1], s.q[1]), y0_m_, ny_), bucket(std::max(s.p[1], s.q[1]), y0_m_, ny_)};
    ranges.push_back(r);
    first_bucket_[std::size_t(i)] = r.j0 * nx_ + r.i0;
    for (int bj = r.j0; bj <= r.j1; ++bj)
      for (int bi = r.i0; bi <= r.i1; ++bi) ++start_[std::size_t(bj * nx_ + bi) + 1];
  }
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  filed_.resize(std::size_t(start_.back()));
  std::vector<int> next(start_.begin(), start_.end() - 1);
  Level leaves{nx_, ny_, std::vector<Box>(std::size_t(nx_) * std::size_t(ny_))};
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const Range& r = ranges[k];
    const GroundSegment& s = segments_[std::size_t(kept[k])];
    for (int bj = r.j0; bj <= r.j1; ++bj)
      for (int bi = r.i0; bi <= r.i1; ++bi) {
        const std::size_t b = std::size_t(bj * nx_ + bi);
        filed_[std::size_t(next[b]++)] = kept[k];
        grow(leaves.boxes[b], s);
      }
  }

  // The pyramid: each level's box holds the four below it.
  levels_.push_back(std::move(leaves));
  while (levels_.back().nx > 1 || levels_.back().ny > 1) {
    const Level& down = levels_.back();
    Level up{(down.nx + 1) / 2, (down.ny + 1) / 2, {}};
    up.boxes.resize(std::size_t(up.nx) * std::size_t(up.ny));
    for (int j = 0; j < down.ny; ++j)
      for (int i = 0; i < down.nx; ++i) {
        const Box& b = down.boxes[std::size_t(j * down.nx + i)];
        Box& u = up.boxes[std::size_t((j / 2) * up.nx + i / 2)];
        u.x0 = std::min(u.x0, b.x0);
        u.x1 = std::max(u.x1, b.x1);
        u.y0 = std::min(u.y0, b.y0);
        u.y1 = std::max(u.y1, b.y1);
      }
    levels_.push_back(std::move(up));
  }
}

SegmentIndex::Nearest SegmentIndex::nearest(const GroundXY& x, int hint) const {
  double best2 = std::numeric_limits<double>::infinity();
  double reach2 = best2;
  int best = -1;
  const double pad = pad_m(x);
  const auto offer = [&](int i) {
    const GroundSegment& s = segments_[std::size_t(i)];
    // The segment's box first: most are beyond reach, and cheaper to tell so.
    const double bx =
        std::max({std::min(s.p[0], s.q[0]) - x[0], 0.0, x[0] - std::max(s.p[0], s.q[0])});
    const double by =
        std::max({std::min(s.p[1], s.q[1]) - x[1], 0.0, x[1] - std::max(s.p[1], s.q[1])});
    if (bx * bx + by * by > reach2) return;
    const double d2 = distance2_to_segment_m2(x, s);
    if (d2 < best2) {
      best2 = d2;
      best = i;
      const double reach = std::sqrt(best2) + pad;
      reach2 = reach * reach;
    }
  };
  if (hint_ok(hint)) offer(hint);
  auto leaf = [&](int b) {
    for (int k = start_[std::size_t(b)]; k < start_[std::size_t(b) + 1]; ++k)
      offer(filed_[std::size_t(k)]);
  };
  search_near(x, reach2, leaf);
  return {std::sqrt(best2), best};
}

// The distance from x to the ground outside the buckets within k of (ci,
// cj), where the segments not filed in them lie; infinity when they cover
// the grid. (x's own bucket may be clamped: x outside the extent.)
double SegmentIndex::outside_ring_m(const GroundXY& x, int ci, int cj, int k) const {
  double d = std::numeric_limits<double>::infinity();
  if (ci - k > 0) d = std::min(d, std::max(0.0, x[0] - (x0_m_ + (ci - k) * bucket_m_)));
  if (ci + k < nx_ - 1) d = std::min(d, std::max(0.0, x0_m_ + (ci + k + 1) * bucket_m_ - x[0]));
  if (cj - k > 0) d = std::min(d, std::max(0.0, x[1] - (y0_m_ + (cj - k) * bucket_m_)));
  if (cj + k < ny_ - 1) d = std::min(d, std::max(0.0, y0_m_ + (cj + k + 1) * bucket_m_ - x[1]));
  return d;
}

}  // namespace nadir
