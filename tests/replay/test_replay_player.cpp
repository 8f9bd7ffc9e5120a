// ReplayPlayer: playback clock, event stepping and the read-only contract.
#include <gtest/gtest.h>

#include "replay/replay_player.h"

namespace nadir {
namespace {

// A mission of three events at 0, 2 and 5 s and nothing else.
ReplayTimeline three_events() {
  RecordedMission m;
  m.id = 7;
  const double times[] = {0, 2, 5};
  const MissionState states[] = {MissionState::Idle, MissionState::Capture1, MissionState::Rotate,
                                 MissionState::Capture2};
  for (int i = 0; i < 3; ++i) {
    MissionEvent e;
    e.t_s = times[i];
    e.state = states[i + 1];
    e.text = std::string("to ") + mission_state_name(states[i + 1]);
    e.what = ev::StateChanged{states[i], states[i + 1]};
    m.events.push_back(e);
  }
  return ReplayTimeline(std::move(m));
}

TEST(ReplayPlayer, PlaysAtItsSpeedAndStopsAtTheEnd) {
  ReplayPlayer p(three_events());
  ASSERT_DOUBLE_EQ(p.duration_s(), 5);
  p.advance(1);
  EXPECT_DOUBLE_EQ(p.time_s(), 0) << "paused: time stands";
  p.set_playing(true);
  p.set_speed(4);
  p.advance(0.5);
  EXPECT_DOUBLE_EQ(p.time_s(), 2);
  p.advance(10);
  EXPECT_DOUBLE_EQ(p.time_s(), 5);
  EXPECT_FALSE(p.playing()) << "stops at the end";
  p.set_speed(100);
  EXPECT_DOUBLE_EQ(p.speed(), 16);
  p.set_speed(0.01);
  EXPECT_DOUBLE_EQ(p.speed(), 0.25);
}

TEST(ReplayPlayer, StepsFromEventToEvent) {
  ReplayPlayer p(three_events());
  EXPECT_EQ(p.jumped_to(), nullptr);
  p.next_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 2);
  ASSERT_NE(p.jumped_to(), nullptr) << "the views name the event jumped to";
  EXPECT_EQ(p.jumped_to()->text, "to Rotate");
  p.next_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 5);
  p.next_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 5) << "no event after the last";
  p.set_time(3);
  EXPECT_EQ(p.jumped_to(), nullptr) << "scrubbing forgets the jump";
  p.previous_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 2);
  p.previous_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 0);
  p.previous_event();
  EXPECT_DOUBLE_EQ(p.time_s(), 0);
}

TEST(ReplayPlayer, ShowsTheStateOfItsTimeAndRefusesCommands) {
  ReplayPlayer p(three_events());
  p.set_time(3);
  EXPECT_EQ(p.model().state, MissionState::Rotate);
  p.set_time(5);
  EXPECT_EQ(p.model().state, MissionState::Capture2);
  EXPECT_FALSE(p.live());
  EXPECT_EQ(p.mission_id(), 7);
  EXPECT_FALSE(p.confirm());
  EXPECT_FALSE(p.acknowledge_all());
  EXPECT_FALSE(p.abort("no"));
  EXPECT_EQ(p.model().state, MissionState::Capture2) << "commands change nothing";
}

}  // namespace
}  // namespace nadir
