// nadir-cli sim-truth as a user runs it: the terrain heights, cable axes and
// robot size it writes are the simulator's own (checked against a World
// built from the same scene and seed), and bad input is one line, exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <nlohmann/json.hpp>

#include "engine/sim/scene.h"
#include "engine/sim/world.h"
#include "tests/support/cli_test.h"

namespace nadir::sim {
namespace {

using SimTruthCli = testing::CliTest;
using testing::slurp;

TEST_F(SimTruthCli, WritesTheSimulatorsTerrainCablesAndRobot) {
  const testing::CliRun r = run("sim-truth --seed 21 --out " + (dir_ / "truth").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("2 cable(s) (2 elevated)"), std::string::npos) << r.out;

  auto spec = load_scene("mission_default");
  ASSERT_TRUE(spec.ok());
  spec->seed = 21;
  auto world = World::build(*spec);
  ASSERT_TRUE(world.ok());

  const nlohmann::json t = nlohmann::json::parse(slurp(dir_ / "truth" / "terrain.json"));
  const double c = t["cell_m"], x0 = t["origin_m"][0], y0 = t["origin_m"][1];
  const int rows = t["rows"], cols = t["cols"];
  EXPECT_LE(c, 0.01);
  EXPECT_LE(x0 + (cols - 1) * c, -x0 + 1e-9) << "covers the terrain, no more";
  const std::string heights = slurp(dir_ / "truth" / t["heights"].get<std::string>());
  ASSERT_EQ(heights.size(), std::size_t(rows) * cols * 4);
  for (const auto& [i, j] : {std::pair{0, 0}, {rows / 3, cols / 2}, {rows - 1, cols - 1}}) {
    float h;
    std::memcpy(&h, heights.data() + (std::size_t(i) * cols + j) * 4, 4);  // little-endian host
    EXPECT_NEAR(h, world->terrain->height_m(x0 + j * c, y0 + i * c), 1e-6) << i << "," << j;
  }

  const nlohmann::json cables = nlohmann::json::parse(slurp(dir_ / "truth" / "cables.json"));
  ASSERT_EQ(cables["cables"].size(), world->cables.size());
  for (std::size_t k = 0; k < world->cables.size(); ++k) {
    const nlohmann::json& p = cables["cables"][k]["points_m"];
    const auto& axis = world->cables[k].axis();
    EXPECT_EQ(cables["cables"][k]["elevated"], world->cables[k].elevated());
    EXPECT_NEAR(p[0][2].get<double>(), axis.front().z(), 1e-12);
    EXPECT_NEAR(p[p.size() - 1][0].get<double>(), axis.back().x(), 1e-12);
    for (std::size_t n = 1; n < p.size(); ++n)
      ASSERT_LE(std::hypot(p[n][0].get<double>() - p[n - 1][0].get<double>(),
                           p[n][1].get<double>() - p[n - 1][1].get<double>(),
                           p[n][2].get<double>() - p[n - 1][2].get<double>()),
                0.05 + 1e-9);
  }
  const nlohmann::json robot = nlohmann::json::parse(slurp(dir_ / "truth" / "robot.json"));
  EXPECT_DOUBLE_EQ(robot["length_m"].get<double>(), world->robot.spec().size_m.x());
  EXPECT_DOUBLE_EQ(robot["width_m"].get<double>(), 0.40);
}

TEST_F(SimTruthCli, BadInputIsOneLine) {
  const testing::CliRun unknown = run("sim-truth --scene no_such_scene --out " + dir_.string());
  EXPECT_EQ(unknown.status, 2);
  EXPECT_EQ(std::count(unknown.err.begin(), unknown.err.end(), '\n'), 1) << unknown.err;
  EXPECT_NE(unknown.err.find("no_such_scene"), std::string::npos) << unknown.err;
  const testing::CliRun no_out = run("sim-truth");
  EXPECT_EQ(no_out.status, 2);
}

}  // namespace
}  // namespace nadir::sim
