// The essential pattern of the thesis' cable experiment, from the real stereo
// matcher on rendered scenes: a cable parallel to the baseline is missed in
// view one and found after the rotation; a crossing one is found in both; a
// scene without cables or with a cable on the ground reports none.
#include <gtest/gtest.h>

#include "engine/experiments/cable_experiment.h"

namespace nadir {
namespace {

CableCaseResult run(const CableCase& c) { return run_cable_case(c, CableExperimentOptions{}); }

TEST(CableExperiment, BaselineParallelCableIsMissedThenFoundAfterTheRotation) {
  const CableCaseResult r = run({"0_H1", {{0, 1.09}}});
  ASSERT_EQ(r.cables.size(), 1u);
  EXPECT_FALSE(r.cables[0].found_view1) << "stereo cannot match a cable along the baseline";
  EXPECT_TRUE(r.cables[0].found_view2);
  EXPECT_TRUE(r.cables[0].hidden_warning) << "the mission warns of the hidden cable";
  EXPECT_FALSE(r.any_missed());
}

TEST(CableExperiment, PerpendicularCableIsFoundInBothViews) {
  const CableCaseResult r = run({"90_H2", {{89, 0.74}}});
  EXPECT_TRUE(r.cables[0].found_view1);
  EXPECT_TRUE(r.cables[0].found_view2);
  EXPECT_FALSE(r.cables[0].hidden_warning);
  EXPECT_EQ(r.false_cables_view1 + r.false_cables_view2, 0);
}

// Table 3.2's Cross_45_1: of two crossing cables, the one along the baseline
// is hidden in view one while the other is found; the rotation reveals it.
TEST(CableExperiment, CrossingCablesBaselineOneHiddenUntilTheRotation) {
  const CableCaseResult r = run({"Cross_45_1", {{179, 1.09}, {50, 0.74}}});
  ASSERT_EQ(r.cables.size(), 2u);
  EXPECT_FALSE(r.cables[0].found_view1);
  EXPECT_TRUE(r.cables[0].found_view2);
  EXPECT_TRUE(r.cables[0].hidden_warning);
  EXPECT_TRUE(r.cables[1].found_view1);
  EXPECT_FALSE(r.any_missed());
  EXPECT_EQ(r.false_cables_view1 + r.false_cables_view2, 0);
}

TEST(CableExperiment, NoCableAndAGroundCableReportNothing) {
  const CableCaseResult none = run({"none", {}});
  EXPECT_EQ(none.false_cables_view1 + none.false_cables_view2, 0);
  EXPECT_GT(none.stereo_density_view1, 0.6);
  const CableCaseResult ground = run({"ground", {{90, 0, true}}});
  EXPECT_EQ(ground.false_cables_view1 + ground.false_cables_view2, 0)
      << "a cable lying on the ground is not an elevated cable";
}

TEST(CableExperiment, ThesisCasesAreTwentyWithFourCrossings) {
  const auto& cases = thesis_cable_cases();
  ASSERT_EQ(cases.size(), 20u);
  int crossings = 0;
  for (const CableCase& c : cases) crossings += c.cables.size() == 2;
  EXPECT_EQ(crossings, 4);
}

}  // namespace
}  // namespace nadir
