// The coverage plan: which cable orientations every view is blind to, and
// the yaw of the extra capture that sees them (wrap-around at 0/180 included).
#include <gtest/gtest.h>

#include "engine/common/angles.h"
#include "mission/coverage_plan.h"
#include "mission/mission_events.h"

namespace nadir {
namespace {

// Whether a view at `yaw_deg` with a cone of `cone_deg` sees `orientation_deg`.
bool sees(double yaw_deg, double cone_deg, double orientation_deg) {
  const double d = std::abs(wrap_heading_deg(2 * (orientation_deg - yaw_deg))) / 2;
  return d >= cone_deg;
}

TEST(CoveragePlanTest, TheDefaultTurnCoversEveryOrientation) {
  const CoveragePlan p = plan_coverage({10, 55}, 5);
  EXPECT_TRUE(p.uncovered.empty());
  EXPECT_FALSE(p.extra_yaw_deg);
}

TEST(CoveragePlanTest, ATurnOfExactlyTwoConesLeavesNothing) {
  EXPECT_TRUE(plan_coverage({0, 10}, 5).uncovered.empty());
  EXPECT_FALSE(plan_coverage({0, 9.5}, 5).uncovered.empty());
}

TEST(CoveragePlanTest, AShortTurnLeavesTheOverlapOfBothCones) {
  const CoveragePlan p = plan_coverage({40, 43}, 5);
  ASSERT_EQ(p.uncovered.size(), 1u);
  EXPECT_NEAR(p.uncovered[0].from_deg, 38, 1e-9);
  EXPECT_NEAR(p.uncovered[0].to_deg, 45, 1e-9);
  ASSERT_TRUE(p.extra_yaw_deg);
  EXPECT_NEAR(*p.extra_yaw_deg, 131.5, 1e-9) << "square to the middle of the gap, 41.5 deg";
  EXPECT_TRUE(p.uncovered_after_extra.empty());
  EXPECT_EQ(describe_orientations(p.uncovered), "38.0-45.0 deg");
}

TEST(CoveragePlanTest, NoTurnAtAllLeavesTheWholeCone) {
  const CoveragePlan p = plan_coverage({20, 20}, 5);
  EXPECT_NEAR(p.uncovered_width_deg(), 10, 1e-9);
  ASSERT_TRUE(p.extra_yaw_deg);
  EXPECT_NEAR(*p.extra_yaw_deg, 110, 1e-9);
}

TEST(CoveragePlanTest, AGapAcrossZeroIsTwoPiecesAndOneCentre) {
  // Yaws 178 and 181 (= 1 mod 180): blind 173-183 and 176-186 share 176-183,
  // that is 176-180 and 0-3.
  const CoveragePlan p = plan_coverage({178, -179}, 5);
  ASSERT_EQ(p.uncovered.size(), 2u);
  EXPECT_NEAR(p.uncovered[0].from_deg, 0, 1e-9);
  EXPECT_NEAR(p.uncovered[0].to_deg, 3, 1e-9);
  EXPECT_NEAR(p.uncovered[1].from_deg, 176, 1e-9);
  EXPECT_NEAR(p.uncovered[1].to_deg, 180, 1e-9);
  ASSERT_TRUE(p.extra_yaw_deg);
  // The gap's middle is 179.5: the extra view looks square to it, at 89.5
  // or -90.5; -90.5 is the nearer turn from -179.
  EXPECT_NEAR(*p.extra_yaw_deg, -90.5, 1e-9);
  EXPECT_TRUE(p.uncovered_after_extra.empty());
  EXPECT_EQ(describe_orientations(p.uncovered), "0.0-3.0 and 176.0-180.0 deg");
}

TEST(CoveragePlanTest, AYawChangeNear180IsNoTurnForTheBaseline) {
  // Turning 178 deg puts the baseline back 2 deg from where it was.
  const CoveragePlan p = plan_coverage({0, 178}, 5);
  EXPECT_NEAR(p.uncovered_width_deg(), 8, 1e-9);
  // 180 deg exactly: the same baseline, the same blind cone.
  EXPECT_NEAR(plan_coverage({30, 210}, 5).uncovered_width_deg(), 10, 1e-9);
  // 170 deg: a 10 deg turn of the baseline, just enough.
  EXPECT_TRUE(plan_coverage({30, -160}, 5).uncovered.empty());
}

TEST(CoveragePlanTest, TheExtraYawSeesEveryUncoveredOrientation) {
  for (double yaw1 = -180; yaw1 < 180; yaw1 += 7.3)
    for (double turn : {0.0, 1.0, 3.0, 6.5, 9.9, 175.0, 179.0, -4.0}) {
      const double yaw2 = wrap_heading_deg(yaw1 + turn);
      const CoveragePlan p = plan_coverage({yaw1, yaw2}, 5);
      ASSERT_TRUE(p.extra_yaw_deg) << yaw1 << " " << turn;
      EXPECT_TRUE(p.uncovered_after_extra.empty());
      for (const OrientationInterval& i : p.uncovered)
        for (double o = i.from_deg + 0.01; o < i.to_deg - 0.01; o += 0.25) {  // not the edges
          EXPECT_FALSE(sees(yaw1, 5, o) || sees(yaw2, 5, o)) << o;
          EXPECT_TRUE(sees(*p.extra_yaw_deg, 5, o)) << yaw1 << " " << turn << " " << o;
        }
      EXPECT_LE(std::abs(wrap_heading_deg(*p.extra_yaw_deg - yaw2)), 90 + 1e-9)
          << "the shorter of the two turns";
    }
}

TEST(CoveragePlanTest, ANoViewOrAnAllBlindConeLeavesEverything) {
  EXPECT_NEAR(plan_coverage({}, 5).uncovered_width_deg(), 180, 1e-9);
  const CoveragePlan p = plan_coverage({0, 45}, 90);
  EXPECT_NEAR(p.uncovered_width_deg(), 180, 1e-9);
  ASSERT_EQ(p.uncovered_after_extra.size(), 1u);
  EXPECT_NEAR(p.uncovered_after_extra[0].width_deg(), 180, 1e-9);
}

TEST(CoveragePlannedEvent, RoundTripsThroughTheArchivesJson) {
  MissionEvent e;
  e.state = MissionState::Capture2;
  e.text = "Orientations 38.0-45.0 deg seen by no capture";
  e.what = ev::CoveragePlanned{{40, 43}, 5, {{0, 3}, {176, 180}}, 131.5};
  const auto back = decode_event(encode_event(e));
  ASSERT_TRUE(back.ok()) << back.error().message;
  const auto* p = std::get_if<ev::CoveragePlanned>(&back->what);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->capture_yaws_deg, (std::vector<double>{40, 43}));
  EXPECT_EQ(p->blind_half_width_deg, 5);
  ASSERT_EQ(p->uncovered_deg.size(), 2u);
  EXPECT_EQ(p->uncovered_deg[1], (std::pair<double, double>{176, 180}));
  EXPECT_EQ(p->extra_yaw_deg, 131.5);
  EXPECT_EQ(encode_event(e).kind, "coverage_planned");
}

}  // namespace
}  // namespace nadir
