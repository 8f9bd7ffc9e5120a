// The alarm strip's model: order of open alarms, history, K's target, time and labels.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ui/alarm_strip_model.h"

namespace nadir::ui {
namespace {

std::vector<int> ids(const std::vector<const Alarm*>& alarms) {
  std::vector<int> out;
  for (const Alarm* a : alarms) out.push_back(a->id);
  return out;
}

// Five alarms: ids 1..5 in the order raised; 5 is acknowledged.
AlarmList five_alarms() {
  AlarmList list;
  list.raise("caution-a", AlarmSeverity::Caution, "caution at 1", 1.0);     // id 1
  list.raise("warning-b", AlarmSeverity::Warning, "warning at 5", 5.0);     // id 2
  list.raise("advisory-c", AlarmSeverity::Advisory, "advisory at 0", 0.0);  // id 3
  list.raise("warning-d", AlarmSeverity::Warning, "warning at 2", 2.0);     // id 4
  list.raise("caution-e", AlarmSeverity::Caution, "caution at 3", 3.0);     // id 5
  EXPECT_TRUE(list.acknowledge(5, "ana", 4.0));
  return list;
}

TEST(AlarmStripModel, OpenAlarmsWarningsFirstThenNewestFirst) {
  const AlarmList list = five_alarms();
  // Warnings (t 5, t 2), then the caution (t 1), then the advisory (t 0).
  EXPECT_EQ(ids(open_alarms(list)), (std::vector<int>{2, 4, 1, 3}));
}

TEST(AlarmStripModel, ARepeatMovesAnAlarmToTheTopOfItsSeverity) {
  AlarmList list = five_alarms();
  list.raise("warning-d", AlarmSeverity::Warning, "warning at 2", 9.0);  // id 4 again
  EXPECT_EQ(ids(open_alarms(list)), (std::vector<int>{4, 2, 1, 3}));
}

TEST(AlarmStripModel, StripRowsKeepTheLastRowForTheCountOfMore) {
  EXPECT_EQ(strip_rows(0, 3).shown, 0);
  EXPECT_EQ(strip_rows(3, 3).shown, 3);
  EXPECT_EQ(strip_rows(3, 3).more, 0);
  EXPECT_EQ(strip_rows(4, 3).shown, 2);
  EXPECT_EQ(strip_rows(4, 3).more, 2);
  EXPECT_EQ(strip_rows(21, 3).shown + strip_rows(21, 3).more, 21);
}

TEST(AlarmStripModel, BlockingTagFollowsTheMission) {
  AlarmList list;
  const int blocking = list.raise("hidden", AlarmSeverity::Warning, "hidden", 1.0, true).alarm->id;
  const int other = list.raise("other", AlarmSeverity::Caution, "caution", 2.0).alarm->id;
  const Alarm* a = list.find(blocking);
  MissionModel m;
  m.state = MissionState::ChooseSite;
  EXPECT_EQ(blocking_tag(*a, m), "  [blocks the mission]");
  m.site.overridden = true;
  EXPECT_EQ(blocking_tag(*a, m), "  [overridden]");
  m.site.overridden = false;
  m.state = MissionState::Track;
  EXPECT_EQ(blocking_tag(*a, m), "");
  m.state = MissionState::ChooseSite;
  EXPECT_EQ(blocking_tag(*list.find(other), m), "");
}

TEST(AlarmStripModel, OpenAlarmsDropNothingAndRepeatsStayOne) {
  AlarmList list;
  list.raise("camera-lost", AlarmSeverity::Warning, "camera lost", 1.0);
  list.raise("camera-lost", AlarmSeverity::Warning, "camera lost", 2.0);
  list.raise("camera-lost", AlarmSeverity::Warning, "camera lost", 3.0);
  for (int i = 0; i < 20; ++i)
    list.raise("a" + std::to_string(i), AlarmSeverity::Advisory, "advisory", 10.0 + i);
  const auto open = open_alarms(list);
  ASSERT_EQ(open.size(), 21u);
  EXPECT_EQ(open.front()->id, 1);
  EXPECT_EQ(open.front()->count, 3);
  EXPECT_EQ(open.back()->text, "advisory");
  EXPECT_DOUBLE_EQ(open.back()->raised_t_s, 10.0);  // the oldest advisory last
}

TEST(AlarmStripModel, NoAlarms) {
  const AlarmList list;
  EXPECT_TRUE(open_alarms(list).empty());
  EXPECT_TRUE(alarm_history(list).empty());
  EXPECT_EQ(oldest_open_alarm(list), -1);
}

TEST(AlarmStripModel, HistoryMostRecentlyAcknowledgedFirst) {
  AlarmList list = five_alarms();  // 5 acknowledged at t 4
  ASSERT_TRUE(list.acknowledge(1, "ana", 10.0));
  ASSERT_TRUE(list.acknowledge(3, "bo", 20.0));
  EXPECT_EQ(ids(alarm_history(list)), (std::vector<int>{3, 1, 5}));
  EXPECT_EQ(ids(open_alarms(list)), (std::vector<int>{2, 4}));
}

TEST(AlarmStripModel, OldestOpenAlarmIgnoresSeverity) {
  AlarmList list = five_alarms();
  EXPECT_EQ(oldest_open_alarm(list), 3);  // the advisory raised at t 0
  ASSERT_TRUE(list.acknowledge(3, "ana", 6.0));
  EXPECT_EQ(oldest_open_alarm(list), 1);  // caution at t 1
  ASSERT_TRUE(list.acknowledge(1, "ana", 6.0));
  EXPECT_EQ(oldest_open_alarm(list), 4);  // warning at t 2
  ASSERT_TRUE(list.acknowledge(4, "ana", 6.0));
  ASSERT_TRUE(list.acknowledge(2, "ana", 6.0));
  EXPECT_EQ(oldest_open_alarm(list), -1);
}

TEST(AlarmStripModel, OldestOpenAlarmTieGoesToTheFirstRaised) {
  AlarmList list;
  list.raise("x", AlarmSeverity::Caution, "x", 7.0);
  list.raise("y", AlarmSeverity::Warning, "y", 7.0);
  EXPECT_EQ(oldest_open_alarm(list), 1);
}

TEST(AlarmStripModel, FormatMissionTime) {
  EXPECT_EQ(format_mission_time(0), "00:00");
  EXPECT_EQ(format_mission_time(59.9), "00:59");  // whole seconds, not rounded up
  EXPECT_EQ(format_mission_time(727), "12:07");
  EXPECT_EQ(format_mission_time(3599.99), "59:59");
  EXPECT_EQ(format_mission_time(3600), "1:00:00");
  EXPECT_EQ(format_mission_time(3723), "1:02:03");
  EXPECT_EQ(format_mission_time(36000 + 61), "10:01:01");
  EXPECT_EQ(format_mission_time(-5), "00:00");
  EXPECT_EQ(format_mission_time(std::nan("")), "00:00");
}

TEST(AlarmStripModel, AlarmLabelShowsRepeatCount) {
  Alarm a;
  a.text = "Hidden cable: seen in view 1 only";
  a.count = 1;
  EXPECT_EQ(alarm_label(a), "Hidden cable: seen in view 1 only");
  a.count = 3;
  EXPECT_EQ(alarm_label(a),
            "Hidden cable: seen in view 1 only \xC3\x97"
            "3");
  a.count = 12;
  EXPECT_EQ(alarm_label(a),
            "Hidden cable: seen in view 1 only \xC3\x97"
            "12");
}

}  // namespace
}  // namespace nadir::ui
