// The mission state machine driven through its interfaces with a stepped
// clock: every transition and guard, the hidden-cable acknowledgement,
// overrides, aborts from each state, timeouts, device loss and resume.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "mission/alarm_keys.h"
#include "mission/cross_view_site.h"
#include "mission/fused_capture.h"
#include "mission/memory_store.h"
#include "mission/mission.h"
#include "mission/step_guidance.h"
#include "tests/mission/fake_devices.h"

namespace nadir {
namespace {

class MissionTest : public ::testing::Test {
 protected:
  void SetUp() override { make_mission(); }

  void make_mission(MissionConfig config = {}) {
    config.operator_name = "ann";
    mission = std::make_unique<Mission>(MissionDevices{&vehicle, &stereo, &tracker}, store, clock,
                                        config, /*synchronous_work=*/true);
    MissionInfo info;
    info.name = "test";
    info.operator_name = "ann";
    info.scene = "fake";
    ASSERT_TRUE(mission->open(info).ok());
  }

  // Steps the clock until `done` or the time limit; true if done.
  bool run_until(const std::function<bool()>& done, double limit_s = 120) {
    for (double t = 0; t < limit_s; t += 0.1) {
      if (done()) return true;
      clock.advance(0.1);
      mission->update();
    }
    return done();
  }
  bool run_until_state(MissionState s, double limit_s = 120) {
    return run_until([&] { return mission->model().state == s; }, limit_s);
  }
  MissionState state() const { return mission->model().state; }
  std::vector<std::string> transitions() const {
    std::vector<std::string> to;
    for (const EventRecord& e : store.mission(mission->mission_id()).events)
      if (e.kind == "state_changed") to.push_back(nlohmann::json::parse(e.data_json)["to"]);
    return to;
  }
  void reach_choose_site() {
    ASSERT_TRUE(mission->start());
    ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
  }

  ManualClock clock;
  testing::FakeVehicle vehicle;
  testing::FakeStereoSource stereo;
  testing::FakeTrackSource tracker;
  MemoryMissionStore store;
  std::unique_ptr<Mission> mission;
};

TEST_F(MissionTest, FullMissionVisitsEveryStateInOrder) {
  stereo.has_cable = false;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
  EXPECT_TRUE(mission->model().site.row >= 0) << "the recommended site is preselected";
  EXPECT_TRUE(step_guidance(mission->model()).primary_enabled);
  ASSERT_TRUE(mission->confirm());
  ASSERT_TRUE(run_until_state(MissionState::Track));
  ASSERT_TRUE(run_until([&] { return mission->model().track.size() >= 5; }));
  ASSERT_TRUE(mission->confirm());
  EXPECT_EQ(state(), MissionState::Done);
  EXPECT_EQ(transitions(), (std::vector<std::string>{"Capture1", "Rotate", "Capture2", "ChooseSite",
                                                     "Lower", "Track", "Done"}));
  const auto& stored = store.mission(mission->mission_id());
  EXPECT_EQ(stored.outcome, "completed");
  EXPECT_EQ(stored.captures.size(), 2u);
  ASSERT_EQ(stored.analyses.size(), 3u) << "both captures' and the fused map's";
  EXPECT_EQ(stored.analyses[2].capture_index, kFusedCaptureIndex);
  EXPECT_GE(stored.track.size(), 5u);
  EXPECT_FALSE(stored.captures[0].left_png.empty());
  EXPECT_FALSE(stored.captures[0].cloud_blob.empty());
}

TEST_F(MissionTest, SettingsChangeParametersOnlyBeforeTheStartAndAreRecorded) {
  AnalysisParams p;
  p.terrain.robot_slope_limit_deg = 12;
  ASSERT_TRUE(mission->set_analysis_params(p));
  EXPECT_DOUBLE_EQ(mission->analysis_params().terrain.robot_slope_limit_deg, 12);
  ASSERT_TRUE(mission->set_operator_name("bob"));
  EXPECT_FALSE(mission->set_operator_name("")) << "a name is required";
  ASSERT_TRUE(mission->start());
  p.terrain.robot_slope_limit_deg = 15;
  EXPECT_FALSE(mission->set_analysis_params(p)) << "both captures are analysed alike";
  EXPECT_DOUBLE_EQ(mission->analysis_params().terrain.robot_slope_limit_deg, 12);
  int decisions = 0;
  for (const EventRecord& e : store.mission(mission->mission_id()).events) {
    const auto d = nlohmann::json::parse(e.data_json);
    decisions +=
        e.kind == "settings_changed" && d["analysis"]["terrain"]["robot_slope_limit_deg"] == 12;
    decisions += e.kind == "operator_changed" && d["to"] == "bob";
  }
  EXPECT_EQ(decisions, 2);
}

TEST_F(MissionTest, RotateUsesTheMeasuredYawChange) {
  stereo.has_cable = false;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::Capture2));
  EXPECT_NEAR(vehicle.state().pose.yaw_deg, 45, 2.0);
  ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
  const double measured = mission->model().capture(2)->capture.pose.yaw_deg -
                          mission->model().capture(1)->capture.pose.yaw_deg;
  EXPECT_NEAR(mission->model().measured_rotation_deg, -measured, 1e-9);
}

