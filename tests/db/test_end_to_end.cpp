// End to end: a whole simulated mission headless (SimDevices, Mission, the
// SQLite archive, the scripted operator, a hand-stepped clock), then the
// archive opened read-only, replayed and exported.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <nlohmann/json.hpp>

#include "db/archive_reader.h"
#include "db/replay_timeline.h"
#include "db/report_export.h"
#include "db/sqlite_mission_store.h"
#include "mission/auto_operator.h"
#include "mission/sim/sim_devices.h"
#include "tests/db/db_test_support.h"

namespace nadir {
namespace {

struct LiveMark {
  double t_s;
  MissionState state;
};

// The mission runs once for the whole suite (it renders and matches stereo).
class EndToEndTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new test::TempDir;
    path_ = dir_->file("e2e.db");
    marks_ = new std::vector<LiveMark>;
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
  }
  static void TearDownTestSuite() {
    delete marks_;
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
};
test::TempDir* EndToEndTest::dir_ = nullptr;
std::string EndToEndTest::path_;
std::int64_t EndToEndTest::id_ = 0;
std::vector<LiveMark>* EndToEndTest::marks_ = nullptr;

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
  ASSERT_EQ(m.analyses.size(), 2u);
  for (const AnalysisRecord& a : m.analyses) {
    const auto result = nlohmann::json::parse(a.result_json);
    EXPECT_TRUE(result.contains("site"));
    EXPECT_TRUE(result.contains("cables"));
  }

  std::vector<std::string> to;
  for (const ArchivedEvent& e : m.events)
    if (e.event.kind == EventKind::Transition && e.event.data_json != "{}")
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
    if (e.event.kind == EventKind::Alarm) {
      if (!d["repeat"].get<bool>()) {
        EXPECT_FALSE(raised.count(d["alarm_id"].get<int>())) << "alarm ids are unique";
        raised[d["alarm_id"].get<int>()] = e.event.t_s;
      } else {
        EXPECT_TRUE(raised.count(d["alarm_id"].get<int>()));
      }
    } else if (e.event.kind == EventKind::Acknowledge) {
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

TEST_F(EndToEndTest, ReplayMatchesTheLiveStatesAndAnalyses) {
  const ReplayTimeline timeline(load());
  for (std::size_t i = 0; i < marks_->size(); i += 7) {
    const LiveMark& mark = (*marks_)[i];
    EXPECT_EQ(timeline.model_at(mark.t_s).state, mark.state) << "t = " << mark.t_s;
  }
  const MissionModel end = timeline.model_at(timeline.duration_s());
  EXPECT_EQ(end.state, MissionState::Done);
  ASSERT_TRUE(end.capture(1) && end.capture(2));
  EXPECT_TRUE(end.cable_views.has_value());
  EXPECT_GE(end.site.row, 0);
  for (const Alarm* a : end.alarms.unacknowledged())
    EXPECT_FALSE(a->blocks_progress) << "a blocking alarm was cleared before going on: " << a->text;
  EXPECT_EQ(end.track.size(), timeline.mission().track_samples.size());
  EXPECT_TRUE(timeline.discrepancies().empty()) << timeline.discrepancies().front();
}

TEST_F(EndToEndTest, ExportWritesTheReport) {
  const std::string archive_before = test::read_bytes(path_);
  const ReplayTimeline timeline(load());
  const std::string out = dir_->file("report");
  auto written = export_report(timeline, out);
  ASSERT_TRUE(written.ok()) << written.error().message;
  for (const char* name : {"index.html", "capture1_overlay.png", "capture2_overlay.png",
                           "capture1_left.png", "track_map.png", "events.csv",
                           "track_samples.csv"})
    EXPECT_TRUE(std::filesystem::is_regular_file(out + "/" + name)) << name;
  const ArchivedMission& m = timeline.mission();
  // Header + one row per record (no field of these holds a line break).
  EXPECT_EQ(line_count(out + "/events.csv"), m.events.size() + 1);
  EXPECT_EQ(line_count(out + "/track_samples.csv"), m.track_samples.size() + 1);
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
