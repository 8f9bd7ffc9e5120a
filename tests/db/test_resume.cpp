// Resume restores everything the mission needs. One whole simulated mission
// is recorded; then, for each state, the archive is cut right after a
// record of that state (exactly what a kill -9 leaves: a prefix of the
// sequence numbers) and the mission resumed on a fresh simulator, as
// `nadir-cli mission --resume` does. Each must complete; after a resume in
// Track, at least 80 % of the new samples must see the robot (they did 0 %
// before the simulator was put back where the archive left it), and a resume
// at Choose site must keep the archived analyses' site. A second mission
// turns only 5 deg, so the coverage plan adds an extra view: it replays, and
// resumes from its own steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "db/archive_chain.h"
#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "db/sqlite_connection.h"
#include "db/sqlite_mission_store.h"
#include "engine/common/angles.h"
#include "mission/alarm_keys.h"
#include "mission/auto_operator.h"
#include "mission/recorded_mission.h"
#include "mission/resume_point.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::RawDb;
using test::TempDir;

// A seed the scripted mission completes, with the 45 deg turn and with the
// 5 deg one (seed 3 is refused a site).
constexpr std::uint64_t kSeed = 2;
constexpr double kTickS = 0.1;

MissionConfig auto_config(double rotation_deg) {
  MissionConfig config;
  config.operator_name = "resume";
  config.control_period_s = 0.5;
  config.rotation_deg = rotation_deg;
  return config;
}

// Runs the mission with the scripted operator until it ends.
void drive(Mission& mission, SimDevices& sim, ManualClock& clock, int max_resurveys) {
  SimDevices* devices = &sim;
  AutoOperatorScript script;
  script.max_resurveys = max_resurveys;
  AutoOperator op(
      mission, [devices](double f, double t) { devices->drive_robot(f, t); }, script);
  while (!is_terminal(mission.model().state) && mission.model().t_s < 900) {
    op.act();
    clock.advance(kTickS);
    mission.update();
  }
}

// RotationDeg: the turn between the two views (5 deg is under twice the
// blind cone: the coverage plan adds an extra view). Seed and Resurveys:
// the scripted operator's re-surveys when no site passes (seed 1 needs one).
template <int RotationDeg, std::uint64_t Seed = kSeed, int Resurveys = 0>
class ResumeFixture : public ::testing::Test {
 protected:
  static inline bool suite_ready_ = false;
  static void SetUpTestSuite() {
    dir_ = new TempDir;
    path_ = dir_->file("whole.db");
    auto sim = SimDevices::create({"mission_default", Seed, false});
    ASSERT_TRUE(sim.ok()) << sim.error().message;
    auto store = SqliteMissionStore::open(path_);
    ASSERT_TRUE(store.ok()) << store.error().message;
    ManualClock clock;
    const MissionConfig config = auto_config(RotationDeg);
    Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
    ASSERT_TRUE(
        mission.open(sim_mission_info("resume", "mission_default", Seed, config, **sim)).ok());
    drive(mission, **sim, clock, Resurveys);
    ASSERT_EQ(mission.model().state, MissionState::Done);
    live_ = new MissionModel(mission.model());
    suite_ready_ = true;
  }
  static void TearDownTestSuite() {
    delete dir_;
    delete live_;
  }
  // A failed ASSERT in SetUpTestSuite skips every test, and ctest counts a
  // skip as a pass: fail each test instead.
  void SetUp() override {
    ASSERT_TRUE(suite_ready_) << "the suite's recorded mission did not run (see above)";
  }

  // The archive as a kill right after record `seq` leaves it.
  std::string cut_after(std::int64_t seq, const std::string& name) {
    const std::string path = dir_->file(name);
    std::filesystem::copy_file(path_, path, std::filesystem::copy_options::overwrite_existing);
    {
      RawDb raw(path);
      for (const char* t :
           {"events", "captures", "analyses", "track_samples", "telemetry", "frames"})
        EXPECT_EQ(raw.exec(std::string("DELETE FROM ") + t + " WHERE seq > " + std::to_string(seq)),
                  "");
      EXPECT_EQ(raw.exec("UPDATE missions SET ended_utc = NULL, outcome = NULL"), "");
    }
    auto db = SqliteConnection::open(path, {false, 5000});
    EXPECT_TRUE(db.ok());
    EXPECT_TRUE(rechain_archive(*db, ChainTagger()).ok());  // as the recorder had sealed it
    return path;
  }

  std::int64_t seq_of(const std::string& where) {
    RawDb raw(path_);
    return raw.integer("SELECT seq FROM events WHERE " + where + " ORDER BY seq LIMIT 1");
  }
  std::int64_t entered(MissionState s) {
    return seq_of("kind = 'state_changed' AND state = '" + std::string(mission_state_name(s)) +
                  "'");
  }

  struct Resumed {
    MissionState state_at_resume = MissionState::Idle;
    MissionState final_state = MissionState::Idle;
    std::size_t new_samples = 0, new_detected = 0;
    bool aborted_for_no_site = false;
    bool move_timed_out = false;  // the re-survey's move was not re-commanded at once
    int site_row = -1, site_col = -1;
  };

