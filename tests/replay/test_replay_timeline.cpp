// ReplayTimeline on a mission recorded through the real Mission and the
// SQLite store (fake devices: fast and deterministic): the model rebuilt at
// any time equals what the live mission showed then; resume continues it.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "db/sqlite_mission_store.h"
#include "mission/auto_operator.h"
#include "mission/step_guidance.h"
#include "replay/replay_timeline.h"
#include "tests/db/db_test_support.h"
#include "tests/mission/fake_devices.h"
#include "tests/replay/model_diff.h"

namespace nadir {
namespace {

// What the live mission showed at one moment (after the operator acted).
struct Snapshot {
  double t_s = 0;
  MissionModel model;
};

// One mission with a hidden cable (acknowledged), recorded once for the suite.
class ReplayTimelineTest : public ::testing::Test {
 protected:
  static inline bool suite_ready_ = false;
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    path_ = dir_->file("replay.db");
    snapshots_ = new std::vector<Snapshot>;
    auto store = SqliteMissionStore::open(path_);
    ASSERT_TRUE(store.ok()) << store.error().message;
    ManualClock clock;
    testing::FakeVehicle vehicle;
    testing::FakeStereoSource stereo;  // a cable only the second view sees
    testing::FakeTrackSource tracker;
    tracker.north_m = 0.1;
    MissionConfig config;
    config.operator_name = "ann";
    Mission mission({&vehicle, &stereo, &tracker}, **store, clock, config, true);
    MissionInfo info = test::sample_info("replay");
    info.config_json = nlohmann::json{{"analysis", analysis_params_to_json(config.analysis)},
                                      {"rotation_deg", config.rotation_deg}}
                           .dump();
    ASSERT_TRUE(mission.open(info).ok());
    mission_id_ = mission.mission_id();
    AutoOperatorScript script;
    script.track_duration_s = 3;
    AutoOperator op(mission, nullptr, script);
    for (int tick = 0; tick < 2000 && !is_terminal(mission.model().state); ++tick) {
      mission.update();
      op.act();
      snapshots_->push_back({mission.model().t_s, mission.model()});
      clock.advance(0.1);
    }
    ASSERT_EQ(mission.model().state, MissionState::Done);
    ASSERT_TRUE((*store)->flush().ok());
    suite_ready_ = true;
  }
  // A failed ASSERT in SetUpTestSuite skips every test, and ctest counts a
  // skip as a pass: fail each test instead.
  void SetUp() override {
    ASSERT_TRUE(suite_ready_) << "the suite's recorded mission did not run (see above)";
  }
  static void TearDownTestSuite() {
    delete snapshots_;
    delete dir_;
  }

  static ReplayTimeline load() {
    auto reader = ArchiveReader::open(path_);
    EXPECT_TRUE(reader.ok());
    auto m = load_recorded_mission(*reader, mission_id_);
    EXPECT_TRUE(m.ok());
    return ReplayTimeline(std::move(m).value());
  }