TEST_F(MissionTest, HiddenCableBlocksLoweringUntilAcknowledged) {
  reach_choose_site();  // the cable is parallel to the baseline in view 1 only
  const auto open = mission->model().alarms.unacknowledged();
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0]->severity, AlarmSeverity::Warning);
  EXPECT_NE(open[0]->text.find("Hidden cable"), std::string::npos);
  EXPECT_FALSE(mission->accept_site());
  EXPECT_EQ(state(), MissionState::ChooseSite);
  EXPECT_FALSE(step_guidance(mission->model()).primary_enabled);
  ASSERT_TRUE(mission->acknowledge(open[0]->id));
  EXPECT_EQ(mission->model().alarms.find(open[0]->id)->acknowledged_by, "ann");
  EXPECT_TRUE(mission->accept_site());
  EXPECT_EQ(state(), MissionState::Lower);
}

TEST_F(MissionTest, CellOutsideTheLargestRegionNeedsAnOverrideWithAReason) {
  stereo.has_cable = false;
  reach_choose_site();
  const CaptureOutcome* c = mission->model().site_capture();
  // A platform cell: acceptable, but not in the largest region.
  int row = -1, col = -1;
  const auto& t = c->analysis.traversability;
  const int largest = t.regions[std::size_t(t.largest_region)].id;
  for (std::size_t i = 0; i < t.region_of_cell.size() && row < 0; ++i)
    if (c->analysis.grid.cells[i].valid && t.region_of_cell[i] != largest) {
      row = c->analysis.grid.cells[i].row;
      col = c->analysis.grid.cells[i].col;
    }
  ASSERT_GE(row, 0);
  ASSERT_TRUE(mission->choose_cell(row, col));
  EXPECT_FALSE(mission->model().site.inside_largest_region);
  EXPECT_FALSE(mission->accept_site());
  EXPECT_FALSE(mission->override_site("")) << "an override needs a reason";
  ASSERT_TRUE(mission->override_site("sample needed on the pallet"));
  EXPECT_EQ(state(), MissionState::Lower);
  bool recorded = false;
  for (const EventRecord& e : store.mission(mission->mission_id()).events)
    if (e.kind == "site_overridden")
      recorded = e.data_json.find("sample needed on the pallet") != std::string::npos;
  EXPECT_TRUE(recorded);
}

TEST_F(MissionTest, NoChooseSiteCommandsBeforeBothCaptures) {
  EXPECT_FALSE(mission->choose_cell(1, 1));
  EXPECT_FALSE(mission->accept_site());
  ASSERT_TRUE(mission->start());
  EXPECT_FALSE(mission->accept_site());
  EXPECT_FALSE(mission->finish());
}

TEST_F(MissionTest, AbortFromEveryState) {
  const MissionState targets[] = {MissionState::Idle,       MissionState::Capture1,
                                  MissionState::Rotate,     MissionState::Capture2,
                                  MissionState::ChooseSite, MissionState::Lower,
                                  MissionState::Track};
  for (MissionState target : targets) {
    make_mission();
    stereo.has_cable = false;
    vehicle = testing::FakeVehicle{};
    if (target != MissionState::Idle) {
      ASSERT_TRUE(mission->start());
    }
    // Work runs inside update(): stop as soon as the target is entered.
    const bool past_site = target == MissionState::Lower || target == MissionState::Track;
    if (target != MissionState::Idle && target != MissionState::Capture1) {
      ASSERT_TRUE(run_until_state(past_site ? MissionState::ChooseSite : target));
    }
    if (past_site) {
      ASSERT_TRUE(mission->confirm());
    }
    if (target == MissionState::Track) {
      ASSERT_TRUE(run_until_state(MissionState::Track));
    }
    ASSERT_EQ(state(), target);
    ASSERT_TRUE(mission->abort("test")) << mission_state_name(target);
    EXPECT_EQ(state(), MissionState::Aborted);
    EXPECT_EQ(store.mission(mission->mission_id()).outcome, "aborted");
    EXPECT_FALSE(mission->abort("again"));
  }
}

