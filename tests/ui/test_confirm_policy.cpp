// What the console asks before risky actions: holds for lowering and
// finishing, Finish's warnings, the override's review, blank reasons, quit.
#include <gtest/gtest.h>

#include "ui/confirm_policy.h"

namespace nadir::ui {
namespace {

TrackSampleRecord sample(double t_s, bool detected) {
  TrackSampleRecord s;
  s.t_s = t_s;
  s.detected = detected;
  return s;
}

TEST(ConfirmPolicy, LoweringAndFinishingNeedAHold) {
  MissionModel m;
  for (MissionState s : {MissionState::Idle, MissionState::Capture1, MissionState::Rotate,
                         MissionState::Capture2, MissionState::Lower, MissionState::Done}) {
    m.state = s;
    EXPECT_FALSE(primary_needs_hold(m)) << mission_state_name(s);
  }
  m.state = MissionState::ChooseSite;
  EXPECT_TRUE(primary_needs_hold(m));
  m.state = MissionState::Track;
  EXPECT_TRUE(primary_needs_hold(m));
}

TEST(ConfirmPolicy, FinishWarnsWithoutATagAndWithWarningsOpen) {
  MissionModel m;
  m.state = MissionState::Track;
  ASSERT_EQ(finish_warnings(m).size(), 1u);  // no sample yet
  EXPECT_NE(finish_warnings(m)[0].find("not acquired"), std::string::npos);
  m.track.push_back(sample(1, true));
  EXPECT_TRUE(finish_warnings(m).empty());
  m.track.push_back(sample(2, false));
  EXPECT_EQ(finish_warnings(m).size(), 1u);
  m.robot_lost = true;
  m.robot_lost_since_s = 1;
  ASSERT_EQ(finish_warnings(m).size(), 1u);
  EXPECT_NE(finish_warnings(m)[0].find("ROBOT LOST"), std::string::npos);
  m.alarms.raise("a", AlarmSeverity::Warning, "unsafe", 2);
  m.alarms.raise("b", AlarmSeverity::Warning, "unsafe too", 2);
  m.alarms.raise("c", AlarmSeverity::Caution, "only a caution", 2);
  ASSERT_EQ(finish_warnings(m).size(), 2u);
  EXPECT_EQ(finish_warnings(m)[1], "2 warnings open");
  m.alarms.acknowledge(1, "ana", 3);
  EXPECT_EQ(finish_warnings(m)[1], "1 warning open");
}

TEST(ConfirmPolicy, OverrideReviewListsCautionsAndMissingData) {
  MissionModel m;
  m.state = MissionState::ChooseSite;
  m.alarms.raise("near", AlarmSeverity::Caution, "near a cable", 1);
  m.alarms.raise("hidden", AlarmSeverity::Warning, "hidden cable", 1, true);
  m.alarms.raise("old", AlarmSeverity::Advisory, "acknowledged", 1);
  m.alarms.acknowledge(3, "ana", 2);
  const OverrideReview r = override_review(m);
  EXPECT_FALSE(r.blocking.empty());  // no captures, no site, the blocking alarm
  ASSERT_EQ(r.cautions.size(), 1u);
  EXPECT_EQ(r.cautions[0], "near a cable");
  // Neither view analysed, no telemetry.
  EXPECT_EQ(r.missing.size(), 3u);
}

TEST(ConfirmPolicy, BlankReasons) {
  EXPECT_TRUE(is_blank(""));
  EXPECT_TRUE(is_blank("   "));
  EXPECT_TRUE(is_blank(" \t\n "));
  EXPECT_FALSE(is_blank(" wind "));
}

TEST(ConfirmPolicy, QuitAsksOnlyDuringALiveMission) {
  MissionModel m;
  EXPECT_FALSE(quit_needs_confirmation(m, true));  // Idle: nothing started
  m.state = MissionState::Track;
  EXPECT_TRUE(quit_needs_confirmation(m, true));
  EXPECT_FALSE(quit_needs_confirmation(m, false));  // a replay
  m.state = MissionState::Done;
  EXPECT_FALSE(quit_needs_confirmation(m, true));
  m.state = MissionState::Aborted;
  EXPECT_FALSE(quit_needs_confirmation(m, true));
}

}  // namespace
}  // namespace nadir::ui