  // What `nadir-cli mission --resume` does.
  Resumed resume(const std::string& path) {
    Resumed r;
    auto reader = ArchiveReader::open(path);
    EXPECT_TRUE(reader.ok());
    auto recorded = load_recorded_mission(*reader, 1);
    EXPECT_TRUE(recorded.ok()) << recorded.error().message;
    if (!recorded.ok()) return r;
    const MissionModel restored = final_model(*recorded);
    r.state_at_resume = restored.state;
    auto sim = SimDevices::create({recorded->info.scene, recorded->info.seed, false});
    EXPECT_TRUE(sim.ok());
    (*sim)->restore(resume_point(*recorded));
    auto store = SqliteMissionStore::open(path);
    EXPECT_TRUE(store.ok()) << store.error().message;
    MissionConfig config = auto_config(RotationDeg);
    config.analysis = restored.analysis_params;
    config.rotation_deg = restored.rotation_deg;
    ManualClock clock;
    Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
    EXPECT_TRUE(mission.resume(*recorded).ok());
    const std::size_t before = mission.model().track.size();
    drive(mission, **sim, clock, Resurveys);
    r.final_state = mission.model().state;
    for (std::size_t i = before; i < mission.model().track.size(); ++i) {
      ++r.new_samples;
      r.new_detected += mission.model().track[i].detected;
    }
    for (const MissionEvent& e : mission.model().log)
      r.aborted_for_no_site |= e.text.find("no traversable site") != std::string::npos;
    for (const Alarm& a : mission.model().alarms.all())
      r.move_timed_out |= a.key == alarm_key::kRepositionTimeout;
    r.site_row = mission.model().site.row;
    r.site_col = mission.model().site.col;
    return r;
  }

  static TempDir* dir_;
  static std::string path_;
  static MissionModel* live_;  // the whole mission as it ended
};
template <int R, std::uint64_t S, int N>
TempDir* ResumeFixture<R, S, N>::dir_ = nullptr;
template <int R, std::uint64_t S, int N>
std::string ResumeFixture<R, S, N>::path_;
template <int R, std::uint64_t S, int N>
MissionModel* ResumeFixture<R, S, N>::live_ = nullptr;

using ResumeTest = ResumeFixture<45>;
using ResumeExtraViewTest = ResumeFixture<5>;
using ResumeResurveyTest = ResumeFixture<45, 1, 1>;

TEST_F(ResumeTest, InTrackTheRobotIsSeenAgain) {
  RawDb raw(path_);
  const double track_t = raw.number(
      "SELECT t_s FROM events WHERE kind = 'state_changed' AND "
      "state = 'Track'");
  // Four seconds into tracking, the robot already driving.
  const std::int64_t seq =
      raw.integer("SELECT MAX(seq) FROM track_samples WHERE t_s <= " + std::to_string(track_t + 4));
  const Resumed r = resume(cut_after(seq, "track.db"));
  EXPECT_EQ(r.state_at_resume, MissionState::Track);
  EXPECT_EQ(r.final_state, MissionState::Done);
  ASSERT_GT(r.new_samples, 10u);
  const double detected = double(r.new_detected) / double(r.new_samples);
  RecordProperty("detected_after_resume_percent", int(100 * detected));
  EXPECT_GE(detected, 0.8) << r.new_detected << " of " << r.new_samples << " samples";
}

TEST_F(ResumeTest, AtChooseSiteBeforeTheProposalTheSiteIsProposedAgain) {
  const Resumed r = resume(cut_after(entered(MissionState::ChooseSite), "choose1.db"));
  EXPECT_EQ(r.state_at_resume, MissionState::ChooseSite);
  EXPECT_FALSE(r.aborted_for_no_site);
  EXPECT_EQ(r.final_state, MissionState::Done);
  EXPECT_GE(r.site_row, 0);
}

TEST_F(ResumeTest, AtChooseSiteAfterTheProposalTheRecommendedSiteIsChosen) {
  const Resumed r = resume(cut_after(seq_of("kind = 'site_proposed'"), "choose2.db"));
  EXPECT_EQ(r.state_at_resume, MissionState::ChooseSite);
  EXPECT_FALSE(r.aborted_for_no_site);
  EXPECT_EQ(r.final_state, MissionState::Done);
  RawDb raw(path_);
  EXPECT_EQ(r.site_row, raw.integer("SELECT json_extract(data_json, '$.row') FROM events WHERE "
                                    "kind = 'site_chosen'"));
}

TEST_F(ResumeTest, InLowerTheRobotIsLoweredAndTracked) {
  const Resumed r = resume(cut_after(entered(MissionState::Lower) + 1, "lower.db"));
  EXPECT_EQ(r.state_at_resume, MissionState::Lower);
  EXPECT_EQ(r.final_state, MissionState::Done);
  ASSERT_GT(r.new_samples, 10u);
  EXPECT_GE(double(r.new_detected) / double(r.new_samples), 0.8);
}