TEST_F(MissionTest, YawTimeoutRaisesACautionAndConfirmRetries) {
  stereo.has_cable = false;
  vehicle.yaw_stuck = true;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::Rotate));
  ASSERT_TRUE(run_until([&] { return !mission->model().alarms.unacknowledged().empty(); }, 30));
  EXPECT_EQ(mission->model().alarms.unacknowledged()[0]->key, "yaw-timeout");
  EXPECT_EQ(state(), MissionState::Rotate);
  vehicle.yaw_stuck = false;
  ASSERT_TRUE(mission->confirm());
  EXPECT_TRUE(run_until_state(MissionState::Capture2, 10));
}

TEST_F(MissionTest, CaptureFailureRaisesAnAlarmAndRetryWorks) {
  stereo.fail_next = true;
  ASSERT_TRUE(mission->start());
  mission->update();
  EXPECT_EQ(state(), MissionState::Capture1);
  ASSERT_EQ(mission->model().alarms.unacknowledged().size(), 1u);
  EXPECT_NE(mission->model().alarms.unacknowledged()[0]->text.find("no frame"), std::string::npos);
  ASSERT_TRUE(mission->confirm());
  mission->update();
  EXPECT_EQ(state(), MissionState::Rotate);
}

TEST_F(MissionTest, CameraLossDuringTrackingIsAnAlarmAndTheMissionGoesOn) {
  stereo.has_cable = false;
  reach_choose_site();
  ASSERT_TRUE(mission->confirm());
  ASSERT_TRUE(run_until_state(MissionState::Track));
  tracker.lost_camera = true;
  run_until([] { return false; }, 1.0);
  const auto open = mission->model().alarms.unacknowledged();
  ASSERT_EQ(open.size(), 1u);
  EXPECT_EQ(open[0]->key, "camera-lost");
  EXPECT_GT(open[0]->count, 1) << "repeats are counted, not duplicated";
  EXPECT_EQ(state(), MissionState::Track);
  tracker.lost_camera = false;
  const std::size_t before = mission->model().track.size();
  run_until([] { return false; }, 1.0);
  EXPECT_GT(mission->model().track.size(), before) << "tracking resumes when the camera is back";
}

TEST_F(MissionTest, LostTrackRaisesAWarning) {
  stereo.has_cable = false;
  reach_choose_site();
  ASSERT_TRUE(mission->confirm());
  ASSERT_TRUE(run_until_state(MissionState::Track));
  tracker.detected = false;
  ASSERT_TRUE(run_until(
      [&] {
        for (const Alarm* a : mission->model().alarms.unacknowledged())
          if (a->key == "track-lost") return a->severity == AlarmSeverity::Warning;
        return false;
      },
      5));
}

TEST_F(MissionTest, LowerTimeoutRaisesACaution) {
  stereo.has_cable = false;
  vehicle.ground_at_tether_m = 1e9;
  reach_choose_site();
  ASSERT_TRUE(mission->confirm());
  ASSERT_TRUE(run_until([&] { return !mission->model().alarms.unacknowledged().empty(); }, 200));
  EXPECT_EQ(mission->model().alarms.unacknowledged()[0]->key, "lower-timeout");
  EXPECT_EQ(state(), MissionState::Lower);
}

TEST_F(MissionTest, ArchiveWriteFailuresRaiseAWarningThenStopTheMission) {
  stereo.has_cable = false;
  reach_choose_site();
  auto archive_alarm = [&] {
    return mission->model().alarms.active_with_key(alarm_key::kArchiveFailing);
  };
  // A short failure: one warning (not one per frame), cleared when writes succeed.
  store.set_failure("disk I/O error", 1.0);
  for (int i = 0; i < 10; ++i) mission->update();
  ASSERT_NE(archive_alarm(), nullptr);
  EXPECT_EQ(archive_alarm()->severity, AlarmSeverity::Warning);
  EXPECT_EQ(archive_alarm()->count, 1);
  EXPECT_EQ(state(), MissionState::ChooseSite);
  store.set_failure("", 0);
  mission->update();
  EXPECT_EQ(archive_alarm(), nullptr);
  // Failing past the limit: the mission stops itself, saying why.
  store.set_failure("database or disk is full", 3.5);
  mission->update();
  EXPECT_EQ(state(), MissionState::Aborted);
  bool said_why = false;
  for (const MissionEvent& e : mission->model().log)
    said_why |= e.text.find("Mission stopped: the archive cannot be written") == 0;
  EXPECT_TRUE(said_why);
  // The end screen does not claim the archive holds every step.
  const std::string end = step_guidance(mission->model()).instruction;
  EXPECT_NE(end.find("The archive cannot be written"), std::string::npos) << end;
  EXPECT_EQ(end.find("holds every step"), std::string::npos) << end;
}

