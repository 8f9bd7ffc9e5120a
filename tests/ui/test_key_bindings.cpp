// The key table: unique keys, what the console's keys do, and that the help names every action.
#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <utility>

#include "ui/key_bindings.h"

namespace nadir::ui {
namespace {

// Action's last enumerator: keep in step with ui/key_bindings.h.
constexpr int kActionCount = int(Action::Settings) + 1;

TEST(KeyBindings, EveryKeyIsBoundOnce) {
  std::set<std::pair<int, bool>> seen;
  for (const KeyBinding& b : key_bindings())
    EXPECT_TRUE(seen.insert({b.key, b.ctrl}).second)
        << "key " << b.key << (b.ctrl ? " with Ctrl" : "") << " bound twice";
  EXPECT_GE(seen.size(), 28u);
}

TEST(KeyBindings, EveryActionHasAKey) {
  std::set<int> bound;
  for (const KeyBinding& b : key_bindings()) bound.insert(int(b.action));
  for (int a = 0; a < kActionCount; ++a) EXPECT_TRUE(bound.count(a)) << "action " << a;
}

TEST(KeyBindings, PrimaryAndAlarmKeys) {
  EXPECT_EQ(action_for_key(GLFW_KEY_ENTER, false), Action::Primary);
  EXPECT_EQ(action_for_key(GLFW_KEY_KP_ENTER, false), Action::Primary);
  EXPECT_EQ(action_for_key(GLFW_KEY_K, false), Action::AckOldest);
  EXPECT_EQ(action_for_key(GLFW_KEY_K, true), Action::AckAll);
  EXPECT_EQ(action_for_key(GLFW_KEY_Q, true), Action::Quit);
  EXPECT_EQ(action_for_key(GLFW_KEY_ESCAPE, false), Action::Close);
  EXPECT_EQ(action_for_key(GLFW_KEY_SLASH, false), Action::Help);
  EXPECT_EQ(action_for_key(GLFW_KEY_H, false), Action::Help);
}

TEST(KeyBindings, ViewAndColouringKeys) {
  EXPECT_EQ(action_for_key(GLFW_KEY_2, false), Action::View2D);
  EXPECT_EQ(action_for_key(GLFW_KEY_3, false), Action::View3D);
  EXPECT_EQ(action_for_key(GLFW_KEY_5, false), Action::ViewBoth);
  EXPECT_EQ(action_for_key(GLFW_KEY_F1, false), Action::ColorSlope);
  EXPECT_EQ(action_for_key(GLFW_KEY_F2, false), Action::ColorNeighbor);
  EXPECT_EQ(action_for_key(GLFW_KEY_F3, false), Action::ColorAcceptable);
  EXPECT_EQ(action_for_key(GLFW_KEY_F4, false), Action::ColorKurtosis);
  EXPECT_EQ(action_for_key(GLFW_KEY_F5, false), Action::ColorTraversable);
  EXPECT_EQ(action_for_key(GLFW_KEY_V, false), Action::CycleCapture);
  EXPECT_EQ(action_for_key(GLFW_KEY_B, false), Action::TogglePlanes);
  EXPECT_EQ(action_for_key(GLFW_KEY_P, false), Action::ToggleCables);
  EXPECT_EQ(action_for_key(GLFW_KEY_Q, false), Action::RollPlus);
  EXPECT_EQ(action_for_key(GLFW_KEY_E, false), Action::RollMinus);
  EXPECT_EQ(action_for_key(GLFW_KEY_0, false), Action::ResetView);
}

TEST(KeyBindings, ReplayKeys) {
  EXPECT_EQ(action_for_key(GLFW_KEY_SPACE, false), Action::PlayPause);
  EXPECT_EQ(action_for_key(GLFW_KEY_LEFT_BRACKET, false), Action::PreviousEvent);
  EXPECT_EQ(action_for_key(GLFW_KEY_RIGHT_BRACKET, false), Action::NextEvent);
  EXPECT_EQ(action_for_key(GLFW_KEY_F10, false), Action::Settings);
}

TEST(KeyBindings, OtherKeysAndWrongCtrlDoNothing) {
  EXPECT_EQ(action_for_key(GLFW_KEY_ENTER, true), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_F1, true), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_2, true), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_1, false), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_4, false), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_F6, false), std::nullopt);
  // Arrows are held keys (robot drive), not bindings.
  EXPECT_EQ(action_for_key(GLFW_KEY_UP, false), std::nullopt);
  EXPECT_EQ(action_for_key(GLFW_KEY_UNKNOWN, false), std::nullopt);
}

