// The re-survey: when no site passes, the UAV flies over the place that came
// nearest and the survey starts over from there; the archive replays both
// surveys into the model the live mission had.
#include <gtest/gtest.h>

#include <cmath>

#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "db/sqlite_mission_store.h"
#include "mission/auto_operator.h"
#include "mission/recorded_mission.h"
#include "mission/sim/sim_devices.h"
#include "mission/sim/sim_mission_info.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

using test::TempDir;

// Seed 1 of the default scene: no place passes from the first hover (the
// ground under the best one only 65 % seen), one passes after a re-survey.
constexpr std::uint64_t kRefusedSeed = 1;

struct Flown {
  MissionModel live;
  std::vector<VehiclePoseRecord> capture1_poses;  // the pose of each first capture
};

Flown fly(const std::string& db_path, int max_resurveys) {
  Flown f;
  auto sim = SimDevices::create({"mission_default", kRefusedSeed, false});
  EXPECT_TRUE(sim.ok());
  auto store = SqliteMissionStore::open(db_path);
  EXPECT_TRUE(store.ok());
  ManualClock clock;
  MissionConfig config;
  config.operator_name = "resurvey";
  config.control_period_s = 0.5;
  Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
  mission.set_event_observer([&](const MissionEvent& e, const MissionModel&) {
    if (const auto* c = std::get_if<ev::CaptureAnalysed>(&e.what); c && c->capture_index == 1)
      f.capture1_poses.push_back(c->outcome->capture.pose);
  });
  EXPECT_TRUE(
      mission.open(sim_mission_info("resurvey", "mission_default", kRefusedSeed, config, **sim))
          .ok());
  AutoOperatorScript script;
  script.max_resurveys = max_resurveys;
  script.track_duration_s = 2;
  SimDevices* devices = sim->get();
  AutoOperator op(
      mission, [devices](double fw, double t) { devices->drive_robot(fw, t); }, script);
  while (!is_terminal(mission.model().state) && mission.model().t_s < 600) {
    op.act();
    clock.advance(0.1);
    mission.update();
  }
  EXPECT_TRUE((*store)->flush().ok());
  f.live = mission.model();
  return f;
}

TEST(Resurvey, WithoutOneTheMissionEndsWithNoSite) {
  TempDir dir;
  const Flown f = fly(dir.file("none.db"), 0);
  EXPECT_EQ(f.live.state, MissionState::Aborted);
  EXPECT_LT(f.live.site.row, 0);
  EXPECT_EQ(f.live.resurveys, 0);
  EXPECT_GE(f.live.recommended_site.promising_row, 0) << "a place to look closer at";
}

TEST(Resurvey, FliesOverThePlaceThatCameNearestAndFindsASiteThere) {
  TempDir dir;
  const Flown f = fly(dir.file("resurvey.db"), 1);
  ASSERT_EQ(f.live.state, MissionState::Done);
  EXPECT_EQ(f.live.resurveys, 1);
  ASSERT_TRUE(f.live.resurvey_target);
  ASSERT_EQ(f.capture1_poses.size(), 2u) << "the survey started over";
  const VehiclePoseRecord& again = f.capture1_poses[1];
  EXPECT_NEAR(again.east_m, f.live.resurvey_target->east_m, MissionConfig{}.site_tolerance_m);
  EXPECT_NEAR(again.north_m, f.live.resurvey_target->north_m, MissionConfig{}.site_tolerance_m);
  EXPECT_GT(std::hypot(again.east_m - f.capture1_poses[0].east_m,
                       again.north_m - f.capture1_poses[0].north_m),
            0.3)
      << "it moved";
  EXPECT_TRUE(f.live.site.recommended);
  EXPECT_TRUE(f.live.capture(1) && f.live.capture(1)->capture.pose.east_m == again.east_m)
      << "the model holds the new survey";

  // The step sequence: ChooseSite, Reposition, then the whole survey again.
  std::vector<MissionState> entered;
  for (const MissionEvent& e : f.live.log)
    if (const auto* s = std::get_if<ev::StateChanged>(&e.what)) entered.push_back(s->to);
  const std::vector<MissionState> expected = {
      MissionState::Capture1,   MissionState::Rotate,     MissionState::Capture2,
      MissionState::ChooseSite, MissionState::Reposition, MissionState::Capture1,
      MissionState::Rotate,     MissionState::Capture2,   MissionState::ChooseSite,
      MissionState::Lower,      MissionState::Track,      MissionState::Done};
  EXPECT_EQ(entered, expected);

  // The archive rebuilds the same model, with no disagreement between a
  // re-analysis and what each survey stored.
  auto reader = ArchiveReader::open(dir.file("resurvey.db"));
  ASSERT_TRUE(reader.ok());
  auto recorded = load_recorded_mission(*reader, 1);
  ASSERT_TRUE(recorded.ok()) << recorded.error().message;
  EXPECT_TRUE(recorded->problems.empty()) << recorded->problems.front();
  const MissionModel replayed = final_model(*recorded);
  EXPECT_EQ(replayed.state, MissionState::Done);
  EXPECT_EQ(replayed.resurveys, 1);
  EXPECT_EQ(replayed.site.row, f.live.site.row);
  EXPECT_EQ(replayed.site.col, f.live.site.col);
  ASSERT_TRUE(replayed.capture(1));
  EXPECT_EQ(replayed.capture(1)->capture.pose.east_m, again.east_m);
}

}  // namespace
}  // namespace nadir
