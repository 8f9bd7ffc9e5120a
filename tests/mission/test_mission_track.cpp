// The Track step with fake devices: unsafe-move alarms by episode with
// hysteresis, the lost robot (ROBOT LOST warning, hold, search legs only
// while the link takes commands, reacquisition), shelving, and the ways a
// mission ends (finish despite concerns, interrupted by quitting).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "mission/alarm_keys.h"
#include "mission/finish_checks.h"
#include "mission/memory_store.h"
#include "mission/mission.h"
#include "mission/robot_hazard.h"
#include "tests/mission/fake_devices.h"

namespace nadir {
namespace {

class TrackTest : public ::testing::Test {
 protected:
  void SetUp() override {
    stereo.has_cable = false;
    config.operator_name = "ann";
    mission = std::make_unique<Mission>(MissionDevices{&vehicle, &stereo, &tracker}, store, clock,
                                        config, /*synchronous_work=*/true);
    ASSERT_TRUE(mission->open(MissionInfo{}).ok());
    ASSERT_TRUE(mission->start());
    ASSERT_TRUE(run_until([&] { return m().state == MissionState::ChooseSite; }));
    ASSERT_TRUE(mission->confirm());
    ASSERT_TRUE(run_until([&] { return m().state == MissionState::Track; }));
  }
  const MissionModel& m() const { return mission->model(); }
  bool run_until(const std::function<bool()>& done, double limit_s = 120) {
    for (double t = 0; t < limit_s; t += 0.1) {
      if (done()) return true;
      clock.advance(0.1);
      mission->update();
    }
    return done();
  }
  void run_for(double s) {
    run_until([] { return false; }, s);
  }
  // Puts the robot at the centre of a cell of the site's grid.
  void place_robot(int row, int col) {
    const WorldPoint p = cell_world_position(*m().site_capture(), row, col);
    tracker.north_m = p.north_m - vehicle.state().pose.north_m;
    tracker.east_m = p.east_m - vehicle.state().pose.east_m;
  }
  // Cells whose every move is safe, and cells with an unsafe move.
  std::vector<std::pair<int, int>> cells(bool safe) const {
    std::vector<std::pair<int, int>> out;
    const CaptureOutcome& c = *m().site_capture();
    for (const CellPlane& cell : c.analysis.grid.cells)
      if (cell.valid && robot_hazard_text(c, cell.row, cell.col, std::nullopt).empty() == safe)
        out.push_back({cell.row, cell.col});
    return out;
  }
  std::vector<nlohmann::json> events(const std::string& kind) const {
    std::vector<nlohmann::json> out;
    for (const EventRecord& e : store.mission(mission->mission_id()).events)
      if (e.kind == kind) out.push_back(nlohmann::json::parse(e.data_json));
    return out;
  }
  int raised(const char* key) const {
    int n = 0;
    for (const auto& d : events("alarm_raised")) n += d["key"] == key;
    return n;
  }
  const Alarm* alarm(const char* key) const {
    const Alarm* found = nullptr;
    for (const Alarm& a : m().alarms.all())
      if (a.key == key) found = &a;
    return found;
  }

