// Alarms latch until acknowledged, count repeats and record who acknowledged.
#include <gtest/gtest.h>

#include "mission/alarm_list.h"

namespace nadir {
namespace {

TEST(AlarmList, RepeatsCountInsteadOfDuplicating) {
  AlarmList alarms;
  const auto first = alarms.raise("camera-lost", AlarmSeverity::Caution, "Camera lost", 1.0);
  EXPECT_FALSE(first.repeat);
  const auto again = alarms.raise("camera-lost", AlarmSeverity::Caution, "Camera lost", 2.5);
  EXPECT_TRUE(again.repeat);
  ASSERT_EQ(alarms.all().size(), 1u);
  EXPECT_EQ(alarms.all()[0].count, 2);
  EXPECT_DOUBLE_EQ(alarms.all()[0].last_raised_t_s, 2.5);
}

TEST(AlarmList, LatchedUntilAcknowledgedWithWhoAndWhen) {
  AlarmList alarms;
  const int id =
      alarms.raise("hidden-cable", AlarmSeverity::Warning, "Hidden cable", 3, true).alarm->id;
  EXPECT_TRUE(alarms.any_blocking());
  EXPECT_FALSE(alarms.acknowledge(id + 1, "ann", 4));
  EXPECT_TRUE(alarms.acknowledge(id, "ann", 4));
  EXPECT_FALSE(alarms.acknowledge(id, "ann", 5)) << "already acknowledged";
  EXPECT_FALSE(alarms.any_blocking());
  EXPECT_EQ(alarms.find(id)->acknowledged_by, "ann");
  EXPECT_DOUBLE_EQ(alarms.find(id)->acknowledged_t_s, 4);
  EXPECT_TRUE(alarms.unacknowledged().empty());
}

TEST(AlarmList, SameKeyAfterAcknowledgementIsANewAlarm) {
  AlarmList alarms;
  const int id = alarms.raise("unsafe-move", AlarmSeverity::Warning, "Drop-off right", 1).alarm->id;
  alarms.acknowledge(id, "ann", 2);
  const auto next = alarms.raise("unsafe-move", AlarmSeverity::Warning, "Drop-off right", 3);
  EXPECT_FALSE(next.repeat);
  EXPECT_NE(next.alarm->id, id);
  EXPECT_EQ(alarms.all().size(), 2u);
}

}  // namespace
}  // namespace nadir
