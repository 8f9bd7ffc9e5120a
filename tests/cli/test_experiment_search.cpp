// nadir-cli experiment-search end to end: one heading, one distance, the
// JSON it writes, and a bad flag refused in one line.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tests/support/cli_test.h"

namespace nadir {
namespace {

class ExperimentSearchCli : public testing::CliTest {};

TEST_F(ExperimentSearchCli, ARobotDrivenTwoMetresAwayIsFoundAgain) {
  const testing::CliRun r = run("experiment-search --headings 1 --distances-m 2.0 --json " +
                                (dir_ / "search.json").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2.0 m: found again 1 of 1 lost"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::slurp(dir_ / "search.json"));
  ASSERT_EQ(j["cases"].size(), 1u);
  const nlohmann::json& c = j["cases"][0];
  EXPECT_TRUE(c["lost"].get<bool>());
  EXPECT_TRUE(c["found"].get<bool>());
  EXPECT_GE(c["legs"].get<int>(), 1) << "out of view of the hold: a leg found it";
  EXPECT_EQ(c["end"], "found");
  EXPECT_DOUBLE_EQ(j["search_radius_m"].get<double>(), 2.0);
}

TEST_F(ExperimentSearchCli, BadFlagsAreOneLine) {
  const testing::CliRun r = run("experiment-search --headings 0");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace nadir
