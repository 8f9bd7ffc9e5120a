// The segment index answers exactly what a loop over every segment answers:
// nearest distances (with any hint), a point's hypot as the distance, and
// the segments within a radius, on random sets of segments and points.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "engine/terrain/segment_index.h"

namespace nadir {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Short segments like cell edges, long ones across the set, points, all
// clustered or spread: the shapes the index must not care about.
std::vector<GroundSegment> random_segments(std::mt19937& rng, int n, double length_m,
                                           double points_share) {
  std::uniform_real_distribution<double> u(-0.7, 0.7), unit(0, 1), angle(0, 2 * M_PI);
  std::vector<GroundSegment> s;
  for (int k = 0; k < n; ++k) {
    const double x = u(rng), y = 0.75 * u(rng);
    const double len = unit(rng) < points_share ? 0 : length_m * unit(rng), a = angle(rng);
    s.push_back({{x, y}, {x + len * std::cos(a), y + len * std::sin(a)}});
  }
  return s;
}

std::vector<GroundXY> random_queries(std::mt19937& rng, const std::vector<GroundSegment>& s,
                                     int n) {
  std::uniform_real_distribution<double> near(-0.8, 0.8), far(-100, 100), unit(0, 1);
  std::vector<GroundXY> q;
  for (int k = 0; k < n; ++k) {
    const double pick = unit(rng);
    if (pick < 0.1 && !s.empty())  // on an endpoint: distance 0
      q.push_back(s[std::size_t(k) % s.size()].p);
    else if (pick < 0.3)  // far outside the segments' box
      q.push_back({far(rng), far(rng)});
    else
      q.push_back({near(rng), near(rng)});
  }
  return q;
}

double brute_nearest2_m2(const GroundXY& x, const std::vector<GroundSegment>& s) {
  double d2 = kInf;
  for (const GroundSegment& seg : s) d2 = std::min(d2, distance2_to_segment_m2(x, seg));
  return d2;
}

struct Shape {
  int n;
  double length_m, points_share;
};
constexpr Shape kShapes[] = {
    {1, 0.01, 0}, {40, 0.02, 0},    {500, 0.01, 0},     {500, 0.6, 0},
    {300, 0, 1},  {800, 0.05, 0.5}, {2000, 0.008, 0.1},
};

TEST(SegmentIndex, NearestIsTheLoopOverAllSegments) {
  std::mt19937 rng(7);
  for (const Shape& shape : kShapes) {
    const std::vector<GroundSegment> s =
        random_segments(rng, shape.n, shape.length_m, shape.points_share);
    const SegmentIndex index(s);
    int hint = -1;
    for (const GroundXY& x : random_queries(rng, s, 400)) {
      const double d2 = brute_nearest2_m2(x, s);
      const SegmentIndex::Nearest near = index.nearest(x, hint);
      ASSERT_EQ(near.distance_m, std::sqrt(d2))
          << shape.n << " segments at " << x[0] << ", " << x[1];
      ASSERT_GE(near.segment, 0);
      EXPECT_EQ(distance2_to_segment_m2(x, s[std::size_t(near.segment)]), d2);
      // Without a hint, with the last one (often far) and a wild one: the same.
      EXPECT_EQ(index.nearest(x).distance_m, near.distance_m);
      EXPECT_EQ(index.nearest(x, shape.n + 5).distance_m, near.distance_m);
      hint = near.segment;
    }
  }
}

TEST(SegmentIndex, LeastByHypotIsTheLoopOverAllPoints) {
  std::mt19937 rng(11);
  for (int n : {1, 7, 300, 3000}) {
    const std::vector<GroundSegment> s = random_segments(rng, n, 0, 1);
    const SegmentIndex index(s);
    int hint = -1;
    for (const GroundXY& x : random_queries(rng, s, 300)) {
      const auto hypot_m = [&](int i) {
        return std::hypot(x[0] - s[std::size_t(i)].p[0], x[1] - s[std::size_t(i)].p[1]);
      };
      double brute = kInf;
      for (int i = 0; i < n; ++i) brute = std::min(brute, hypot_m(i));
      const SegmentIndex::Nearest near = index.least(x, hypot_m, hint);
      ASSERT_EQ(near.distance_m, brute) << n << " points at " << x[0] << ", " << x[1];
      EXPECT_EQ(hypot_m(near.segment), brute);
      hint = near.segment;
    }
  }
}

TEST(SegmentIndex, VisitWithinIsTheLoopOverAllSegments) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> radius(0, 0.3);
  for (const Shape& shape : kShapes) {
    const std::vector<GroundSegment> s =
        random_segments(rng, shape.n, shape.length_m, shape.points_share);
    const SegmentIndex index(s);
    int k = 0;
    for (const GroundXY& x : random_queries(rng, s, 300)) {
      // Radii from nothing to everything, and exactly a segment's distance.
      const double nearest_m = std::sqrt(brute_nearest2_m2(x, s));
      const double r = k % 5 == 0 ? 0 : k % 5 == 1 ? nearest_m : k % 5 == 2 ? kInf : radius(rng);
      ++k;
      std::vector<int> brute, visited;
      for (int i = 0; i < shape.n; ++i)
        if (distance2_to_segment_m2(x, s[std::size_t(i)]) <= r * r) brute.push_back(i);
      index.visit_within(x, r, [&](int i) { visited.push_back(i); });
      std::sort(visited.begin(), visited.end());
      ASSERT_EQ(visited, brute) << shape.n << " segments, radius " << r;  // each once
    }
  }
}

TEST(SegmentIndex, EmptyOrNotFiniteFindsNothing) {
  const GroundXY x{0.1, 0.2};
  for (const std::vector<GroundSegment>& s :
       {std::vector<GroundSegment>{},
        std::vector<GroundSegment>{{{NAN, 0}, {0, 0}}, {{0, 0}, {kInf, 1}}}}) {
    const SegmentIndex index(s);
    EXPECT_EQ(index.nearest(x).distance_m, kInf);
    EXPECT_EQ(index.nearest(x).segment, -1);
    EXPECT_EQ(index.least(x, [](int) { return 0.0; }).distance_m, kInf);
    int visits = 0;
    index.visit_within(x, kInf, [&](int) { ++visits; });
    EXPECT_EQ(visits, 0);
    // A loop over them finds nothing either: their distance is never a number.
    EXPECT_EQ(std::sqrt(brute_nearest2_m2(x, s)), kInf);
  }
  // Among finite ones, a segment with a NaN changes nothing.
  const std::vector<GroundSegment> mixed{{{0.5, 0.5}, {0.6, 0.5}}, {{NAN, 0.2}, {0.1, 0.2}}};
  EXPECT_EQ(SegmentIndex(mixed).nearest(x).distance_m, std::sqrt(brute_nearest2_m2(x, mixed)));
  EXPECT_EQ(SegmentIndex(mixed).nearest(x).segment, 0);
}

// All at one spot, or on one line: a bucket grid of no width.
TEST(SegmentIndex, DegenerateExtents) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<GroundSegment> spot(50, GroundSegment{{0.3, -0.2}, {0.3, -0.2}}), line;
  for (int k = 0; k < 200; ++k) {
    const double a = u(rng), b = u(rng);
    line.push_back({{a, 0.25}, {b, 0.25}});
  }
  for (const std::vector<GroundSegment>* s : {&spot, &line}) {
    const SegmentIndex index(*s);
    for (const GroundXY& x : random_queries(rng, *s, 200))
      ASSERT_EQ(index.nearest(x).distance_m, std::sqrt(brute_nearest2_m2(x, *s)));
  }
}

}  // namespace
}  // namespace nadir
