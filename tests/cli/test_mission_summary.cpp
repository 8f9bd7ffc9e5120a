// nadir-cli mission --json: the outcome when no cell is safe ("no_safe_site",
// exit 1, no site), beside the site's world position and the simulator's
// touch-down truth (checked in tests/mavlink_e2e, which flies whole missions).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace nadir {
namespace {

class MissionSummaryCli : public testing::CliTest {};

TEST_F(MissionSummaryCli, NoSafeCellIsItsOwnOutcome) {
  // Ground rough by 0.4 m everywhere: no cell is traversable.
  std::ofstream(dir_ / "rough.json") << R"({"name": "rough", "seed": 1,
    "terrain": {"size_m": [6, 6], "noise_amplitude_m": 0.4},
    "uav": {"position_m": [0, 0], "altitude_m": 2.5, "yaw_deg": 0, "sway_enabled": false},
    "robot": {"state": "stowed"}})";
  const testing::CliRun r =
      run("mission --sim --auto --scene " + (dir_ / "rough.json").string() + " --db " +
          (dir_ / "m.db").string() + " --json " + (dir_ / "m.json").string());
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(dir_ / "m.json"));
  EXPECT_EQ(j["outcome"], "no_safe_site");
  EXPECT_TRUE(j["site"].is_null());
  EXPECT_FALSE(j.contains("sim_truth")) << "the robot never touched down";
}

}  // namespace
}  // namespace nadir
