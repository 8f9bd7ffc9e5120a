// End to end: a whole simulated mission headless (SimDevices, Mission, the
// SQLite archive, the scripted operator, a hand-stepped clock), then the
// archive opened read-only, replayed and exported. The replay must rebuild,
// after every recorded event, the very model the live mission had then.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "db/archive_reader.h"
#include "db/mission_loader.h"
#include "db/sqlite_mission_store.h"
#include "mission/auto_operator.h"
#include "mission/fused_capture.h"
#include "mission/sim/sim_devices.h"
#include "replay/replay_timeline.h"
#include "report/report_export.h"
#include "tests/db/db_test_support.h"
#include "tests/replay/model_diff.h"

namespace nadir {
namespace {

struct LiveMark {
  double t_s;
  MissionState state;
};

// The live model right after one event was recorded.
struct LiveEvent {
  std::string kind;
  double t_s;
  MissionModel model;
};

// The mission runs once for the whole suite (it renders and matches stereo).
class EndToEndTest : public ::testing::Test {
 protected:
  static inline bool suite_ready_ = false;
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    path_ = dir_->file("e2e.db");
    marks_ = new std::vector<LiveMark>;
    live_ = new std::vector<LiveEvent>;
    auto sim = SimDevices::create({"mission_default", 7, false});
    ASSERT_TRUE(sim.ok()) << sim.error().message;
    auto store = SqliteMissionStore::open(path_);
    ASSERT_TRUE(store.ok()) << store.error().message;
    ManualClock clock;
    MissionConfig config;
    config.operator_name = "e2e";
    config.control_period_s = 0.5;
    Mission mission((*sim)->devices(), **store, clock, config, /*synchronous_work=*/true);
    MissionInfo info;
    info.name = "end to end";
    info.operator_name = "e2e";
    info.scene = "mission_default";
    info.seed = 7;
    info.config_json = nlohmann::json{{"analysis", analysis_params_to_json(config.analysis)},
                                      {"rotation_deg", config.rotation_deg},
                                      {"scene", nlohmann::json::parse((*sim)->scene_json())}}
                           .dump();
    mission.set_event_observer([](const MissionEvent& e, const MissionModel& m) {
      live_->push_back({event_kind_name(e.what), e.t_s, m});
    });
    ASSERT_TRUE(mission.open(info).ok());
    id_ = mission.mission_id();
    SimDevices* devices = sim->get();
    AutoOperator op(mission, [devices](double f, double t) { devices->drive_robot(f, t); });
    while (!is_terminal(mission.model().state) && mission.model().t_s < 900) {
      op.act();
      marks_->push_back({mission.model().t_s, mission.model().state});
      clock.advance(0.1);
      mission.update();
    }
    marks_->push_back({mission.model().t_s, mission.model().state});
    ASSERT_TRUE((*store)->flush().ok());
    suite_ready_ = true;
  }
  // A failed ASSERT in SetUpTestSuite skips every test, and ctest counts a
  // skip as a pass: fail each test instead.
  void SetUp() override {
    ASSERT_TRUE(suite_ready_) << "the suite's recorded mission did not run (see above)";
  }
  static void TearDownTestSuite() {
    delete marks_;
    delete live_;
    delete dir_;
  }
  static ArchivedMission load(bool blobs = true) {
    auto reader = ArchiveReader::open(path_);
    EXPECT_TRUE(reader.ok());
    auto m = reader->load_mission(id_, blobs);
    EXPECT_TRUE(m.ok());
    return std::move(m).value();
  }