// How each key is written in the help (the table's `keys` texts).
std::string key_label(int key) {
  static const std::map<int, std::string> labels = {
      {GLFW_KEY_ENTER, "Enter"},
      {GLFW_KEY_KP_ENTER, "Enter"},
      {GLFW_KEY_K, "K"},
      {GLFW_KEY_SLASH, "?"},
      {GLFW_KEY_H, "H"},
      {GLFW_KEY_ESCAPE, "Esc"},
      {GLFW_KEY_Q, "Q"},
      {GLFW_KEY_2, "2"},
      {GLFW_KEY_3, "3"},
      {GLFW_KEY_5, "5"},
      {GLFW_KEY_V, "V"},
      {GLFW_KEY_B, "B"},
      {GLFW_KEY_P, "P"},
      {GLFW_KEY_F1, "F1"},
      {GLFW_KEY_F2, "F2"},
      {GLFW_KEY_F3, "F3"},
      {GLFW_KEY_F4, "F4"},
      {GLFW_KEY_F5, "F5"},
      {GLFW_KEY_D, "D"},
      {GLFW_KEY_A, "A"},
      {GLFW_KEY_S, "S"},
      {GLFW_KEY_W, "W"},
      {GLFW_KEY_E, "E"},
      {GLFW_KEY_Z, "Z"},
      {GLFW_KEY_X, "X"},
      {GLFW_KEY_0, "0"},
      {GLFW_KEY_SPACE, "Space"},
      {GLFW_KEY_LEFT_BRACKET, "["},
      {GLFW_KEY_RIGHT_BRACKET, "]"},
      {GLFW_KEY_F10, "F10"},
      {GLFW_KEY_R, "R"},
  };
  const auto it = labels.find(key);
  return it == labels.end() ? "" : it->second;
}

// The help overlay draws one line per binding with `keys` set; a binding
// with empty `keys` shares the line above it, which must then name its key.
TEST(KeyBindings, HelpNamesEveryKeyAndAction) {
  std::set<int> listed;
  const KeyBinding* line = nullptr;
  for (const KeyBinding& b : key_bindings()) {
    if (*b.keys) {
      line = &b;
      EXPECT_NE(*b.effect, '\0') << b.keys << " has no effect text";
    }
    ASSERT_NE(line, nullptr) << "the first binding must start a help line";
    const std::string label = key_label(b.key);
    ASSERT_FALSE(label.empty()) << "test table lacks key " << b.key;
    const std::string shown = std::string(b.ctrl ? "Ctrl+" : "") + label;
    EXPECT_NE(std::string(line->keys).find(shown), std::string::npos)
        << "help line '" << line->keys << "' does not name " << shown;
    listed.insert(int(b.action));
  }
  EXPECT_EQ(listed.size(), std::size_t(kActionCount));
}

TEST(KeyBindings, HelpLinesOfOneLineKeepItsMeaning) {
  // Second keys of a line either do the same (Enter/keypad Enter, ?/H) or
  // the opposite of the same control (D/A, S/W, Q/E, Z/X).
  const auto b = key_bindings();
  for (std::size_t i = 1; i < b.size(); ++i) {
    if (*b[i].keys) continue;
    EXPECT_EQ(*b[i].effect, '\0');
    const int first = int(b[i - 1].action), second = int(b[i].action);
    EXPECT_TRUE(first == second || second == first + 1 || second == first - 1)
        << b[i - 1].keys << ": actions " << first << " and " << second;
  }
}

TEST(KeyBindings, ExtraHelpLines) {
  std::set<std::string> keys;
  for (const HelpLine& h : extra_help_lines()) {
    EXPECT_NE(*h.effect, '\0') << h.keys;
    EXPECT_TRUE(keys.insert(h.keys).second) << h.keys << " listed twice";
  }
  EXPECT_TRUE(keys.count("Up / Down (held)"));
  EXPECT_TRUE(keys.count("Left / Right (held)"));
  EXPECT_TRUE(keys.count("Click in 2D"));
  EXPECT_TRUE(keys.count("Click an alarm"));
  EXPECT_FALSE(keys.count(""));
}

}  // namespace
}  // namespace nadir::ui
