// The supervisor's mission filter: case-insensitive words that must all match.
#include <gtest/gtest.h>

#include "ui/mission_list_view.h"

namespace nadir::ui {
namespace {

MissionSummary mission() {
  MissionSummary m;
  m.name = "console mission_default seed 3";
  m.operator_name = "Alice";
  m.scene = "mission_default";
  m.outcome = "aborted";
  m.started_utc = "2026-12-16T14:39:30Z";
  return m;
}

TEST(MissionMatches, EmptyFilterMatchesAll) { EXPECT_TRUE(mission_matches(mission(), "  ")); }

TEST(MissionMatches, EveryWordMustMatchAnyField) {
  EXPECT_TRUE(mission_matches(mission(), "alice"));
  EXPECT_TRUE(mission_matches(mission(), "ABORTED 2026-12-16"));
  EXPECT_TRUE(mission_matches(mission(), "seed 3 alice"));
  EXPECT_FALSE(mission_matches(mission(), "alice completed"));
  EXPECT_FALSE(mission_matches(mission(), "bob"));
}

}  // namespace
}  // namespace nadir::ui