TEST_F(ResumeTest, InRotateAndCapture2TheMissionCompletes) {
  for (MissionState s : {MissionState::Rotate, MissionState::Capture2}) {
    SCOPED_TRACE(mission_state_name(s));
    const Resumed r = resume(cut_after(entered(s), std::string(mission_state_name(s)) + ".db"));
    EXPECT_EQ(r.state_at_resume, s);
    EXPECT_EQ(r.final_state, MissionState::Done);
    EXPECT_GE(double(r.new_detected) / double(std::max<std::size_t>(1, r.new_samples)), 0.8);
  }
}

TEST_F(ResumeTest, TheDefaultTurnTakesNoExtraView) {
  EXPECT_FALSE(live_->coverage);
  EXPECT_FALSE(live_->capture(kExtraCaptureIndex));
}

TEST_F(ResumeExtraViewTest, TheShortTurnAddsAnExtraViewWithItsReason) {
  ASSERT_TRUE(live_->coverage);
  ASSERT_TRUE(live_->capture(kExtraCaptureIndex));
  EXPECT_GT(entered(MissionState::Rotate3), entered(MissionState::Capture2));
  EXPECT_GT(entered(MissionState::Capture3), entered(MissionState::Rotate3));
  EXPECT_GT(entered(MissionState::ChooseSite), entered(MissionState::Capture3));
  EXPECT_GT(seq_of("kind = 'coverage_planned' AND text LIKE '%seen by no capture%'"), 0);
  // The extra view looks square to the gap the first two left.
  const double gap_deg = (live_->coverage->uncovered_deg.front().first +
                          live_->coverage->uncovered_deg.front().second) /
                         2;
  const double extra_yaw_deg = live_->capture(kExtraCaptureIndex)->capture.pose.yaw_deg;
  EXPECT_NEAR(std::abs(wrap_heading_deg(2 * (extra_yaw_deg - gap_deg))) / 2, 90, 3);
}

TEST_F(ResumeExtraViewTest, TheArchiveReplaysTheExtraViewAndItsCables) {
  auto reader = ArchiveReader::open(path_);
  ASSERT_TRUE(reader.ok());
  auto recorded = load_recorded_mission(*reader, 1);
  ASSERT_TRUE(recorded.ok()) << recorded.error().message;
  EXPECT_TRUE(recorded->problems.empty()) << recorded->problems.front();
  const MissionModel replayed = final_model(*recorded);
  EXPECT_EQ(replayed.state, MissionState::Done);
  ASSERT_TRUE(replayed.coverage);
  EXPECT_EQ(replayed.coverage->extra_yaw_deg, live_->coverage->extra_yaw_deg);
  ASSERT_TRUE(replayed.capture(kExtraCaptureIndex));
  ASSERT_TRUE(replayed.fused_map && live_->fused_map);
  EXPECT_EQ(replayed.fused_map->analysis.cable_grounds.size(),
            live_->fused_map->analysis.cable_grounds.size())
      << "the extra view's cables are the site's hazards in the replay too";
  EXPECT_EQ(replayed.site.row, live_->site.row);
  EXPECT_EQ(replayed.site.col, live_->site.col);
}

TEST_F(ResumeExtraViewTest, InTheExtraViewsStepsTheMissionCompletes) {
  for (MissionState s : {MissionState::Rotate3, MissionState::Capture3}) {
    SCOPED_TRACE(mission_state_name(s));
    const Resumed r = resume(cut_after(entered(s), std::string(mission_state_name(s)) + ".db"));
    EXPECT_EQ(r.state_at_resume, s);
    EXPECT_EQ(r.final_state, MissionState::Done);
  }
  // Cut between the extra view's analysis and the proposal: the site is
  // proposed again, from all three views.
  const Resumed r = resume(cut_after(entered(MissionState::ChooseSite), "ChooseSite.db"));
  EXPECT_EQ(r.state_at_resume, MissionState::ChooseSite);
  EXPECT_EQ(r.final_state, MissionState::Done);
  EXPECT_EQ(r.site_row, live_->site.row);
  EXPECT_EQ(r.site_col, live_->site.col);
}

// Killed while flying to the re-survey point, or in the second survey's
// first capture: the resumed mission flies on, surveys again and completes.
TEST_F(ResumeResurveyTest, InTheResurveyTheMissionCompletes) {
  ASSERT_EQ(live_->resurveys, 1);
  const std::int64_t reposition = entered(MissionState::Reposition);
  ASSERT_GT(reposition, 0);
  const std::int64_t again = seq_of("kind = 'state_changed' AND state = 'Capture1' AND seq > " +
                                    std::to_string(reposition));
  ASSERT_GT(again, reposition);
  for (const auto& [seq, state] : {std::pair{reposition, MissionState::Reposition},
                                   std::pair{again, MissionState::Capture1}}) {
    SCOPED_TRACE(mission_state_name(state));
    const Resumed r = resume(cut_after(seq, std::string(mission_state_name(state)) + "2.db"));
    EXPECT_EQ(r.state_at_resume, state);
    EXPECT_EQ(r.final_state, MissionState::Done);
    EXPECT_FALSE(r.aborted_for_no_site);
    EXPECT_FALSE(r.move_timed_out) << "the resumed mission flies to the point at once";
  }
}

}  // namespace
}  // namespace nadir