TEST_F(MissionTest, ResumeContinuesFromTheLastState) {
  stereo.has_cable = false;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::Rotate));
  // What the archive would give back (the log holds every event but samples).
  RecordedMission saved;
  saved.id = mission->mission_id();
  saved.outcome = "in progress";
  saved.events = mission->model().log;
  // "Crash": a new mission object continues the recorded one.
  vehicle.command_yaw(0);
  mission = std::make_unique<Mission>(MissionDevices{&vehicle, &stereo, &tracker}, store, clock,
                                      MissionConfig{}, true);
  ASSERT_TRUE(mission->resume(saved).ok());
  EXPECT_EQ(state(), MissionState::Rotate);
  EXPECT_TRUE(run_until([&] { return std::abs(vehicle.state().commanded_yaw_deg - 45) < 2; }, 3))
      << "the rotation is re-commanded at the next update";
  EXPECT_TRUE(run_until_state(MissionState::ChooseSite));
}

// The fake stereo misses a cable within 15 deg of the baseline; a 20 deg
// turn leaves orientations 5-15 deg (world frame) unseen by both views.
MissionConfig short_turn_config() {
  MissionConfig config;
  config.rotation_deg = 20;
  config.cable_blind_half_width_deg = 15;  // the fake detector's cone
  return config;
}

TEST_F(MissionTest, AShortTurnAddsAnExtraViewWhoseCableTheSiteKeepsClearOf) {
  make_mission(short_turn_config());
  stereo.cable_bearing_deg = 100;  // 10 deg in view 1, 170 deg in view 2: blind in both
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
  EXPECT_EQ(transitions(), (std::vector<std::string>{"Capture1", "Rotate", "Capture2", "Rotate3",
                                                     "Capture3", "ChooseSite"}));
  const MissionModel& m = mission->model();
  ASSERT_TRUE(m.coverage);
  ASSERT_EQ(m.coverage->uncovered_deg.size(), 1u);
  EXPECT_NEAR(m.coverage->uncovered_deg[0].first, 5, 2.5);
  EXPECT_NEAR(m.coverage->uncovered_deg[0].second, 15, 2.5);
  EXPECT_NEAR(m.coverage->extra_yaw_deg, 100, 2.5);
  EXPECT_EQ(m.capture(1)->analysis.cables.cables.size(), 0u);
  EXPECT_EQ(m.capture(2)->analysis.cables.cables.size(), 0u);
  ASSERT_TRUE(m.capture(kExtraCaptureIndex));
  EXPECT_NEAR(m.capture(kExtraCaptureIndex)->capture.pose.yaw_deg, 100, 2.5);
  EXPECT_EQ(m.capture(kExtraCaptureIndex)->analysis.cables.cables.size(), 1u);
  ASSERT_TRUE(m.fused_map);
  EXPECT_EQ(m.fused_map->analysis.cable_grounds.size(), 1u) << "the extra view's cable";
  EXPECT_FALSE(site_cable_hazards(m).empty());
  bool reason_logged = false;
  for (const MissionEvent& e : m.log)
    if (std::holds_alternative<ev::CoveragePlanned>(e.what))
      reason_logged = e.text.find("seen by no capture") != std::string::npos &&
                      e.text.find("blind +-15.0 deg") != std::string::npos;
  EXPECT_TRUE(reason_logged);
  const auto& stored = store.mission(mission->mission_id());
  ASSERT_EQ(stored.captures.size(), 3u);
  EXPECT_EQ(stored.captures[2].capture_index, kExtraCaptureIndex);
  EXPECT_EQ(stored.analyses.back().capture_index, kFusedCaptureIndex);
  EXPECT_NE(stored.analyses.back().result_json.find("extra view"), std::string::npos);
  // The rest of the mission as usual.
  ASSERT_TRUE(mission->confirm());
  ASSERT_TRUE(run_until_state(MissionState::Track));
  ASSERT_TRUE(run_until([&] { return mission->model().track.size() >= 5; }));
  ASSERT_TRUE(mission->confirm());
  EXPECT_EQ(state(), MissionState::Done);
}

