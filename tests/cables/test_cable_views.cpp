// Cross-view cable comparison: matches modulo 180 deg after the expected
// rotation, one-to-one, and hidden cables on either side.
#include <gtest/gtest.h>

#include <limits>
#include <vector>

#include "engine/cables/cable_views.h"

namespace nadir {
namespace {

std::vector<Cable> cables(std::initializer_list<double> orientations_deg) {
  std::vector<Cable> out;
  for (double o : orientations_deg) {
    Cable c;
    c.orientation_deg = o;
    out.push_back(c);
  }
  return out;
}

TEST(CableViews, ExactMatches) {
  const CableViewComparison r =
      compare_cable_views(cables({30, 100}), cables({145, 75}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_TRUE(r.hidden.empty());
  for (const CableMatch& m : r.matches) {
    EXPECT_NEAR(m.orientation_error_deg, 0, 1e-9);
    EXPECT_EQ(m.second_index, m.first_index == 0 ? 1 : 0);
  }
}

TEST(CableViews, WrapsModulo180) {
  // 170 + 45 = 215 = 35 (mod 180).
  CableViewComparison r = compare_cable_views(cables({170}), cables({35}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_NEAR(r.matches[0].orientation_error_deg, 0, 1e-9);
  // 130 + 45 = 175, 7 deg from 2 across the wrap.
  r = compare_cable_views(cables({130}), cables({2}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_NEAR(r.matches[0].orientation_error_deg, 7, 1e-9);
}

TEST(CableViews, CableMissingInSecondView) {
  const CableViewComparison r =
      compare_cable_views(cables({10, 80}), cables({56}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].first_index, 0);
  EXPECT_NEAR(r.matches[0].orientation_error_deg, 1, 1e-9);
  ASSERT_EQ(r.hidden.size(), 1u);
  EXPECT_EQ(r.hidden[0].view, 1);
  EXPECT_EQ(r.hidden[0].cable_index, 1);
  EXPECT_DOUBLE_EQ(r.hidden[0].orientation_deg, 80);
  EXPECT_NEAR(r.hidden[0].expected_orientation_deg, 125, 1e-9);
}

TEST(CableViews, CableMissingInFirstView) {
  // The baseline-parallel cable appears only after the rotation.
  const CableViewComparison r =
      compare_cable_views(cables({90}), cables({135, 40}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 1u);
  EXPECT_EQ(r.matches[0].second_index, 0);
  ASSERT_EQ(r.hidden.size(), 1u);
  EXPECT_EQ(r.hidden[0].view, 2);
  EXPECT_EQ(r.hidden[0].cable_index, 1);
  EXPECT_NEAR(r.hidden[0].expected_orientation_deg, 175, 1e-9);  // 40 - 45 mod 180
}

TEST(CableViews, ToleranceIsInclusive) {
  CableMatchParams p;  // 45 +- 20
  EXPECT_EQ(compare_cable_views(cables({10}), cables({75}), p).matches.size(), 1u);
  EXPECT_EQ(compare_cable_views(cables({10}), cables({35}), p).matches.size(), 1u);
  EXPECT_EQ(compare_cable_views(cables({10}), cables({75.5}), p).matches.size(), 0u);
  EXPECT_EQ(compare_cable_views(cables({10}), cables({34.5}), p).matches.size(), 0u);
  // Just past the tolerance across the wrap: 170 + 45 = 35, 14.5 is 20.5 off.
  const CableViewComparison r = compare_cable_views(cables({170}), cables({14.5}), p);
  EXPECT_TRUE(r.matches.empty());
  EXPECT_EQ(r.hidden.size(), 2u);
  p.tolerance_deg = 5;
  EXPECT_EQ(compare_cable_views(cables({10}), cables({61}), p).matches.size(), 0u);
}

TEST(CableViews, NegativeRotation) {
  CableMatchParams p;
  p.expected_rotation_deg = -45;
  const CableViewComparison r = compare_cable_views(cables({20, 100}), cables({155, 57}), p);
  ASSERT_EQ(r.matches.size(), 2u);
  EXPECT_TRUE(r.hidden.empty());
  const CableViewComparison miss = compare_cable_views(cables({20}), cables({}), p);
  ASSERT_EQ(miss.hidden.size(), 1u);
  EXPECT_NEAR(miss.hidden[0].expected_orientation_deg, 155, 1e-9);
}

TEST(CableViews, OneToOneBySmallestError) {
  // Both first-view cables could match 60; the closer one (15 -> 60, 0 off)
  // takes it, and 25 -> 70 takes the other.
  const CableViewComparison r =
      compare_cable_views(cables({25, 15}), cables({60, 72}), CableMatchParams{});
  ASSERT_EQ(r.matches.size(), 2u);
  for (const CableMatch& m : r.matches) {
    EXPECT_EQ(m.second_index, m.first_index == 1 ? 0 : 1);
  }
  // Two cables in view 1, one in view 2: only one may claim it.
  const CableViewComparison s =
      compare_cable_views(cables({25, 15}), cables({62}), CableMatchParams{});
  ASSERT_EQ(s.matches.size(), 1u);
  EXPECT_EQ(s.matches[0].first_index, 1);  // 15 + 45 = 60 is 2 off, 25 + 45 = 70 is 8 off
  ASSERT_EQ(s.hidden.size(), 1u);
}

TEST(CableViews, EmptyAndBadInput) {
  EXPECT_TRUE(compare_cable_views({}, {}, CableMatchParams{}).matches.empty());
  const CableViewComparison r = compare_cable_views(
      cables({std::numeric_limits<double>::quiet_NaN()}), cables({45}), CableMatchParams{});
  EXPECT_TRUE(r.matches.empty());
  EXPECT_EQ(r.hidden.size(), 2u);
}

// Four cables a view (issue 11): smallest error first would pair 30 with 21
// (9 deg) and leave 10 and 45 hidden; the assignment that matches both is
// taken (10-21: 11 deg, 30-45: 15 deg).
TEST(CableViews, MostMatchesBeforeSmallestError) {
  CableMatchParams p;
  p.expected_rotation_deg = 0;
  p.tolerance_deg = 20;
  const CableViewComparison r =
      compare_cable_views(cables({10, 30, 90, 130}), cables({21, 45, 92, 128}), p);
  EXPECT_EQ(r.matches.size(), 4u);
  EXPECT_TRUE(r.hidden.empty());
  for (const CableMatch& m : r.matches) {
    if (m.first_index == 0) {
      EXPECT_EQ(m.second_index, 0);
    }
    if (m.first_index == 1) {
      EXPECT_EQ(m.second_index, 1);
    }
  }
  for (std::size_t k = 1; k < r.matches.size(); ++k)
    EXPECT_LE(r.matches[k - 1].orientation_error_deg, r.matches[k].orientation_error_deg);
}

}  // namespace
}  // namespace nadir
