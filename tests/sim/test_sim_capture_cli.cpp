// nadir-cli sim-capture as a user runs it: the files it writes, truth.json's
// cable orientations agreeing with what `nadir-cli analyze` finds in the
// produced cloud, and one clear line with exit status 2 on bad input.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace nadir::sim {
namespace {

namespace fs = std::filesystem;

double orientation_distance_deg(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

using SimCaptureCli = testing::CliTest;
using testing::CliRun;
using testing::slurp;

// A small site (fast to build) with two elevated cables well away from the
// baseline direction, one at each of the thesis' distances, plus a cable on
// the ground that must not be reported.
constexpr const char* kTwoCableScene = R"({
  "name": "two_cables_test",
  "seed": 4,
  "terrain": {"size_m": [3.5, 3.5], "noise_amplitude_m": 0.005},
  "cables": [
    {"center_m": [0.1, 0.0], "image_orientation_deg": 70, "height_m": 0.8, "sag_m": 0.02},
    {"center_m": [0.15, 0.0], "image_orientation_deg": 140, "height_m": 1.15, "sag_m": 0.03},
    {"center_m": [0.0, -0.3], "image_orientation_deg": 20, "height_m": 0, "length_m": 4}
  ],
  "uav": {"position_m": [0, 0], "altitude_m": 1.9, "yaw_deg": 0, "sway_enabled": false},
  "nadir": {"width_px": 320, "height_px": 180},
  "robot": {"state": "stowed"}
})";

// The same scene at a small resolution: orientations do not depend on it.
std::string small_two_cable_scene() {
  auto j = nlohmann::json::parse(kTwoCableScene);
  j["stereo"] = {{"width_px", 160}, {"height_px", 120}};
  return j.dump();
}

TEST_F(SimCaptureCli, TruthOrientationsAgreeWithAnalyzeOfTheCloud) {
  const fs::path scene = write("two_cables.json", kTwoCableScene);
  const fs::path out = dir_ / "capture";
  const CliRun cap = run("sim-capture --scene " + scene.string() + " --out " + out.string());
  ASSERT_EQ(cap.status, 0) << cap.err;
  for (const char* f :
       {"left.png", "right.png", "cloud.ppm", "cloud.ply", "nadir.png", "truth.json"})
    EXPECT_GT(fs::exists(out / f) ? fs::file_size(out / f) : 0u, 100u) << f;

  const auto truth = nlohmann::json::parse(slurp(out / "truth.json"));
  EXPECT_EQ(truth["scene"]["name"], "two_cables_test");
  for (const char* cam : {"left", "right", "nadir"}) {
    ASSERT_TRUE(truth["cameras"].contains(cam)) << cam;
    EXPECT_EQ(truth["cameras"][cam]["world_from_camera"].size(), 3u);
  }
  // The rig's cameras are a baseline apart.
  const auto& l = truth["cameras"]["left"]["position_m"];
  const auto& r = truth["cameras"]["right"]["position_m"];
  EXPECT_NEAR(
      std::hypot(l[0].get<double>() - r[0].get<double>(), l[1].get<double>() - r[1].get<double>()),
      0.24, 1e-9);
  ASSERT_EQ(truth["cables"].size(), 3u);
  EXPECT_NEAR(truth["cables"][0]["orientation_deg"].get<double>(), 70, 1.0);
  EXPECT_NEAR(truth["cables"][0]["distance_m"].get<double>(), 1.9 - 0.8, 0.03);
  EXPECT_NEAR(truth["cables"][1]["orientation_deg"].get<double>(), 140, 1.0);
  EXPECT_NEAR(truth["cables"][1]["distance_m"].get<double>(), 1.9 - 1.15, 0.03);
  EXPECT_TRUE(truth["cables"][0]["elevated"].get<bool>());
  EXPECT_FALSE(truth["cables"][2]["elevated"].get<bool>());

  // The cable detector run by `analyze` on the produced cloud finds both
  // elevated cables at their true orientations, and nothing else.
  for (const char* cloud : {"cloud.ppm", "cloud.ply"}) {
    const CliRun an = run("analyze " + (out / cloud).string() + " --json -");
    ASSERT_EQ(an.status, 0) << an.err;
    const auto found = nlohmann::json::parse(an.out)["cables"];
    ASSERT_EQ(found.size(), 2u) << cloud << ": " << found.dump();
    for (const auto& t : truth["cables"]) {
      if (!t["elevated"].get<bool>()) continue;
      double best = 180;
      for (const auto& f : found)
        best = std::min(best, orientation_distance_deg(f["orientation_deg"].get<double>(),
                                                       t["orientation_deg"].get<double>()));
      EXPECT_LT(best, 4.0) << cloud << ": cable at " << t["orientation_deg"] << " deg, found "
                           << found.dump();
    }
  }
}

TEST_F(SimCaptureCli, YawOptionTurnsTheCablesInTheImage) {
  const fs::path scene = write("two_cables.json", small_two_cable_scene());
  const CliRun cap = run("sim-capture --scene " + scene.string() + " --yaw-deg 30 --out " +
                         (dir_ / "yawed").string());
  ASSERT_EQ(cap.status, 0) << cap.err;
  const auto truth = nlohmann::json::parse(slurp(dir_ / "yawed" / "truth.json"));
  EXPECT_NEAR(truth["uav_pose"]["yaw_deg"].get<double>(), 30, 1e-9);
  // A yaw change of +30 deg moves every line by -30 deg in the image.
  EXPECT_NEAR(truth["cables"][0]["orientation_deg"].get<double>(), 40, 1.0);
  EXPECT_NEAR(truth["cables"][1]["orientation_deg"].get<double>(), 110, 1.0);
}

TEST_F(SimCaptureCli, BadSceneIsOneClearLineAndExitTwo) {
  const CliRun unknown = run("sim-capture --scene no_such_scene --out " + (dir_ / "o").string());
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(lines(unknown.err), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("no_such_scene"), std::string::npos) << unknown.err;

  const CliRun missing = run("sim-capture --scene " + (dir_ / "nope.json").string() + " --out " +
                             (dir_ / "o").string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(lines(missing.err), 1) << missing.err;
  EXPECT_NE(missing.err.find("nope.json"), std::string::npos) << missing.err;

  const fs::path bad = write("bad.json", R"({"cables": [{"height_m": "high"}]})");
  const CliRun typo =
      run("sim-capture --scene " + bad.string() + " --out " + (dir_ / "o").string());
  EXPECT_EQ(typo.status, 2);
  EXPECT_EQ(lines(typo.err), 1) << typo.err;
  EXPECT_NE(typo.err.find("cables[0].height_m"), std::string::npos) << typo.err;
  EXPECT_FALSE(fs::exists(dir_ / "o" / "truth.json"));
}

TEST_F(SimCaptureCli, UnwritableOutIsAClearError) {
  // --out under a regular file cannot be created.
  const fs::path file = write("a_file", "x");
  const CliRun r = run("sim-capture --scene flat_no_cables --out " + (file / "sub").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find((file / "sub").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("output directory"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace nadir::sim