TEST_F(MissionTest, TheDefaultTurnNeedsNoExtraView) {
  stereo.cable_bearing_deg = 100;
  reach_choose_site();
  EXPECT_FALSE(mission->model().coverage);
  EXPECT_FALSE(mission->model().capture(kExtraCaptureIndex));
  EXPECT_EQ(store.mission(mission->mission_id()).captures.size(), 2u);
}

TEST_F(MissionTest, ATurnThatStopsShortAddsAnExtraView) {
  // 45 deg commanded, but the vehicle's yaw stops 4 deg into the turn (a
  // tolerance that lets it count as reached): the measured yaws decide.
  MissionConfig config = short_turn_config();
  config.rotation_deg = 45;
  config.yaw_tolerance_deg = 42;
  make_mission(config);
  stereo.has_cable = false;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::Rotate));
  ASSERT_TRUE(run_until([&] { return vehicle.state().pose.yaw_deg >= 4; }));
  vehicle.yaw_stuck = true;
  ASSERT_TRUE(run_until_state(MissionState::Rotate3));
  vehicle.yaw_stuck = false;
  ASSERT_TRUE(mission->model().coverage);
  EXPECT_NEAR(mission->model().coverage->capture_yaws_deg[1], 4, 1);
  ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
}

TEST_F(MissionTest, ResumeInTheExtraViewsTurnKeepsItsTarget) {
  make_mission(short_turn_config());
  stereo.has_cable = false;
  ASSERT_TRUE(mission->start());
  ASSERT_TRUE(run_until_state(MissionState::Rotate3));
  const double target_deg = mission->model().rotation_target_yaw_deg;
  RecordedMission saved;
  saved.id = mission->mission_id();
  saved.outcome = "in progress";
  saved.events = mission->model().log;
  mission = std::make_unique<Mission>(MissionDevices{&vehicle, &stereo, &tracker}, store, clock,
                                      short_turn_config(), true);
  ASSERT_TRUE(mission->resume(saved).ok());
  EXPECT_EQ(state(), MissionState::Rotate3);
  ASSERT_TRUE(run_until_state(MissionState::ChooseSite));
  EXPECT_NEAR(mission->model().capture(kExtraCaptureIndex)->capture.pose.yaw_deg, target_deg, 2.5);
}

TEST(MissionTable, EveryStateButTheEndsCanAbort) {
  for (int s = 0; s <= int(MissionState::Aborted); ++s) {
    const auto to = next_state(MissionState(s), Trigger::Abort);
    EXPECT_EQ(to.has_value(), !is_terminal(MissionState(s)));
  }
  EXPECT_FALSE(next_state(MissionState::Idle, Trigger::SiteAccepted));
  EXPECT_EQ(*next_state(MissionState::ChooseSite, Trigger::SiteOverridden), MissionState::Lower);
  for (int s = 0; s <= int(MissionState::Aborted); ++s)
    EXPECT_EQ(mission_state_from_name(mission_state_name(MissionState(s))), MissionState(s));
}

}  // namespace
}  // namespace nadir

namespace nadir {
namespace {

// The re-survey's flight says where it goes and how far is left, live, and
// why it was asked for in a replay.
TEST(StepGuidanceTest, TheResurveyFlightSaysWhereAndWhy) {
  MissionModel m;
  m.state = MissionState::Reposition;
  m.resurvey_target = ev::ResurveyRequested{3.0, 4.0, 12, 7, 2, "a closer look"};
  const StepGuidance live = step_guidance(m);
  EXPECT_EQ(live.title, "1. Re-survey: flying to the new point");
  EXPECT_EQ(live.instruction,
            "Re-survey 2: 5.00 m to go to hover over cell (12, 7) of the old map.");
  EXPECT_TRUE(live.blocking.empty());
  EXPECT_EQ(step_guidance(m, GuidanceMode::Replay).instruction,
            "Flying to a re-survey point: a closer look.");
  EXPECT_EQ(mission_step_number(MissionState::Reposition), 1);
}

}  // namespace
}  // namespace nadir