  MissionConfig config;
  ManualClock clock;
  testing::FakeVehicle vehicle;
  testing::FakeStereoSource stereo;
  testing::FakeTrackSource tracker;
  MemoryMissionStore store;
  std::unique_ptr<Mission> mission;
};

TEST_F(TrackTest, OneUnsafeMoveAlarmPerEpisodeClearedAfterTheHysteresis) {
  const auto safe = cells(true), unsafe = cells(false);
  ASSERT_GE(safe.size(), 1u);
  ASSERT_GE(unsafe.size(), 2u);
  place_robot(safe[0].first, safe[0].second);
  run_for(2);
  EXPECT_EQ(raised(alarm_key::kUnsafeMove), 0);
  // Along the hazard, cell after cell: one alarm, naming it in a sentence.
  for (int i = 0; i < 10; ++i) {
    place_robot(unsafe[i % 2].first, unsafe[i % 2].second);
    run_for(0.5);
  }
  EXPECT_EQ(raised(alarm_key::kUnsafeMove), 1);
  const Alarm* a = alarm(alarm_key::kUnsafeMove);
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(a->severity, AlarmSeverity::Warning);
  EXPECT_LT(a->text.size(), 80u) << a->text;
  EXPECT_EQ(a->text.find("moving right"), std::string::npos) << "one hazard, not every move";
  // Back on safe ground, but not for long enough: the episode goes on.
  place_robot(safe[0].first, safe[0].second);
  run_for(0.5 * config.unsafe_move_clear_s);
  EXPECT_FALSE(alarm(alarm_key::kUnsafeMove)->cleared);
  place_robot(unsafe[0].first, unsafe[0].second);
  run_for(1);
  EXPECT_EQ(raised(alarm_key::kUnsafeMove), 1);
  // Long enough: it clears (an event), and the next hazard is a new episode.
  place_robot(safe[0].first, safe[0].second);
  run_for(config.unsafe_move_clear_s + 1);
  EXPECT_TRUE(alarm(alarm_key::kUnsafeMove)->cleared);
  EXPECT_EQ(events("alarm_cleared").size(), 1u);
  place_robot(unsafe[1].first, unsafe[1].second);
  run_for(1);
  EXPECT_EQ(raised(alarm_key::kUnsafeMove), 2);
  EXPECT_FALSE(alarm(alarm_key::kUnsafeMove)->cleared);
}

TEST_F(TrackTest, ALostRobotIsAWarningTheUavHoldsThenSearchesOnlyWhileTheLinkTakesCommands) {
  run_for(1);
  ASSERT_TRUE(m().last_fix.has_value());
  tracker.detected = false;
  ASSERT_TRUE(run_until([&] { return m().robot_lost; }, 5));
  const Alarm* lost = alarm(alarm_key::kTrackLost);
  ASSERT_NE(lost, nullptr);
  EXPECT_EQ(lost->severity, AlarmSeverity::Warning);
  EXPECT_NE(lost->text.find("ROBOT LOST"), std::string::npos);
  EXPECT_FALSE(m().track.back().detected);
  EXPECT_EQ(m().track.back().command_north_m, 0) << "no centering without a fix";
  EXPECT_EQ(m().search.phase, ev::SearchPhase::Holding);
  // Holding: no leg before search_after_s.
  run_for(config.search_after_s - 0.5);
  EXPECT_TRUE(events("robot_search").size() == 1u);
  ASSERT_TRUE(run_until([&] { return m().search.phase == ev::SearchPhase::Leg; }, 1.5));
  // Every waypoint within the radius of the last fix.
  const double centre_e = m().search.centre_east_m, centre_n = m().search.centre_north_m;
  for (const auto& d : events("robot_search"))
    EXPECT_LE(std::hypot(d["target_east_m"].get<double>() - centre_e,
                         d["target_north_m"].get<double>() - centre_n),
              config.search_radius_m + 1e-9);
  // Out of GUIDED: the search waits; no move is sent.
  vehicle.set_link(true, /*guided=*/false);
  run_for(0.3);
  const VehiclePoseRecord before = vehicle.state().pose;
  const int legs = m().search.leg;
  run_for(3);
  EXPECT_EQ(vehicle.state().pose.east_m, before.east_m);
  EXPECT_EQ(vehicle.state().pose.north_m, before.north_m);
  EXPECT_EQ(m().search.leg, legs);
  vehicle.set_link(true, true);
  run_for(0.5);
  EXPECT_GE(events("robot_search").size(), 3u);
  // Found again: the search ends, the warning clears.
  tracker.detected = true;
  run_for(1);
  EXPECT_FALSE(m().robot_lost);
  EXPECT_EQ(m().search.phase, ev::SearchPhase::Ended);
  EXPECT_TRUE(alarm(alarm_key::kTrackLost)->cleared);
  EXPECT_EQ(events("track_regained").size(), 1u);
}

TEST_F(TrackTest, TheOperatorCanTakeOverTheSearch) {
  tracker.detected = false;
  ASSERT_TRUE(run_until([&] { return m().search.phase == ev::SearchPhase::Leg; }, 10));
  ASSERT_TRUE(mission->take_over_search());
  EXPECT_EQ(m().search.phase, ev::SearchPhase::Ended);
  const VehiclePoseRecord held = vehicle.state().pose;
  run_for(3);
  EXPECT_EQ(vehicle.state().pose.east_m, held.east_m) << "no more legs";
  EXPECT_FALSE(mission->take_over_search());
}

TEST_F(TrackTest, ShelvingNeedsAReasonAndExpires) {
  tracker.detected = false;
  ASSERT_TRUE(run_until([&] { return m().robot_lost; }, 5));
  const int id = alarm(alarm_key::kTrackLost)->id;
  EXPECT_FALSE(mission->shelve(id, "   ", 60)) << "a blank reason is refused";
  EXPECT_FALSE(mission->shelve(id, "known", 0));
  EXPECT_FALSE(mission->shelve(id, "known", config.max_shelve_s + 1));
  ASSERT_TRUE(mission->shelve(id, "robot behind the mound, known", 2));
  EXPECT_TRUE(m().alarms.find(id)->shelved);
  EXPECT_EQ(m().alarms.find(id)->shelved_reason, "robot behind the mound, known");
  run_for(2.5);
  EXPECT_FALSE(m().alarms.find(id)->shelved) << "the shelving expired";
  EXPECT_EQ(events("alarm_shelved").size(), 1u);
  EXPECT_EQ(events("alarm_unshelved").size(), 1u);
}

TEST_F(TrackTest, FinishingWithTheTagLostIsAnExplicitDecisionRecordedWithTheFacts) {
  run_for(1);
  tracker.detected = false;
  ASSERT_TRUE(run_until([&] { return m().robot_lost; }, 5));
  const auto concerns = finish_concerns(m());
  ASSERT_GE(concerns.size(), 2u) << "the tag, and the ROBOT LOST warning";
  EXPECT_FALSE(mission->confirm()) << "Enter does not finish";
  EXPECT_FALSE(mission->finish());
  EXPECT_EQ(m().state, MissionState::Track);
  ASSERT_TRUE(mission->finish_despite_concerns());
  EXPECT_EQ(m().state, MissionState::Done);
  bool recorded = false;
  for (const auto& d : events("operator_decision"))
    if (d["decision"] == "finish")
      recorded = d["facts"].size() == concerns.size() &&
                 d["facts"][0].get<std::string>().find("not acquired") != std::string::npos;
  EXPECT_TRUE(recorded);
}

TEST_F(TrackTest, FinishingWithTheTagInViewAndNoWarningNeedsNoDecision) {
  const auto safe = cells(true);
  ASSERT_FALSE(safe.empty());
  place_robot(safe[0].first, safe[0].second);
  run_for(1);
  ASSERT_TRUE(finish_concerns(m()).empty());
  EXPECT_TRUE(mission->finish());
  EXPECT_EQ(store.mission(mission->mission_id()).outcome, "completed");
  EXPECT_EQ(m().outcome, "completed");
}

TEST_F(TrackTest, QuittingMidMissionRecordsItAsInterrupted) {
  ASSERT_TRUE(mission->interrupt("operator quit the console"));
  EXPECT_EQ(store.mission(mission->mission_id()).outcome, "interrupted");
  EXPECT_EQ(m().outcome, "interrupted");
  EXPECT_EQ(events("operator_decision").back()["decision"], "interrupt");
  EXPECT_FALSE(mission->finish_despite_concerns()) << "nothing goes on after the quit";
  EXPECT_FALSE(mission->interrupt("again"));
  const std::size_t samples = m().track.size();
  run_for(1);
  EXPECT_EQ(m().track.size(), samples) << "no step acts any more";
}

TEST(RobotSearchPattern, AnExpandingSquareWithinTheRadiusEndingAtTheCentre) {
  const auto points = expanding_square({1, 2}, 0.8, 2.0);
  ASSERT_EQ(points.size(), 10u);  // 9 legs within 2 m, then back to the centre
  EXPECT_NEAR(points[0].east_m, 1.0, 1e-12);
  EXPECT_NEAR(points[0].north_m, 2.8, 1e-12);  // north first
  EXPECT_NEAR(points[1].east_m, 1.8, 1e-12);   // then east
  EXPECT_NEAR(points[2].north_m, 1.2, 1e-12);  // then 2 spacings south
  for (const WorldPoint& p : points) EXPECT_LE(std::hypot(p.east_m - 1, p.north_m - 2), 2.0 + 1e-9);
  // The corner at (+1.6, +1.6) is pulled onto the circle, on the diagonal:
  // the diagonals are searched out to the radius.
  EXPECT_NEAR(points[5].east_m - 1, 2.0 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(points[5].north_m - 2, 2.0 / std::sqrt(2.0), 1e-12);
  for (int i : {6, 7})
    EXPECT_NEAR(std::hypot(points[i].east_m - 1, points[i].north_m - 2), 2.0, 1e-12);
  EXPECT_EQ(points.back().east_m, 1);
  EXPECT_EQ(points.back().north_m, 2);
  EXPECT_TRUE(expanding_square({0, 0}, 0, 2).empty());
}

}  // namespace
}  // namespace nadir
