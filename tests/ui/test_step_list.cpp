// The mission panel's checklist: step statuses for each state, and the step an abort stopped in.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ui/step_list.h"

namespace nadir::ui {
namespace {

// One letter per step: P pending, C current, D done, A aborted.
std::string statuses(const MissionModel& m) {
  std::string s;
  for (const StepItem& item : step_list(m)) s += "PCDA"[int(item.status)];
  return s;
}

MissionModel in(MissionState state) {
  MissionModel m;
  m.state = state;
  return m;
}

MissionEvent transition(const std::string& from, const std::string& to) {
  MissionEvent e;
  e.state = *mission_state_from_name(to);
  e.what = ev::StateChanged{*mission_state_from_name(from), e.state};
  return e;
}

TEST(StepList, LabelsAndStates) {
  const std::vector<StepItem> steps = step_list(in(MissionState::Idle));
  ASSERT_EQ(steps.size(), 7u);
  const char* labels[] = {"Capture", "Rotate", "Recapture", "Choose site",
                          "Lower",   "Track",  "Done"};
  const MissionState states[] = {MissionState::Capture1, MissionState::Rotate,
                                 MissionState::Capture2, MissionState::ChooseSite,
                                 MissionState::Lower,    MissionState::Track,
                                 MissionState::Done};
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_EQ(steps[i].label, labels[i]);
    EXPECT_EQ(steps[i].state, states[i]);
  }
}

TEST(StepList, StatusesFollowTheState) {
  EXPECT_EQ(statuses(in(MissionState::Idle)), "PPPPPPP");
  EXPECT_EQ(statuses(in(MissionState::Capture1)), "CPPPPPP");
  EXPECT_EQ(statuses(in(MissionState::Rotate)), "DCPPPPP");
  EXPECT_EQ(statuses(in(MissionState::Capture2)), "DDCPPPP");
  EXPECT_EQ(statuses(in(MissionState::ChooseSite)), "DDDCPPP");
  EXPECT_EQ(statuses(in(MissionState::Lower)), "DDDDCPP");
  EXPECT_EQ(statuses(in(MissionState::Track)), "DDDDDCP");
  EXPECT_EQ(statuses(in(MissionState::Done)), "DDDDDDD");
}

TEST(StepList, AbortMarksTheStepItStoppedIn) {
  MissionModel m = in(MissionState::Aborted);
  m.log.push_back(transition("Idle", "Capture1"));
  m.log.push_back(transition("Capture1", "Rotate"));
  m.log.push_back(transition("Rotate", "Capture2"));
  m.log.push_back(transition("Capture2", "ChooseSite"));
  m.log.push_back(transition("ChooseSite", "Lower"));
  m.log.push_back(transition("Lower", "Aborted"));
  EXPECT_EQ(aborted_in(m), MissionState::Lower);
  EXPECT_EQ(statuses(m), "DDDDAPP");
}

TEST(StepList, AbortedInSkipsOtherEvents) {
  MissionModel m = in(MissionState::Aborted);
  m.log.push_back(transition("Idle", "Capture1"));
  m.log.push_back(transition("Capture1", "Aborted"));
  MissionEvent note;
  note.state = MissionState::Aborted;
  note.text = "Track -> Aborted";  // only a note: not a transition
  m.log.push_back(note);
  EXPECT_EQ(aborted_in(m), MissionState::Capture1);
  EXPECT_EQ(statuses(m), "APPPPPP");
}

TEST(StepList, AbortedInOnlyWhenAborted) {
  MissionModel m = in(MissionState::Track);
  m.log.push_back(transition("Lower", "Aborted"));
  EXPECT_EQ(aborted_in(m), std::nullopt);
  MissionModel no_log = in(MissionState::Aborted);
  EXPECT_EQ(aborted_in(no_log), std::nullopt);
  EXPECT_EQ(statuses(no_log), "PPPPPPP");
}

}  // namespace
}  // namespace nadir::ui
