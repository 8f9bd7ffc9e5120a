// End to end over a real socket: `nadir-cli sim-vehicle` as its own process
// and `nadir-cli mission --sim --auto --vehicle udp://...` flying it.
//  - In lockstep, the mission over the link reaches Done with the same site
//    and track quality as the in-process mission (their JSON summaries).
//  - In real time, the vehicle process paused (SIGSTOP) in the middle of
//    the lowering: the link is lost, no winch command goes out without it,
//    the mission goes on once the process continues (SIGCONT) and reaches
//    Done.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "db/archive_reader.h"
#include "tests/mavlink_e2e/process.h"
#include "tests/support/cli_test.h"

namespace nadir::testing {
namespace {

namespace fs = std::filesystem;
const std::string kCli = std::string(NADIR_BIN_DIR) + "/nadir-cli";
// mission_default's seed 1 has no place with room for the robot's footprint
// and margin (the mission says so and stops); seed 2 has one.
const std::string kSeed = "2";

class MissionOverUdp : public CliTest {
 protected:
  nlohmann::json summary(const std::string& name) {
    return nlohmann::json::parse(slurp(dir_ / name), nullptr, false);
  }
  std::vector<ArchivedEvent> archived_events(const std::string& db) {
    auto reader = ArchiveReader::open((dir_ / db).string());
    EXPECT_TRUE(reader.ok());
    if (!reader) return {};
    auto m = reader->load_mission(1, false);
    EXPECT_TRUE(m.ok());
    return m ? m->events : std::vector<ArchivedEvent>{};
  }
  std::vector<std::string> mission_args(int port, const std::string& db, const std::string& json) {
    return {kCli,        "mission",
            "--sim",     "--auto",
            "--seed",    kSeed,
            "--vehicle", "udp://127.0.0.1:" + std::to_string(port),
            "--db",      (dir_ / db).string(),
            "--json",    (dir_ / json).string()};
  }
};

TEST_F(MissionOverUdp, ReachesDoneWithTheSameSiteAndTrackAsInProcess) {
  const int port = free_udp_port();
  Process vehicle({kCli, "sim-vehicle", "--seed", kSeed, "--mavlink",
                   "udp://127.0.0.1:" + std::to_string(port), "--lockstep", "--duration-s", "600"},
                  dir_ / "vehicle.out", dir_ / "vehicle.err");
  ASSERT_TRUE(vehicle.started());
  Process linked(mission_args(port, "linked.db", "linked.json"), dir_ / "linked.out",
                 dir_ / "linked.err");
  Process local({kCli, "mission", "--sim", "--auto", "--seed", kSeed, "--db",
                 (dir_ / "local.db").string(), "--json", (dir_ / "local.json").string()},
                dir_ / "local.out", dir_ / "local.err");
  ASSERT_EQ(linked.wait(400), 0) << slurp(dir_ / "linked.err");
  ASSERT_EQ(local.wait(400), 0) << slurp(dir_ / "local.err");

  const auto a = summary("local.json"), b = summary("linked.json");
  ASSERT_TRUE(a.is_object() && b.is_object());
  EXPECT_EQ(b["outcome"], "completed");
  ASSERT_FALSE(b["site"].is_null());
  EXPECT_EQ(b["site"]["row"], a["site"]["row"]);
  EXPECT_EQ(b["site"]["col"], a["site"]["col"]);
  EXPECT_NEAR(b["site"]["clearance_m"].get<double>(), a["site"]["clearance_m"].get<double>(), 0.01);
  // The site's world position; the simulator's truth of the touch-down only
  // in process (sim-vehicle keeps its world to itself): the robot landed on
  // the site, within the UAV's sway.
  ASSERT_EQ(a["site"]["world_m"].size(), 2u);
  // (The capture pose crosses the link as float32: the same cell within 1 cm.)
  EXPECT_NEAR(b["site"]["world_m"][0].get<double>(), a["site"]["world_m"][0].get<double>(), 0.01);
  ASSERT_TRUE(a.contains("sim_truth")) << a.dump();
  EXPECT_FALSE(b.contains("sim_truth"));
  const auto& landed = a["sim_truth"]["touchdown_m"];
  EXPECT_LT(std::hypot(landed[0].get<double>() - a["site"]["world_m"][0].get<double>(),
                       landed[1].get<double>() - a["site"]["world_m"][1].get<double>()),
            0.2);
  EXPECT_GE(a["sim_truth"]["tilt_deg"].get<double>(), 0.0);
  EXPECT_EQ(b["cables_per_view"], a["cables_per_view"]);
  EXPECT_EQ(b["hidden_cable_warnings"], a["hidden_cable_warnings"]);
  EXPECT_NEAR(b["measured_rotation_deg"].get<double>(), a["measured_rotation_deg"].get<double>(),
              0.1);
  const auto &ta = a["track"], &tb = b["track"];
  EXPECT_NEAR(tb["samples"].get<double>(), ta["samples"].get<double>(), 2);
  EXPECT_NEAR(tb["detection_rate"].get<double>(), ta["detection_rate"].get<double>(), 0.05);
  EXPECT_NEAR(tb["mean_range_m"].get<double>(), ta["mean_range_m"].get<double>(), 0.02);
  // The largest offset is one 2 Hz sample of a robot weaving +-0.5 m at
  // 0.3 m/s under a UAV that follows it: over the link the moves arrive as
  // position targets a control period later, so the sampled peak differs by
  // a few centimetres (measured 0.46 against 0.51 m at seed 1).
  EXPECT_NEAR(tb["max_offset_m"].get<double>(), ta["max_offset_m"].get<double>(), 0.1);

  // The commands went over the link and were acknowledged.
  const std::string err = slurp(dir_ / "linked.err");
  EXPECT_NE(err.find("Yaw to 45.0 deg: accepted"), std::string::npos);
  EXPECT_NE(err.find("Winch lower 0.50 m more"), std::string::npos);
  EXPECT_NE(err.find("Winch stop: accepted"), std::string::npos);
  EXPECT_EQ(err.find("timed out"), std::string::npos);
  EXPECT_NE(slurp(dir_ / "vehicle.err").find("ground contact"), std::string::npos);

  // And the archive keeps every command with its acknowledgement.
  int sent = 0, accepted = 0;
  for (const ArchivedEvent& e : archived_events("linked.db")) {
    if (e.event.kind != "vehicle_link") continue;
    const auto data = nlohmann::json::parse(e.event.data_json);
    sent += data["kind"] == "sent";
    accepted += data["kind"] == "accepted";
  }
  EXPECT_GT(sent, 2);
  EXPECT_GT(accepted, 2);
}

// Lines of `text` from the first containing `from` up to (not including)
// the first after it containing `to`.
std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const auto a = text.find(from);
  if (a == std::string::npos) return "";
  const auto b = text.find(to, a);
  return text.substr(a, b == std::string::npos ? std::string::npos : b - a);
}

TEST_F(MissionOverUdp, HoldsThroughALinkLossMidLowerAndResumes) {
  const int port = free_udp_port();
  Process vehicle({kCli, "sim-vehicle", "--seed", kSeed, "--mavlink",
                   "udp://127.0.0.1:" + std::to_string(port), "--duration-s", "600"},
                  dir_ / "vehicle.out", dir_ / "vehicle.err");
  ASSERT_TRUE(vehicle.started());
  Process mission(mission_args(port, "m.db", "m.json"), dir_ / "m.out", dir_ / "m.err");
  auto wait_for = [&](const std::string& text, double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < until && mission.running()) {
      if (slurp(dir_ / "m.err").find(text) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return slurp(dir_ / "m.err").find(text) != std::string::npos;
  };
  ASSERT_TRUE(wait_for("Over the site; paying out the tether", 300)) << slurp(dir_ / "m.err");
  vehicle.signal(SIGSTOP);
  ASSERT_TRUE(wait_for("link lost", 20)) << slurp(dir_ / "m.err");
  std::this_thread::sleep_for(std::chrono::seconds(1));
  vehicle.signal(SIGCONT);
  ASSERT_EQ(mission.wait(300), 0) << slurp(dir_ / "m.err");

  const std::string err = slurp(dir_ / "m.err");
  const std::string lost = between(err, "link lost", "link regained");
  ASSERT_FALSE(lost.empty());
  EXPECT_NE(err.find("link regained", err.find("link lost")), std::string::npos);
  // Nothing was commanded while the link was down, and the mission did not
  // see a touch-down it could not have seen.
  EXPECT_EQ(lost.find("sent"), std::string::npos) << lost;
  EXPECT_EQ(lost.find("Touch-down"), std::string::npos) << lost;
  // After it: the lowering resumed and the robot landed.
  const std::string after = err.substr(err.find("link regained", err.find("link lost")));
  EXPECT_NE(after.find("Winch lower"), std::string::npos);
  EXPECT_NE(after.find("Touch-down"), std::string::npos);
  EXPECT_EQ(summary("m.json")["outcome"], "completed");

  // The archive: the loss as a link event and an alarm, the mission held.
  bool lost_event = false, lost_alarm = false, held = false;
  for (const ArchivedEvent& e : archived_events("m.db")) {
    lost_event |= e.event.kind == "vehicle_link" &&
                  e.event.data_json.find("\"link lost\"") != std::string::npos;
    lost_alarm |= e.event.kind == "alarm_raised" &&
                  e.event.data_json.find("link:link lost") != std::string::npos;
    held |= e.event.text.rfind("Holding:", 0) == 0;
  }
  EXPECT_TRUE(lost_event);
  EXPECT_TRUE(lost_alarm);
  EXPECT_TRUE(held);
}

}  // namespace
}  // namespace nadir::testing
