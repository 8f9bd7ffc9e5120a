// nadir-cli experiment-sites end to end: one seed's mission judged by the
// simulator's truth, its JSON row and totals consistent with each other, and
// a bad seed range refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace nadir {
namespace {

class ExperimentSitesCli : public testing::CliTest {};

TEST_F(ExperimentSitesCli, OneSeedRowAndTotalsAgree) {
  const testing::CliRun r =
      run("experiment-sites --seeds 21-21 --json " + (dir_ / "sites.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("missions: 1"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(dir_ / "sites.json"));
  ASSERT_EQ(j["missions"].size(), 1u);
  const nlohmann::json& m = j["missions"][0];
  const nlohmann::json& t = j["totals"];
  EXPECT_EQ(m["seed"], 21);
  for (const char* key :
       {"outcome", "site", "truly_safe", "slope_deg", "step_m", "cable_distance_m",
        "tool_cable_distance_m", "cable_distance_error_m", "tilt_deg", "under_cable", "refusal",
        "safe_centres_in_view", "safe_centres_analysed", "cells"})
    EXPECT_TRUE(m.contains(key)) << key;
  EXPECT_EQ(t["missions"], 1);
  const bool chosen = !m["site"].is_null();
  EXPECT_EQ(t["sites_chosen"], chosen ? 1 : 0);
  if (chosen) {
    EXPECT_EQ(m["site"]["world_m"].size(), 2u);
    EXPECT_EQ(t["truly_safe_sites"], m["truly_safe"].get<bool>() ? 1 : 0);
    EXPECT_EQ(t["sites_under_cable"], m["under_cable"].get<bool>() ? 1 : 0);
    EXPECT_GE(m["slope_deg"].get<double>(), 0);
    EXPECT_GE(m["step_m"].get<double>(), 0);
  }
  const bool tilted = !m["tilt_deg"].is_null() && m["tilt_deg"].get<double>() > 10;
  EXPECT_EQ(t["touchdowns_tilted_over_10_deg"], tilted ? 1 : 0);
  EXPECT_EQ(t["refusals"], m["outcome"] == "no_safe_site" ? 1 : 0);
  const nlohmann::json& cells = t["cells"];
  EXPECT_EQ(cells, m["cells"]);
  EXPECT_GT(cells["acceptable_truly_traversable"].get<int>() +
                cells["acceptable_not_traversable"].get<int>(),
            0)
      << "view 2 has acceptable cells";
}

TEST_F(ExperimentSitesCli, BadSeedRangeIsOneLine) {
  const testing::CliRun r = run("experiment-sites --seeds 5-2");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("--seeds"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "refused before any mission: " << r.out;
}

}  // namespace
}  // namespace nadir