  static test::TempDir* dir_;
  static std::string path_;
  static std::int64_t id_;
  static std::vector<LiveMark>* marks_;
  static std::vector<LiveEvent>* live_;
};
test::TempDir* EndToEndTest::dir_ = nullptr;
std::string EndToEndTest::path_;
std::int64_t EndToEndTest::id_ = 0;
std::vector<LiveMark>* EndToEndTest::marks_ = nullptr;
std::vector<LiveEvent>* EndToEndTest::live_ = nullptr;

std::size_t line_count(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST_F(EndToEndTest, TheArchiveHoldsTheWholeMission) {
  const ArchivedMission m = load();
  EXPECT_EQ(m.outcome, "completed");
  EXPECT_EQ(m.last_state, "Done");
  ASSERT_EQ(m.captures.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(m.captures[i].capture_index, i + 1);
    EXPECT_GT(m.captures[i].left_png.size(), 1000u);
    EXPECT_GT(m.captures[i].right_png.size(), 1000u);
    EXPECT_GT(m.captures[i].cloud_blob.size(), 1000u);
  }
  EXPECT_NEAR(m.captures[1].pose.yaw_deg - m.captures[0].pose.yaw_deg, 45, 3);
  ASSERT_EQ(m.analyses.size(), 3u) << "both captures' and the fused map's";
  EXPECT_EQ(m.analyses[2].capture_index, kFusedCaptureIndex);
  for (const AnalysisRecord& a : m.analyses) {
    const auto result = nlohmann::json::parse(a.result_json);
    EXPECT_TRUE(result.contains("site"));
    EXPECT_TRUE(result.contains("cables"));
  }

  std::vector<std::string> to;
  for (const ArchivedEvent& e : m.events)
    if (e.event.kind == "state_changed")
      to.push_back(nlohmann::json::parse(e.event.data_json)["to"]);
  EXPECT_EQ(to, (std::vector<std::string>{"Capture1", "Rotate", "Capture2", "ChooseSite", "Lower",
                                          "Track", "Done"}));
  for (std::size_t i = 1; i < m.events.size(); ++i) {
    EXPECT_LT(m.events[i - 1].seq, m.events[i].seq);
    EXPECT_LE(m.events[i - 1].event.t_s, m.events[i].event.t_s);
  }

  // Every acknowledgement names an alarm raised before it; every alarm the
  // operator had to clear is acknowledged by the end.
  std::map<int, double> raised;
  std::set<int> acknowledged;
  for (const ArchivedEvent& e : m.events) {
    const auto d = nlohmann::json::parse(e.event.data_json);
    if (e.event.kind == "alarm_raised") {
      if (!d["repeat"].get<bool>()) {
        EXPECT_FALSE(raised.count(d["alarm_id"].get<int>())) << "alarm ids are unique";
        raised[d["alarm_id"].get<int>()] = e.event.t_s;
      } else {
        EXPECT_TRUE(raised.count(d["alarm_id"].get<int>()));
      }
    } else if (e.event.kind == "alarm_acknowledged") {
      const int id = d["alarm_id"].get<int>();
      ASSERT_TRUE(raised.count(id)) << "acknowledged alarm " << id << " was raised";
      EXPECT_LE(raised[id], e.event.t_s);
      EXPECT_TRUE(acknowledged.insert(id).second) << "acknowledged once";
      EXPECT_EQ(d["by"], "e2e");
    }
  }
  for (const auto& [id, t] : raised) {
    if (t < m.events.back().event.t_s - 2.5) {
      EXPECT_TRUE(acknowledged.count(id)) << "alarm " << id;
    }
  }

  ASSERT_GT(m.track_samples.size(), 0u);
  for (std::size_t i = 1; i < m.track_samples.size(); ++i)
    EXPECT_LE(m.track_samples[i - 1].t_s, m.track_samples[i].t_s);
  std::size_t detected = 0;
  for (const TrackSampleRecord& s : m.track_samples) detected += s.detected;
  EXPECT_GT(detected, 0u);

  auto reader = ArchiveReader::open(path_);
  ASSERT_TRUE(reader.ok());
  auto chain = reader->verify_chain();
  ASSERT_TRUE(chain.ok());
  EXPECT_TRUE(chain->ok());
}

TEST_F(EndToEndTest, ReplayRebuildsTheLiveModelAfterEveryEvent) {
  const ReplayTimeline timeline(recorded_mission(load()));
  ASSERT_TRUE(timeline.problems().empty()) << timeline.problems().front();
  const auto& events = timeline.mission().events;
  ASSERT_EQ(events.size(), live_->size()) << "every live event is in the archive, once";
  for (std::size_t k = 0; k < live_->size(); ++k) {
    const LiveEvent& live = (*live_)[k];
    ASSERT_EQ(event_kind_name(events[k].what), live.kind) << "event " << k;
    const std::string diff = test::model_difference(live.model, timeline.model_after(k + 1));
    ASSERT_EQ(diff, "") << "after event " << k << " (" << live.kind << " at " << live.t_s
                        << " s): live vs replay";
  }
  // At every recorded time the replay shows the model after that time's last event.
  for (std::size_t k = 0; k < live_->size(); ++k) {
    if (k + 1 < live_->size() && (*live_)[k + 1].t_s == (*live_)[k].t_s) continue;
    const std::string diff =
        test::model_difference((*live_)[k].model, timeline.model_at((*live_)[k].t_s));
    ASSERT_EQ(diff, "") << "at " << (*live_)[k].t_s << " s: live vs replay";
  }

  // At Track: the tether, the position and the robot the console showed.
  const LiveEvent* at_track = nullptr;
  for (const LiveEvent& e : *live_)
    if (e.model.state == MissionState::Track && e.model.track.size() >= 3) {
      at_track = &e;
      break;
    }
  ASSERT_NE(at_track, nullptr);
  const MissionModel replayed = timeline.model_at(at_track->t_s);
  EXPECT_GT(at_track->model.vehicle.pose.tether_m, 1.0);
  EXPECT_EQ(replayed.vehicle.pose.tether_m, at_track->model.vehicle.pose.tether_m);
  EXPECT_EQ(replayed.vehicle.pose.east_m, at_track->model.vehicle.pose.east_m);
  EXPECT_EQ(replayed.vehicle.pose.north_m, at_track->model.vehicle.pose.north_m);
  EXPECT_TRUE(replayed.vehicle.robot_on_ground);
  EXPECT_TRUE(replayed.nadir_frame_jpeg) << "a nadir frame was archived while tracking";
}

TEST_F(EndToEndTest, ReplayMatchesTheLiveStatesAndAnalyses) {
  const ReplayTimeline timeline(recorded_mission(load()));
  for (std::size_t i = 0; i < marks_->size(); i += 7) {
    const LiveMark& mark = (*marks_)[i];
    EXPECT_EQ(timeline.model_at(mark.t_s).state, mark.state) << "t = " << mark.t_s;
  }
  const MissionModel end = timeline.model_at(timeline.duration_s());
  EXPECT_EQ(end.state, MissionState::Done);
  ASSERT_TRUE(end.capture(1) && end.capture(2));
  ASSERT_TRUE(end.fused_map) << "the site's map is fused again from the stored captures";
  EXPECT_EQ(end.site_capture(), end.fused_map.get());
  EXPECT_TRUE(end.cable_views.has_value());
  EXPECT_GE(end.site.row, 0);
  for (const Alarm* a : end.alarms.unacknowledged())
    EXPECT_FALSE(a->blocks_progress) << "a blocking alarm was cleared before going on: " << a->text;
  EXPECT_EQ(end.track.size(), load(false).track_samples.size());
  EXPECT_TRUE(timeline.problems().empty()) << timeline.problems().front();
}

TEST_F(EndToEndTest, ExportWritesTheReport) {
  const std::string archive_before = test::read_bytes(path_);
  const ReplayTimeline timeline(recorded_mission(load()));
  const std::string out = dir_->file("report");
  auto written = export_report(timeline, out);
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* name :
       {"index.html", "capture1_overlay.png", "capture2_overlay.png", "capture1_left.png",
        "track_map.png", "events.csv", "track_samples.csv", "telemetry.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + name)) << name;
  ASSERT_FALSE(written->empty());
  EXPECT_TRUE(std::filesystem::path(written->back()).is_absolute()) << written->back();
  const ArchivedMission m = load(false);
  // Header + one row per record (no field of these holds a line break).
  EXPECT_EQ(line_count(out + "/events.csv"), m.events.size() + 1);
  EXPECT_EQ(line_count(out + "/track_samples.csv"), m.track_samples.size() + 1);
  EXPECT_EQ(line_count(out + "/telemetry.csv"), m.telemetry.size() + 1);
  const std::string html = test::read_bytes(out + "/index.html");
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("capture2_overlay.png"), std::string::npos);
  EXPECT_NE(html.find("track_map.png"), std::string::npos);
  EXPECT_NE(html.find("completed"), std::string::npos);
  for (const auto& entry : std::filesystem::directory_iterator(out))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos)
        << "no temporary file left behind";
  EXPECT_EQ(test::read_bytes(path_), archive_before) << "the archive is only read";
}

}  // namespace
}  // namespace nadir