  static test::TempDir* dir_;
  static std::string path_;
  static std::int64_t mission_id_;
  static std::vector<Snapshot>* snapshots_;
};
test::TempDir* ReplayTimelineTest::dir_ = nullptr;
std::string ReplayTimelineTest::path_;
std::int64_t ReplayTimelineTest::mission_id_ = 0;
std::vector<Snapshot>* ReplayTimelineTest::snapshots_ = nullptr;

TEST_F(ReplayTimelineTest, BandsFollowTheMissionStatesInOrder) {
  const ReplayTimeline timeline = load();
  std::vector<MissionState> states;
  for (const StateBand& b : timeline.state_bands()) {
    states.push_back(b.state);
    EXPECT_LE(b.from_s, b.to_s);
  }
  EXPECT_EQ(states, (std::vector<MissionState>{MissionState::Idle, MissionState::Capture1,
                                               MissionState::Rotate, MissionState::Capture2,
                                               MissionState::ChooseSite, MissionState::Lower,
                                               MissionState::Track, MissionState::Done}));
  EXPECT_DOUBLE_EQ(timeline.state_bands().back().to_s, timeline.duration_s());
  EXPECT_NEAR(timeline.duration_s(), snapshots_->back().t_s, 1e-9);
  std::size_t logged = 0;
  for (const MissionEvent& e : timeline.mission().events) logged += is_logged(e.what);
  EXPECT_EQ(timeline.event_times().size(), logged);
}

TEST_F(ReplayTimelineTest, ModelAtEveryTickEqualsWhatTheOperatorSaw) {
  const ReplayTimeline timeline = load();
  bool saw_hidden_cable = false;
  for (const Snapshot& s : *snapshots_) {
    const MissionModel m = timeline.model_at(s.t_s);
    ASSERT_EQ(test::model_difference(s.model, m), "") << "t = " << s.t_s << " s: live vs replay";
    const StepGuidance g = step_guidance(m), h = step_guidance(s.model);
    EXPECT_EQ(g.title, h.title);
    EXPECT_EQ(g.blocking, h.blocking);
    saw_hidden_cable |= m.cable_views && !m.cable_views->hidden.empty();
  }
  EXPECT_TRUE(saw_hidden_cable) << "the fake scene hides a cable from the first view";
  EXPECT_TRUE(timeline.problems().empty()) << timeline.problems().front();
}

TEST_F(ReplayTimelineTest, ReplayGuidanceHasNoPromptsOrPrimaryAction) {
  const ReplayTimeline timeline = load();
  for (const Snapshot& s : *snapshots_) {
    const StepGuidance g = step_guidance(timeline.model_at(s.t_s), GuidanceMode::Replay);
    EXPECT_TRUE(g.primary_label.empty()) << "t = " << s.t_s;
    EXPECT_FALSE(g.primary_enabled);
    for (const char* prompt : {"press", "Press", "click", "Click", "Enter"})
      EXPECT_EQ(g.instruction.find(prompt), std::string::npos) << g.instruction;
  }
}

TEST_F(ReplayTimelineTest, ScrubbingDecodesEachCaptureOnce) {
  const ReplayTimeline timeline = load();
  const double end = timeline.duration_s();
  const MissionModel a = timeline.model_at(end);
  const MissionModel b = timeline.model_at(end - 0.5);
  ASSERT_TRUE(a.capture(2) && b.capture(2));
  EXPECT_EQ(a.captures[0].get(), b.captures[0].get()) << "cached, not decoded again";
  EXPECT_EQ(a.captures[1].get(), b.captures[1].get());
  // Outside the mission's time: clamped.
  EXPECT_EQ(timeline.model_at(-5).state, timeline.model_at(0).state);
  EXPECT_EQ(timeline.model_at(-5).log.size(), timeline.model_at(0).log.size());
  EXPECT_EQ(timeline.model_at(1e9).state, MissionState::Done);
}

TEST_F(ReplayTimelineTest, ACorruptCloudIsNotedNotFatal) {
  auto reader = ArchiveReader::open(path_);
  ASSERT_TRUE(reader.ok());
  auto m = reader->load_mission(mission_id_);
  ASSERT_TRUE(m.ok());
  m->captures[0].cloud_blob.resize(100);  // a truncated blob
  const ReplayTimeline timeline(recorded_mission(*m));
  const MissionModel end = timeline.model_at(timeline.duration_s());
  EXPECT_EQ(end.capture(1), nullptr);
  EXPECT_NE(end.capture(2), nullptr);
  ASSERT_FALSE(timeline.problems().empty());
  EXPECT_NE(timeline.problems()[0].find("capture 1"), std::string::npos) << timeline.problems()[0];
}

// A recorder that stops in Rotate (as after kill -9) is resumed from the
// archive alone and completes; the chain stays intact across the restart.
TEST(ReplayResume, AMissionStoppedInRotateResumesFromTheArchiveToDone) {
  test::TempDir dir;
  const std::string path = dir.file("resume.db");
  std::int64_t id = 0;
  {
    auto store = SqliteMissionStore::open(path);
    ASSERT_TRUE(store.ok());
    ManualClock clock;
    testing::FakeVehicle vehicle;
    vehicle.yaw_rate_deg_s = 5;  // slow: the mission is still turning when it stops
    testing::FakeStereoSource stereo;
    stereo.has_cable = false;
    testing::FakeTrackSource tracker;
    Mission mission({&vehicle, &stereo, &tracker}, **store, clock, MissionConfig{}, true);
    ASSERT_TRUE(mission.open(test::sample_info("resume")).ok());
    id = mission.mission_id();
    ASSERT_TRUE(mission.start());
    for (int i = 0; i < 30; ++i) {
      clock.advance(0.1);
      mission.update();
    }
    ASSERT_EQ(mission.model().state, MissionState::Rotate);
    ASSERT_TRUE((*store)->flush().ok());
  }  // the process "dies": the mission is never ended
  auto reader = ArchiveReader::open(path);
  ASSERT_TRUE(reader.ok());
  auto recorded = load_recorded_mission(*reader, id);
  ASSERT_TRUE(recorded.ok());
  EXPECT_EQ(recorded->outcome, "in progress");
  const MissionModel restored = final_model(*recorded);
  ASSERT_EQ(restored.state, MissionState::Rotate);
  EXPECT_NEAR(restored.rotation_target_yaw_deg, 45, 1e-9);

  auto store = SqliteMissionStore::open(path);
  ASSERT_TRUE(store.ok());
  ManualClock clock;
  testing::FakeVehicle vehicle;
  testing::FakeStereoSource stereo;
  stereo.has_cable = false;
  testing::FakeTrackSource tracker;
  Mission mission({&vehicle, &stereo, &tracker}, **store, clock, MissionConfig{}, true);
  ASSERT_TRUE(mission.resume(*recorded).ok());
  AutoOperatorScript script;
  script.track_duration_s = 2;
  AutoOperator op(mission, nullptr, script);
  for (int tick = 0; tick < 3000 && !is_terminal(mission.model().state); ++tick) {
    op.act();
    clock.advance(0.1);
    mission.update();
  }
  ASSERT_EQ(mission.model().state, MissionState::Done);
  ASSERT_TRUE((*store)->flush().ok());
  auto after = reader->load_mission(id, false);
  ASSERT_TRUE(after.ok());
  EXPECT_EQ(after->outcome, "completed");
  auto chain = reader->verify_chain(id);
  ASSERT_TRUE(chain.ok());
  EXPECT_TRUE(chain->ok()) << chain->first_break->problem;
  // Mission time continues across the restart.
  for (std::size_t i = 1; i < after->events.size(); ++i)
    EXPECT_LE(after->events[i - 1].event.t_s, after->events[i].event.t_s);
}

}  // namespace
}  // namespace nadir
