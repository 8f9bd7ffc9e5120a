// A cable's 3D model: the straight vertical projection and the parabolic
// height fitted to its own points, robust to stray points, and carried
// across the ground and into another frame.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "engine/analysis/cable_line.h"

namespace nadir {
namespace {

// Points along a cable through (0.2, -0.1) at 30 deg, 2 m of it seen,
// hanging 0.9 m + 0.05 s^2 above the ground, 5 mm of scatter, and every
// tenth point a stray 0.1-0.3 m off.
std::vector<CablePoint> hanging_cable(std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, 0.005);
  std::uniform_real_distribution<double> stray(0.1, 0.3);
  const double dx = std::cos(M_PI / 6), dy = std::sin(M_PI / 6);
  std::vector<CablePoint> p;
  for (int i = 0; i < 400; ++i) {
    const double s = -1.0 + 2.0 * i / 399;
    double off = noise(rng);
    if (i % 10 == 5) off += stray(rng);
    p.push_back(
        {0.2 + s * dx - off * dy, -0.1 + s * dy + off * dx, 0.9 + 0.05 * s * s + noise(rng)});
  }
  return p;
}

TEST(CableLine, RecoversTheLineAndTheHeightOfAHangingCable) {
  const CableLine l = fit_cable_line(hanging_cable(1));
  ASSERT_TRUE(l.fitted);
  const double angle_deg = std::atan2(l.dir_y, l.dir_x) * 180 / M_PI;
  EXPECT_NEAR(std::fmod(angle_deg + 360, 180), 30, 0.3);
  // (0.2, -0.1) lies on the line.
  EXPECT_NEAR(-(0.2 - l.x0_m) * l.dir_y + (-0.1 - l.y0_m) * l.dir_x, 0, 0.002);
  EXPECT_NEAR(l.length_m(), 2.0, 0.05);
  EXPECT_LT(l.rms_m, 0.01) << "the strays are trimmed";
  EXPECT_GE(l.points, 340);
  EXPECT_LE(l.points, 370);
  EXPECT_NEAR(l.min_height_m(), 0.9, 0.01);
  EXPECT_NEAR(l.height_at_m(l.s_max_m), 0.95, 0.01);
  EXPECT_NEAR(l.sag_m, 0.05, 0.01);
  EXPECT_NEAR(l.height_at_m(l.s_max_m + 5), l.height_at_m(l.s_max_m), 1e-12)
      << "held at the span's end beyond it";
}

TEST(CableLine, AShortSpanHasAStraightHeightAndTooFewPointsNoLine) {
  std::vector<CablePoint> p;
  for (int i = 0; i < 40; ++i) p.push_back({0.0, 0.003 * i, 0.7 + 0.001 * (i % 3)});
  const CableLine l = fit_cable_line(p);
  ASSERT_TRUE(l.fitted);
  EXPECT_DOUBLE_EQ(l.a, 0.0) << "0.12 m: no curvature";
  EXPECT_NEAR(l.min_height_m(), 0.701, 0.002);
  EXPECT_FALSE(fit_cable_line({p.begin(), p.begin() + 10}).fitted);
  EXPECT_FALSE(fit_cable_line({}).fitted);
}

TEST(CableLine, IsSampledAcrossTheWholeBoxAtItsHeight) {
  const CableLine l = fit_cable_line(hanging_cable(2));
  const GroundBox box{-2, 2, -1.5, 1.5};
  const std::vector<GroundPoint> g = sample_cable_line(l, box, 0.02);
  ASSERT_GT(g.size(), 150u);
  double s_lo = 1e9, s_hi = -1e9;
  for (const GroundPoint& p : g) {
    EXPECT_GE(p.x_m, box.x_min_m - 1e-9);
    EXPECT_LE(p.x_m, box.x_max_m + 1e-9);
    EXPECT_GE(p.y_m, box.y_min_m - 1e-9);
    EXPECT_LE(p.y_m, box.y_max_m + 1e-9);
    const double s = (p.x_m - l.x0_m) * l.dir_x + (p.y_m - l.y0_m) * l.dir_y;
    s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
    EXPECT_NEAR(p.height_m, l.height_at_m(s), 1e-12);
  }
  EXPECT_LT(s_lo, l.s_min_m - 0.5) << "beyond the seen span";
  EXPECT_GT(s_hi, l.s_max_m + 0.5);
  for (std::size_t k = 1; k < g.size(); ++k)
    EXPECT_LE(std::hypot(g[k].x_m - g[k - 1].x_m, g[k].y_m - g[k - 1].y_m), 0.02 + 1e-9);
  EXPECT_TRUE(sample_cable_line(l, {5, 6, 5, 6}, 0.02).empty()) << "the line misses the box";
  EXPECT_TRUE(sample_cable_line(l, {1, -1, 1, -1}, 0.02).empty()) << "an empty box";
}

TEST(CableLine, MovesIntoAnotherFrameAsARigidBody) {
  const CableLine l = fit_cable_line(hanging_cable(3));
  LevelTransform t;  // a quarter turn and a shift
  t.r00 = 0, t.r01 = -1, t.r10 = 1, t.r11 = 0, t.tx_m = 0.5, t.ty_m = -0.25;
  const CableLine m = transformed(l, t);
  EXPECT_NEAR(m.x0_m, -l.y0_m + 0.5, 1e-12);
  EXPECT_NEAR(m.y0_m, l.x0_m - 0.25, 1e-12);
  EXPECT_NEAR(m.dir_x, -l.dir_y, 1e-12);
  EXPECT_NEAR(m.dir_y, l.dir_x, 1e-12);
  EXPECT_DOUBLE_EQ(m.min_height_m(), l.min_height_m());
}

TEST(CableLine, TwoFitsOfOneCableAreTheSameCableAndAParallelOneIsNot) {
  const CableLine a = fit_cable_line(hanging_cable(4)), b = fit_cable_line(hanging_cable(5));
  EXPECT_TRUE(same_cable(a, b));
  LevelTransform shift;  // 0.3 m across the cable
  shift.tx_m = -0.3 * a.dir_y, shift.ty_m = 0.3 * a.dir_x;
  EXPECT_FALSE(same_cable(a, transformed(b, shift)));
  LevelTransform turn;  // 20 deg about the cable's middle
  const double c = std::cos(20 * M_PI / 180), s = std::sin(20 * M_PI / 180);
  turn.r00 = c, turn.r01 = -s, turn.r10 = s, turn.r11 = c;
  turn.tx_m = a.x0_m - (c * a.x0_m - s * a.y0_m), turn.ty_m = a.y0_m - (s * a.x0_m + c * a.y0_m);
  EXPECT_FALSE(same_cable(a, transformed(b, turn)));
  CableLine lower = b;
  lower.c -= 0.3;
  EXPECT_FALSE(same_cable(a, lower)) << "0.3 m lower: another cable above the same line";
  EXPECT_FALSE(same_cable(a, CableLine{}));
}

}  // namespace
}  // namespace nadir
